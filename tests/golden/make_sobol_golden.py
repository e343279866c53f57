#!/usr/bin/python3
"""Golden for bendrt's Sobol' generator matrices from SciPy (Debian's python3-scipy), an
independent implementation of Joe and Kuo's new-joe-kuo-6.21201 direction numbers:
    /usr/bin/python3 make_sobol_golden.py > sobol_golden.json
The first 512 unscrambled points in a spread of dimensions, as 32-bit fixed-point integers.
SciPy emits them in Gray-code order; the test compares the point sets, which are the same."""
import json

import numpy as np
from scipy.stats import qmc

dims = [0, 1, 2, 3, 4, 5, 10, 31, 100, 257, 511, 777, 1023]
points = qmc.Sobol(d=1024, scramble=False).random_base2(9)
out = {
    "dimensions": dims,
    "count": int(points.shape[0]),
    "points": [[int(round(points[i, d] * 2.0**32)) for d in dims] for i in range(points.shape[0])],
}
print(json.dumps(out, separators=(",", ":")))
