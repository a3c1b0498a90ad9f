#!/usr/bin/python3
"""Thin SVD of the snapshot matrix written by analysis_stages (3L x N float64, column-major),
timed, with the first singular values to compare against FlowLens' Gram-matrix POD."""
import sys
import time

import numpy as np

path = sys.argv[1]
data = np.fromfile(path, dtype=np.float64)
frames = 20
x = data.reshape(frames, -1).T  # columns are snapshots
start = time.perf_counter()
s = np.linalg.svd(x, full_matrices=False, compute_uv=True)[1]
elapsed = time.perf_counter() - start
print(f"numpy thin SVD of {x.shape[0]} x {x.shape[1]}: {elapsed:.3f} s")
print("numpy singular values (cm/s): " + " ".join(f"{v:.6g}" for v in s[:4]))
