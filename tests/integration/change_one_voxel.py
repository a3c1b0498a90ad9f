#!/usr/bin/python3
"""Changes one voxel of one velocity image, with pydicom (not FlowLens' writer).
Usage: change_one_voxel.py DICOM_DIR FRAME SLICE ROW COLUMN DELTA
The file is the first velocity image (SeriesDescription holding "velocity") whose name ends in
_F<FRAME>_Z<SLICE>.dcm, as flowlens-cli phantom names them; DELTA is added to its stored value
(clamped to the stored type's range). Prints the file and the old and new values."""
import pathlib
import sys

import numpy as np
import pydicom

folder, frame, slice_, row, column, delta = sys.argv[1], *map(int, sys.argv[2:7])
for path in sorted(pathlib.Path(folder).glob(f"S*_F{frame:03d}_Z{slice_:03d}.dcm")):
    d = pydicom.dcmread(path)
    if "velocity" not in str(d.get("SeriesDescription", "")).lower():
        continue
    pixels = d.pixel_array.copy()
    info = np.iinfo(pixels.dtype)
    old = int(pixels[row, column])
    pixels[row, column] = np.clip(old + delta, info.min, info.max)
    d.PixelData = pixels.tobytes()
    d.save_as(path)
    print(path, old, int(pixels[row, column]))
    sys.exit(0)
sys.exit(f"no velocity image for frame {frame}, slice {slice_} in {folder}")
