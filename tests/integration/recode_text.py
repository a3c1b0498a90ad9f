#!/usr/bin/env python3
"""Rewrites the patient name and study description of every DICOM file below DIR in another
Specific Character Set, the way a hospital's export writes them (pydicom encodes; FlowLens'
writer is not involved), and prints what pydicom decodes back as JSON, for the test to compare.
  recode_text.py DIR CHARSET NAME DESCRIPTION [--declare DECLARED]
CHARSET is the Specific Character Set to encode in (a backslash separates code extensions,
e.g. '\\ISO 2022 IR 87'); --declare writes another one into the files (a wrong declaration).
"""
import argparse
import glob
import json
import re

import pydicom
from pydicom.charset import encode_string


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("charset")
    p.add_argument("name")
    p.add_argument("description")
    p.add_argument("--declare")
    a = p.parse_args()
    charsets = a.charset.split("\\")
    encodings = pydicom.charset.convert_encodings(charsets)
    decoded = None
    for path in sorted(glob.glob(a.dir + "/**/*.dcm", recursive=True)):
        ds = pydicom.dcmread(path)
        ds.SpecificCharacterSet = charsets if len(charsets) > 1 else charsets[0]
        ds.PatientName = a.name
        ds.StudyDescription = a.description
        if any("2022" in c for c in charsets):
            # ISO 2022: each component and group returns to the default set before its
            # delimiter (PS3.5 6.1.2.5.3), which pydicom's own encoder does not do.
            ds["PatientName"].value = b"".join(
                piece.encode("iso2022_jp") if piece not in "^=" else piece.encode()
                for piece in re.split(r"([\^=])", a.name))
        if a.declare:
            # The bytes as CHARSET encodes them, the declaration another set's.
            ds["PatientName"].value = pydicom.valuerep.PersonName(
                a.name).encode(encodings)
            ds["StudyDescription"].value = encode_string(a.description, encodings)
            declared = a.declare.split("\\")
            ds.SpecificCharacterSet = declared if len(declared) > 1 else declared[0]
        ds.save_as(path, write_like_original=True)
        if decoded is None:
            back = pydicom.dcmread(path)
            decoded = {"name": str(back.PatientName), "description": str(back.StudyDescription)}
    print(json.dumps(decoded, ensure_ascii=False))


if __name__ == "__main__":
    main()
