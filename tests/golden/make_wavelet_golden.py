#!/usr/bin/python3
"""Goldens for bendrt's Daubechies DWT from PyWavelets (Debian's python3-pywt):
    /usr/bin/python3 make_wavelet_golden.py > wavelet_golden.json
wavedec2 of float32 inputs for db1..db6, modes periodization and symmetric, odd and
non-power-of-two sizes, 2 levels. Details are stored finest first (bendrt's octave order).
"edited" is waverec2 of those coefficients with the finest details scaled by 0.5 and the coarser
ones by 2 (an appearance-bending edit), cropped to the input's shape: it checks the inverse on
coefficients that are not a decomposition's own (in symmetric mode they are redundant, so
reconstructing the input alone does not pin the inverse down)."""
import json

import numpy as np
import pywt

rng = np.random.default_rng(7)
sizes = [(13, 10), (16, 12), (24, 19)]
inputs = {"%dx%d" % s: rng.normal(size=s).astype(np.float32) for s in sizes}


def r(a):
    return [float("%.10g" % v) for v in np.asarray(a, dtype=np.float64).ravel()]


cases = []
for order in range(1, 7):
    for mode in ("periodization", "symmetric"):
        for key, x in inputs.items():
            with np.errstate(all="ignore"):
                import warnings
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    coeffs = pywt.wavedec2(x.astype(np.float64), "db%d" % order, mode=mode, level=2)
            approx, details = coeffs[0], coeffs[1:][::-1]
            edited = [coeffs[0], tuple(2.0 * d for d in coeffs[1]), tuple(0.5 * d for d in coeffs[2])]
            rec = pywt.waverec2(edited, "db%d" % order, mode=mode)[:x.shape[0], :x.shape[1]]
            cases.append({"wavelet": "db%d" % order, "mode": mode, "input": key, "levels": 2,
                          "approx_shape": list(approx.shape), "approx": r(approx),
                          "details": [{"shape": list(d[0].shape), "H": r(d[0]), "V": r(d[1]), "D": r(d[2])}
                                      for d in details],
                          "edited": r(rec)})
print(json.dumps({"generator": "tests/golden/make_wavelet_golden.py (pywt %s)" % pywt.__version__,
                  "inputs": {k: {"shape": list(v.shape), "values": [float(t) for t in v.ravel()]}
                             for k, v in inputs.items()},
                  "cases": cases}))
