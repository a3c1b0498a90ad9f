#!/usr/bin/env python3
"""Alters a Siemens-style classic PC-MRI study in place the way a scanner with another
convention would have written it (pydicom, independent of FlowLens' writer):
  negate CODE        negate the stored velocity of the series whose SequenceName ends in CODE
  swap CODE1 CODE2   exchange the codes of two series (their components change places)
  relabel CODE1 CODE2  give the series of CODE1 the code CODE2 (two series on one direction)
Usage: alter_encoding.py DIR negate ap | DIR swap ap fh | DIR relabel ap fh
"""
import glob
import re
import sys

import pydicom


def code_of(ds):
    m = re.search(r"_v\d+(in|rl|ap|fh)$", str(ds.get("SequenceName", "")))
    return m.group(1) if m else None


def main():
    directory, action, codes = sys.argv[1], sys.argv[2], sys.argv[3:]
    changed = 0
    for path in glob.glob(directory + "/**/*.dcm", recursive=True):
        ds = pydicom.dcmread(path)
        code = code_of(ds)
        if code is None or code not in (codes[:1] if action == "relabel" else codes):
            continue
        if action == "negate":
            # value = 2 s - 4096 (Rescale 2, -4096): s -> 4096 - s negates it.
            pixels = ds.pixel_array.astype("int32")
            ds.PixelData = (4096 - pixels).clip(0, 4095).astype("uint16").tobytes()
        elif action == "relabel":
            ds.SequenceName = ds.SequenceName[: -len(code)] + codes[1]
        elif action == "swap":
            other = codes[1] if code == codes[0] else codes[0]
            ds.SequenceName = ds.SequenceName[: -len(code)] + other
        ds.save_as(path)
        changed += 1
    if changed == 0:
        sys.exit("no series with code(s) %s in %s" % (codes, directory))
    print("altered %d files" % changed)


if __name__ == "__main__":
    main()
