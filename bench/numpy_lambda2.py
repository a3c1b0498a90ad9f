"""lambda2 with numpy's eigvalsh on the gradients bench/vortex_criteria wrote (float64, 9 per
voxel, column-major), the peer figure for FlowLens' closed-form lambda2.
Run with Debian's /usr/bin/python3. Usage: numpy_lambda2.py gradients.f64"""
import sys
import time

import numpy as np

j = np.fromfile(sys.argv[1], dtype=np.float64).reshape(-1, 3, 3).transpose(0, 2, 1)
start = time.perf_counter()
s = 0.5 * (j + j.transpose(0, 2, 1))
w = 0.5 * (j - j.transpose(0, 2, 1))
m = s @ s + w @ w
lambda2 = np.linalg.eigvalsh(m)[:, 1]
seconds = time.perf_counter() - start
print(f"{'lambda2, numpy eigvalsh':<40} {seconds:10.3f} {len(j) / seconds:16.3g}")
