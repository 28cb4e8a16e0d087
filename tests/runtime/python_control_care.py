#!/usr/bin/env python3
"""Reference for test_control: the stabilizing CARE solution by SciPy.

Reads A, B, Q, R from the file named on the command line (lines "A n m" followed by n*m
numbers, column-major, for each matrix), prints X = scipy.linalg.solve_continuous_are(A, B, Q, R)
column-major with 17 significant digits, one number a line."""
import sys

import numpy as np
import scipy.linalg


def read(path):
    mats = {}
    with open(path) as f:
        tokens = f.read().split()
    i = 0
    while i < len(tokens):
        name, n, m = tokens[i], int(tokens[i + 1]), int(tokens[i + 2])
        values = [float(v) for v in tokens[i + 3:i + 3 + n * m]]
        mats[name] = np.array(values).reshape((m, n)).T  # column-major
        i += 3 + n * m
    return mats


mats = read(sys.argv[1])
X = scipy.linalg.solve_continuous_are(mats["A"], mats["B"], mats["Q"], mats["R"])
for v in X.T.reshape(-1):
    print("%.17g" % v)
