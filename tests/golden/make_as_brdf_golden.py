#!/usr/bin/python3
"""Goldens for the Ashikhmin-Shirley BRDF (thesis Eq. 2.6), from an independent numpy
implementation written straight from the equation. Run from this folder:
    /usr/bin/python3 make_as_brdf_golden.py > as_brdf_golden.json   (Debian python3-numpy)
Directions are in the local shading frame (+z normal, +x tangent = direction of nu)."""
import json
import numpy as np

rng = np.random.default_rng(20261212)


def as_brdf(Rd, Rs, nu, nv, wi, wo):
    h = wi + wo
    h = h / np.linalg.norm(h)
    n_h, wi_h = h[2], np.dot(wi, h)
    sin2 = h[0] ** 2 + h[1] ** 2
    # nu cos^2(phi) + nv sin^2(phi), phi the azimuth of h
    e = (nu * h[0] ** 2 + nv * h[1] ** 2) / sin2 if sin2 > 0 else 0.5 * (nu + nv)
    spec = np.sqrt((nu + 1) * (nv + 1)) / (8 * np.pi) * n_h ** e / (wi_h * max(wi[2], wo[2]))
    fresnel = Rs + (1 - Rs) * (1 - wi_h) ** 5
    diffuse = Rd * (1 - Rs) * 28 / (23 * np.pi) * (1 - (1 - wi[2] / 2) ** 5) * (1 - (1 - wo[2] / 2) ** 5)
    return spec * fresnel + diffuse


def upper_direction():
    while True:
        v = rng.normal(size=3)
        v /= np.linalg.norm(v)
        if v[2] > 0.05:
            return v


cases = []
for _ in range(200):
    Rs = rng.uniform(0, 0.6, size=3)
    Rd = rng.uniform(0, 1, size=3) * (1 - Rs)
    nu, nv = 10 ** rng.uniform(0, 3, size=2)
    wi, wo = upper_direction(), upper_direction()
    cases.append({"Rd": Rd.tolist(), "Rs": Rs.tolist(), "nu": float(nu), "nv": float(nv),
                  "wi": wi.tolist(), "wo": wo.tolist(), "f": as_brdf(Rd, Rs, nu, nv, wi, wo).tolist()})
print(json.dumps({"generator": "tests/golden/make_as_brdf_golden.py (numpy)", "cases": cases}, indent=1))
