#!/usr/bin/env python3
"""Writes crafted hostile inputs byte by byte (independently of FlowLens' DICOM writer):
  deep_sequences.dcm    Part 10, explicit VR: 50,000 nested undefined-length sequences before the
                        pixel data (DCMTK's recursive reader overflows its stack on it)
  deep_implicit.dcm     2,000 levels of the same in implicit VR little endian, defined lengths
  sparse_preamble.dcm   a DICM preamble and then 8 GiB of zeros (a sparse file)
  huge_pixel_data.dcm   a 4 x 4 MR image whose Pixel Data declares 0xFFFFFFF0 bytes, padded with
                        zeros (sparse) to 8 GiB
  deep_tree/            2,100 nested directories (deeper than PATH_MAX allows to name at once)
Usage: craft_bad_inputs.py OUTDIR [name ...]   (default: all)
"""
import os
import struct
import sys

IMPLICIT = b"1.2.840.10008.1.2\0"
EXPLICIT = b"1.2.840.10008.1.2.1\0"
LONG_VRS = {b"OB", b"OW", b"SQ", b"UN", b"UT"}


def element(group, elem, vr, value, explicit=True):
    """One data element, little endian."""
    if len(value) % 2:
        value += b"\0" if vr in (b"UI", b"OB") else b" "
    tag = struct.pack("<HH", group, elem)
    if not explicit:
        return tag + struct.pack("<I", len(value)) + value
    if vr in LONG_VRS:
        return tag + vr + b"\0\0" + struct.pack("<I", len(value)) + value
    return tag + vr + struct.pack("<H", len(value)) + value


def meta(transfer_syntax):
    sop_class = b"1.2.840.10008.5.1.4.1.1.4\0"  # MR Image Storage
    body = (element(0x0002, 0x0001, b"OB", b"\0\1")
            + element(0x0002, 0x0002, b"UI", sop_class)
            + element(0x0002, 0x0003, b"UI", b"1.2.3.4.5.6.7.8.9\0")
            + element(0x0002, 0x0010, b"UI", transfer_syntax))
    group_length = element(0x0002, 0x0000, b"UL", struct.pack("<I", len(body)))
    return b"\0" * 128 + b"DICM" + group_length + body


def mr_header(explicit=True):
    e = lambda g, el, vr, v: element(g, el, vr, v, explicit)
    return (e(0x0008, 0x0016, b"UI", b"1.2.840.10008.5.1.4.1.1.4\0")
            + e(0x0008, 0x0018, b"UI", b"1.2.3.4.5.6.7.8.9\0")
            + e(0x0008, 0x0060, b"CS", b"MR")
            + e(0x0020, 0x000D, b"UI", b"1.2.3.4\0")
            + e(0x0020, 0x000E, b"UI", b"1.2.3.4.1\0"))


def image_attributes(explicit=True):
    e = lambda g, el, vr, v: element(g, el, vr, v, explicit)
    return (e(0x0028, 0x0002, b"US", struct.pack("<H", 1))
            + e(0x0028, 0x0010, b"US", struct.pack("<H", 4))
            + e(0x0028, 0x0011, b"US", struct.pack("<H", 4))
            + e(0x0028, 0x0100, b"US", struct.pack("<H", 16))
            + e(0x0028, 0x0101, b"US", struct.pack("<H", 12)))


def deep_sequences(path, levels=50000):
    """(0040,0275) SQ, undefined length, holding one undefined-length item, nested `levels` deep."""
    open_seq = struct.pack("<HH", 0x0040, 0x0275) + b"SQ\0\0" + struct.pack("<I", 0xFFFFFFFF)
    open_item = struct.pack("<HHI", 0xFFFE, 0xE000, 0xFFFFFFFF)
    close_item = struct.pack("<HHI", 0xFFFE, 0xE00D, 0)
    close_seq = struct.pack("<HHI", 0xFFFE, 0xE0DD, 0)
    with open(path, "wb") as f:
        f.write(meta(EXPLICIT) + mr_header() + image_attributes())
        f.write((open_seq + open_item) * levels)
        f.write((close_item + close_seq) * levels)
        f.write(element(0x7FE0, 0x0010, b"OW", b"\0" * 32))


def deep_implicit(path, levels=2000):
    """Implicit VR: each level a defined-length (0040,0275) holding one defined-length item."""
    inner = b""
    for _ in range(levels):
        item = struct.pack("<HHI", 0xFFFE, 0xE000, len(inner)) + inner
        inner = struct.pack("<HHI", 0x0040, 0x0275, len(item)) + item
    with open(path, "wb") as f:
        f.write(meta(IMPLICIT) + mr_header(False) + image_attributes(False) + inner)
        f.write(element(0x7FE0, 0x0010, b"OW", b"\0" * 32, False))


def sparse_preamble(path):
    with open(path, "wb") as f:
        f.write(b"\0" * 128 + b"DICM")
        f.truncate(8 << 30)


def huge_pixel_data(path):
    with open(path, "wb") as f:
        f.write(meta(EXPLICIT) + mr_header() + image_attributes())
        f.write(struct.pack("<HH", 0x7FE0, 0x0010) + b"OW\0\0" + struct.pack("<I", 0xFFFFFFF0))
        f.truncate(8 << 30)


def deep_tree(path, levels=2100):
    os.mkdir(path)
    here = os.getcwd()
    os.chdir(path)
    for _ in range(levels):
        os.mkdir("d")
        os.chdir("d")
    with open("deepest.dcm", "wb") as f:
        f.write(b"not reached")
    os.chdir(here)


WRITERS = {
    "deep_sequences.dcm": deep_sequences,
    "deep_implicit.dcm": deep_implicit,
    "sparse_preamble.dcm": sparse_preamble,
    "huge_pixel_data.dcm": huge_pixel_data,
    "deep_tree": deep_tree,
}

if __name__ == "__main__":
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name in sys.argv[2:] or list(WRITERS):
        WRITERS[name](os.path.join(out, name))
