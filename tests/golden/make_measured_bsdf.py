#!/usr/bin/python3
"""Writes a synthetic RGL measured BSDF (the tensor_file .bsdf format of Dupuy & Jakob 2018 that
pbrt-v4's `measured` material reads) tabulated from an analytic BRDF, and reference values of
that BRDF, for tests/measured_bxdf_test.cpp.

The analytic BRDF: isotropic GGX (alpha 0.35) with separable Smith shadowing and a spectral
Schlick Fresnel,
    f(wo, wi) = F(wo.wm, lambda) D(wm) G1(wo) G1(wi) / (4 cos_o cos_i).
In the file's parameterisation f = R D / (4 sigma(wo) cos_i) with sigma(w) = cos(w) (1 + Lambda(w))
the projected microfacet area, so R = F G1(wi). R is tabulated over the sample space of the
visible-normal warp, which this script inverts by bisection on the exact CDFs of the bilinear
density (an implementation independent of bendrt's closed-form quadratic inversion).

Run: /usr/bin/python3 tests/golden/make_measured_bsdf.py   (numpy: Debian's python3-numpy)
Writes tests/golden/measured_ggx.bsdf and tests/golden/measured_ggx_golden.json.
"""
import json
import os
import struct

import numpy as np

ALPHA = 0.35
WAVELENGTHS = np.array([400.0, 500.0, 600.0, 700.0], dtype=np.float32)
F0 = np.array([0.20, 0.40, 0.75, 0.90])  # a gold-like rising reflectance
THETA_I = np.radians(np.linspace(0.0, 85.0, 10)).astype(np.float32)
PHI_I = np.array([0.0], dtype=np.float32)  # isotropic
N_NDF = 64     # ndf and sigma: theta samples (2 azimuth samples, the NDF being isotropic)
N_VNDF = 32    # vndf grid per incident direction
N_SAMPLE = 32  # sample-space grid of the spectra and luminance

HERE = os.path.dirname(os.path.abspath(__file__))


def u2theta(u):
    return u * u * (np.pi / 2)


def u2phi(u):
    return (2 * u - 1) * np.pi


def ggx_d(cos_m):
    a2 = ALPHA * ALPHA
    c2 = cos_m * cos_m
    return np.where(cos_m > 0, a2 / (np.pi * (c2 * (a2 - 1) + 1) ** 2), 0.0)


def smith_lambda(cos_t):
    c2 = np.clip(cos_t * cos_t, 1e-12, 1.0)
    tan2 = (1 - c2) / c2
    return (-1 + np.sqrt(1 + ALPHA * ALPHA * tan2)) / 2


def g1(cos_t):
    return np.where(cos_t > 0, 1 / (1 + smith_lambda(cos_t)), 0.0)


def sigma(cos_t):
    return cos_t * (1 + smith_lambda(cos_t))


def fresnel(c):
    c = np.clip(c, 0, 1)[..., None]
    return F0 + (1 - F0) * (1 - c) ** 5


def direction(theta, phi):
    return np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1)


def brdf(wo, wi):
    """f(wo, wi) per wavelength; wo, wi (..., 3) unit vectors in the upper hemisphere."""
    h = wo + wi
    h = h / np.linalg.norm(h, axis=-1, keepdims=True)
    co, ci = wo[..., 2], wi[..., 2]
    val = ggx_d(h[..., 2]) * g1(co) * g1(ci) / (4 * co * ci)
    return fresnel(np.sum(wo * h, axis=-1)) * val[..., None]


def vndf_density(theta_o, ux, uy):
    """D_wo(wm) |d omega / d u| on the unit square (azimuth relative to wo's, phi_o = 0)."""
    wo = direction(np.float64(theta_o), 0.0)
    theta_m, phi_m = u2theta(ux), u2phi(uy)
    wm = direction(theta_m, phi_m)
    d_wo = ggx_d(wm[..., 2]) * np.maximum(0, wm @ wo) / sigma(np.cos(theta_o))
    return d_wo * 2 * np.pi ** 2 * ux * np.sin(theta_m)


class BilinearWarp:
    """Inverse-CDF warp of the bilinear interpolant of grid v[y, x] on [0,1]^2, by bisection."""

    def __init__(self, v):
        self.v = v.astype(np.float64)
        ny, nx = v.shape
        self.nx, self.ny = nx, ny
        self.row = 0.5 * (self.v[:, 1:] + self.v[:, :-1]).sum(axis=1) / (nx - 1)  # integral over x per row
        patch = 0.5 * (self.row[1:] + self.row[:-1]) / (ny - 1)
        self.marg = np.concatenate([[0], np.cumsum(patch)])

    def marginal_cdf(self, y):
        i = np.minimum((y * (self.ny - 1)).astype(int), self.ny - 2)
        t = y * (self.ny - 1) - i
        r0, r1 = self.row[i], self.row[i + 1]
        return self.marg[i] + (r0 * t + (r1 - r0) * t * t / 2) / (self.ny - 1)

    def conditional_cdf(self, x, y):
        i = np.minimum((y * (self.ny - 1)).astype(int), self.ny - 2)
        t = y * (self.ny - 1) - i
        g = (1 - t)[:, None] * self.v[i] + t[:, None] * self.v[i + 1]  # the row's profile at y
        cum = np.concatenate([np.zeros((len(y), 1)), np.cumsum(0.5 * (g[:, 1:] + g[:, :-1]), axis=1)], axis=1) / (self.nx - 1)
        j = np.minimum((x * (self.nx - 1)).astype(int), self.nx - 2)
        s = x * (self.nx - 1) - j
        k = np.arange(len(y))
        c0, c1 = g[k, j], g[k, j + 1]
        return cum[k, j] + (c0 * s + (c1 - c0) * s * s / 2) / (self.nx - 1), cum[:, -1]

    @staticmethod
    def bisect(f, target, n):
        lo, hi = np.zeros(n), np.ones(n)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            below = f(mid) < target
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
        return 0.5 * (lo + hi)

    def sample(self, sx, sy):
        n = len(sx)
        y = self.bisect(self.marginal_cdf, sy * self.marg[-1], n)
        total = self.conditional_cdf(np.zeros(n), y)[1]
        x = self.bisect(lambda xx: self.conditional_cdf(xx, y)[0], sx * total, n)
        return x, y


def write_tensor_file(path, fields):
    """fields: list of (name, numpy array); uint8 and float32 only."""
    codes = {np.dtype(np.uint8): 1, np.dtype(np.float32): 10}
    header = b"tensor_file\0" + struct.pack("<BBI", 1, 0, len(fields))
    size = len(header) + sum(2 + len(n) + 2 + 1 + 8 + 8 * a.ndim for n, a in fields)
    offset = (size + 7) // 8 * 8
    entries, payload = b"", b""
    for name, a in fields:
        entries += struct.pack("<H", len(name)) + name.encode() + struct.pack("<HBQ", a.ndim, codes[a.dtype], offset)
        entries += b"".join(struct.pack("<Q", s) for s in a.shape)
        data = a.astype(a.dtype.newbyteorder("<")).tobytes()
        pad = (len(data) + 7) // 8 * 8 - len(data)
        payload += data + b"\0" * pad
        offset += len(data) + pad
    body = header + entries
    body += b"\0" * ((size + 7) // 8 * 8 - len(body))
    with open(path, "wb") as f:
        f.write(body + payload)


def main():
    # ndf and sigma over (theta, phi) unit coordinates: rows phi, columns theta.
    u = np.linspace(0, 1, N_NDF)
    ndf = np.tile(ggx_d(np.cos(u2theta(u))), (2, 1)).astype(np.float32)
    sig = np.tile(sigma(np.cos(u2theta(u))), (2, 1)).astype(np.float32)

    gx = np.linspace(0, 1, N_VNDF)
    ux, uy = np.meshgrid(gx, gx)  # [y, x]
    sg = np.linspace(0, 1, N_SAMPLE)
    sx, sy = [a.ravel() for a in np.meshgrid(sg, sg)]
    nt, nl = len(THETA_I), len(WAVELENGTHS)
    vndf = np.zeros((1, nt, N_VNDF, N_VNDF), np.float32)
    spectra = np.zeros((1, nt, nl, N_SAMPLE, N_SAMPLE), np.float32)
    lum = np.zeros((1, nt, N_SAMPLE, N_SAMPLE), np.float32)
    warp_checks = []
    for t, theta_o in enumerate(THETA_I):
        vndf[0, t] = vndf_density(theta_o, ux, uy)
        warp = BilinearWarp(vndf[0, t])
        mx, my = warp.sample(sx, sy)
        wo = direction(np.float64(theta_o), 0.0)
        wm = direction(u2theta(mx), u2phi(my))
        wi = 2 * (wm @ wo)[:, None] * wm - wo
        r = fresnel(wm @ wo) * g1(wi[:, 2])[:, None]
        r[wi[:, 2] <= 0] = 0
        spectra[0, t] = r.T.reshape(nl, N_SAMPLE, N_SAMPLE)
        lum[0, t] = r.mean(axis=1).reshape(N_SAMPLE, N_SAMPLE)
        if t in (2, 6):  # the warp at random sample points, for PiecewiseLinear2D
            rng = np.random.default_rng(t)
            px, py = rng.random(40), rng.random(40)
            qx, qy = warp.sample(px, py)
            warp_checks.append({"slice": t, "theta_o": float(theta_o),
                                "s": np.stack([px, py], 1).tolist(), "u": np.stack([qx, qy], 1).tolist()})

    desc = np.frombuffer(b"bendrt test: GGX alpha 0.35, Smith G1 G1, Schlick F0(400..700nm) = 0.2 0.4 0.75 0.9", np.uint8)
    write_tensor_file(os.path.join(HERE, "measured_ggx.bsdf"), [
        ("description", desc.copy()), ("jacobian", np.array([1], np.uint8)),
        ("theta_i", THETA_I), ("phi_i", PHI_I), ("wavelengths", WAVELENGTHS),
        ("ndf", ndf), ("sigma", sig), ("vndf", vndf), ("luminance", lum), ("spectra", spectra)])

    # Reference f at random pairs, and albedos by quadrature, of the analytic BRDF.
    rng = np.random.default_rng(1)
    n = 400
    to, ti = np.radians(75 * rng.random(n)), np.radians(75 * rng.random(n))
    po, pi = 2 * np.pi * rng.random(n), 2 * np.pi * rng.random(n)
    wo, wi = direction(to, po), direction(ti, pi)
    f = brdf(wo, wi)
    pairs = [{"wo": wo[k].tolist(), "wi": wi[k].tolist(), "f": f[k].tolist()} for k in range(n)]

    albedos = []
    m = 1500  # midpoint rule in (cos theta, phi)
    ct = (np.arange(m) + 0.5) / m
    ph = (np.arange(2 * m) + 0.5) / (2 * m) * 2 * np.pi
    C, P = np.meshgrid(ct, ph)
    wis = np.stack([np.sqrt(1 - C * C) * np.cos(P), np.sqrt(1 - C * C) * np.sin(P), C], -1).reshape(-1, 3)
    for theta_deg in (0.0, 30.0, 60.0, 75.0):
        wo1 = direction(np.radians(theta_deg), 0.7)
        fc = brdf(np.broadcast_to(wo1, wis.shape), wis) * wis[:, 2:3]
        albedos.append({"wo": wo1.tolist(), "albedo": (fc.sum(0) * (1.0 / m) * (2 * np.pi / (2 * m))).tolist()})

    with open(os.path.join(HERE, "measured_ggx_golden.json"), "w") as out:
        json.dump({"wavelengths": WAVELENGTHS.tolist(), "pairs": pairs, "albedos": albedos, "warp": warp_checks}, out)


if __name__ == "__main__":
    main()
