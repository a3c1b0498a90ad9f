#!/usr/bin/python3
"""Compares two folders of DICOM files as pydicom reads them (an independent reader): every SOP
Instance UID of the first is in the second with the same SOP Class and byte-identical Pixel Data,
and the second holds no other. Prints a JSON summary; exit 0 when they agree, 1 otherwise.
Usage: compare_pixel_data.py SENT_DIR RECEIVED_DIR"""
import json
import os
import sys

import pydicom


def instances(folder):
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            try:
                ds = pydicom.dcmread(path)
            except Exception:
                continue  # not DICOM (a marker file)
            pixels = ds.get("PixelData")
            out[str(ds.SOPInstanceUID)] = (str(ds.SOPClassUID), bytes(pixels) if pixels else b"")
    return out


sent, received = instances(sys.argv[1]), instances(sys.argv[2])
missing = sorted(set(sent) - set(received))
extra = sorted(set(received) - set(sent))
different = sorted(uid for uid in set(sent) & set(received) if sent[uid] != received[uid])
print(json.dumps({"sent": len(sent), "received": len(received), "missing": len(missing),
                  "extra": len(extra), "different": len(different)}))
sys.exit(0 if not missing and not extra and not different and sent else 1)
