"""Reads every file below a directory with pydicom and decodes its pixels.

Exits 1 naming the first file pydicom cannot read or whose pixel array has the wrong shape.
Run with Debian's /usr/bin/python3 (python3-pydicom, python3-numpy)."""
import os
import sys

import pydicom

count = 0
for root, _, files in os.walk(sys.argv[1]):
    for name in sorted(files):
        path = os.path.join(root, name)
        try:
            ds = pydicom.dcmread(path)
            pixels = ds.pixel_array
        except Exception as error:  # any failure is the test's finding
            print(f"pydicom cannot read {path}: {error}")
            sys.exit(1)
        frames = int(getattr(ds, "NumberOfFrames", 1))
        expected = (ds.Rows, ds.Columns) if frames == 1 else (frames, ds.Rows, ds.Columns)
        if pixels.shape != expected:
            print(f"{path}: pixel array shape {pixels.shape}, expected {expected}")
            sys.exit(1)
        count += 1
print(f"pydicom read {count} files")
sys.exit(0 if count > 0 else 1)
