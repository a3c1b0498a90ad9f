#!/usr/bin/python3
"""Scores a `flowlens-cli process --last-stage correction` result against a phantom case's truth.

  /usr/bin/python3 bench/score_correction_case.py CASE_DIR OUT_DIR VENC_CM_S

CASE_DIR is what `flowlens-cli phantom --out` wrote (truth/), OUT_DIR the process output
(static_mask.vti with the fitted background, frames/ with the corrected velocity). Prints the
background offset error in the lumen (fitted minus true, RMS and max, cm/s) and the lumen voxel
components whose corrected velocity is more than one VENC off the truth (wrong wrap counts).
Reads the .vti files with VTK's Python module (Debian's python3-vtk9)."""
import glob
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def arrays(path):
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput().GetPointData()
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}


def main():
    case, out, venc = sys.argv[1], sys.argv[2], float(sys.argv[3])
    static = arrays(case + "/truth/static.vti")
    lumen = static["lumen_mask"].astype(bool)
    offset = (arrays(out + "/static_mask.vti")["background_velocity"] - static["background_velocity"])[lumen]
    print("background offset in the lumen: RMS %.4f, max %.4f cm/s" % (np.sqrt((offset ** 2).mean()), np.abs(offset).max()))
    wrong = total = 0
    squares = 0.0
    truth_frames = sorted(glob.glob(case + "/truth/frames/*.vti"))
    corrected_frames = sorted(glob.glob(out + "/frames/*.vti"))
    for truth, corrected in zip(truth_frames, corrected_frames):
        error = arrays(corrected)["velocity"][lumen] - arrays(truth)["velocity_true"][lumen]
        wrong += int((np.abs(error) > venc).sum())
        total += error.size
        squares += float((error ** 2).sum())
    print("lumen voxel components more than one VENC off: %d of %d (%.4f %%); velocity RMS %.3f cm/s"
          % (wrong, total, 100.0 * wrong / total, np.sqrt(squares / total)))


if __name__ == "__main__":
    main()
