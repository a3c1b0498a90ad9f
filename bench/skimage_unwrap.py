"""Unwraps the benchmark's phase with scikit-image's unwrap_phase (3D, frame by frame and
component by component) and scores it like bench/correction_stages does.

skimage returns each volume up to one multiple of 2 pi; we remove the median wrap count of
the volume (most voxels are not wrapped), the fairest offset that uses no ground truth.
Run with Debian's /usr/bin/python3 (python3-skimage). Usage: skimage_unwrap.py DIR [frames]"""
import sys
import time

import numpy as np
from skimage.restoration import unwrap_phase

directory = sys.argv[1]
components, frames, nz, ny, nx = map(int, open(f"{directory}/shape.txt").read().split())
use_frames = int(sys.argv[2]) if len(sys.argv) > 2 else frames
phase = np.fromfile(f"{directory}/phase.f32", dtype=np.float32).reshape(components, frames, nz, ny, nx)
truth = np.fromfile(f"{directory}/truth.i8", dtype=np.int8).reshape(components, frames, nz, ny, nx)
lumen = np.fromfile(f"{directory}/lumen.u8", dtype=np.uint8).reshape(nz, ny, nx).astype(bool)

# Frames spread over the cycle, so systole (where the wraps are) is included.
chosen = sorted(set(np.linspace(0, frames - 1, use_frames).round().astype(int).tolist()))
wrapped = corrected = made_wrong = 0
start = time.perf_counter()
for c in range(components):
    for f in chosen:
        volume = phase[c, f].astype(np.float64)
        counts = np.rint((unwrap_phase(volume) - volume) / (2 * np.pi)).astype(np.int64)
        counts -= int(np.median(counts))
        t = truth[c, f].astype(np.int64)
        in_lumen = (t != 0) & lumen
        wrapped += int(in_lumen.sum())
        corrected += int((counts[in_lumen] == t[in_lumen]).sum())
        made_wrong += int(((t == 0) & (counts != 0)).sum())
seconds = time.perf_counter() - start
scale = frames / len(chosen)
print(f"{'skimage 3D':<14} {seconds * scale:10.2f} {int(wrapped * scale):12d} "
      f"{100.0 * corrected / max(wrapped, 1):14.3f} {int(made_wrong * scale):12d}"
      + ("" if len(chosen) == frames else f"   ({len(chosen)} of {frames} frames, time and counts scaled)"))
