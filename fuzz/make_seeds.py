#!/usr/bin/python3
# Writes the hand-made seeds: DICOM via pydicom and .vtp (run: /usr/bin/python3 fuzz/make_seeds.py
# [--enhanced DIR-of-flowlens-cli-enhanced-phantom] [corpus dir, default fuzz/corpus]).

import copy
import struct
import sys
from pathlib import Path

import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.sequence import Sequence
from pydicom.uid import (UID, DeflatedExplicitVRLittleEndian, ExplicitVRBigEndian,
                         ExplicitVRLittleEndian, ImplicitVRLittleEndian, RLELossless)

MR_IMAGE = UID("1.2.840.10008.5.1.4.1.1.4")
MEDIA_DIRECTORY = UID("1.2.840.10008.1.3.10")
ROOT = "1.2.826.0.1.3680043.9.7433.42."  # fixed UIDs so the seeds are reproducible


def file_meta(sop_class, sop_instance, syntax):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = sop_class
    meta.MediaStorageSOPInstanceUID = sop_instance
    meta.TransferSyntaxUID = syntax
    meta.ImplementationClassUID = ROOT + "0"
    return meta


def mr_image(number, syntax, phase=True):
    """A 4x4 Siemens-style phase (or magnitude) image with plane geometry."""
    ds = Dataset()
    ds.file_meta = file_meta(MR_IMAGE, ROOT + "1." + str(number), syntax)
    ds.SOPClassUID = MR_IMAGE
    ds.SOPInstanceUID = ds.file_meta.MediaStorageSOPInstanceUID
    ds.StudyInstanceUID = ROOT + "2"
    ds.SeriesInstanceUID = ROOT + "3." + str(number)
    ds.FrameOfReferenceUID = ROOT + "4"
    ds.Modality = "MR"
    ds.Manufacturer = "SIEMENS"
    ds.PatientName = "Fuzz^Seed"
    ds.PatientID = "FUZZ"
    ds.SeriesNumber = number
    ds.InstanceNumber = 1
    ds.ImageType = ["ORIGINAL", "PRIMARY", "P" if phase else "M", "ND"]
    ds.SequenceName = "fl3d1r_v150in" if phase else "fl3d1r"
    ds.ImagePositionPatient = [-10.0, -20.5, 30.25]
    ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
    ds.PixelSpacing = [1.5, 1.5]
    ds.SliceThickness = 2.0
    ds.TriggerTime = 40.0
    ds.RescaleSlope = 2
    ds.RescaleIntercept = -4096
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.Rows = 4
    ds.Columns = 4
    ds.BitsAllocated = 16
    ds.BitsStored = 12
    ds.HighBit = 11
    ds.PixelRepresentation = 0
    ds.PixelData = (np.arange(16, dtype=np.uint16) * 256).tobytes()
    return ds


def save(ds, path):
    syntax = ds.file_meta.TransferSyntaxUID
    ds.is_little_endian = syntax != ExplicitVRBigEndian
    ds.is_implicit_VR = syntax == ImplicitVRLittleEndian
    ds.save_as(path, write_like_original=False)


def nested_sequences():
    """Implicit VR with sequences three deep, undefined lengths, an empty item and private data."""
    ds = mr_image(5, ImplicitVRLittleEndian, phase=False)
    leaf = Dataset()
    leaf.ReferencedSOPClassUID = MR_IMAGE
    leaf.ReferencedSOPInstanceUID = ROOT + "1.1"
    middle = Dataset()
    middle.CodeValue = "cm/s"
    middle.CodingSchemeDesignator = "UCUM"
    middle.ReferencedImageSequence = Sequence([leaf, Dataset()])
    outer = Dataset()
    outer.RealWorldValueSlope = 0.5
    outer.RealWorldValueIntercept = -100.0
    outer.MeasurementUnitsCodeSequence = Sequence([middle])
    ds.RealWorldValueMappingSequence = Sequence([outer])
    ds.add_new(0x00190010, "LO", "GEMS_ACQU_01")
    ds.add_new(0x001910CC, "SS", 1500)
    ds.add_new(0x00430010, "LO", "GEMS_PARM_01")
    ds.add_new(0x00431030, "SS", 8)
    for owner, keyword in ((ds, "RealWorldValueMappingSequence"),
                           (outer, "MeasurementUnitsCodeSequence"),
                           (middle, "ReferencedImageSequence")):
        element = owner[keyword]
        element.is_undefined_length = True
        for item in element.value:
            item.is_undefined_length_sequence_item = True
    return ds


def dicomdir():
    """A Media Storage Directory with patient, study, series and image records."""
    ds = Dataset()
    ds.file_meta = file_meta(MEDIA_DIRECTORY, ROOT + "9", ExplicitVRLittleEndian)
    ds.FileSetID = "FUZZ"
    ds.OffsetOfTheFirstDirectoryRecordOfTheRootDirectoryEntity = 0
    ds.OffsetOfTheLastDirectoryRecordOfTheRootDirectoryEntity = 0
    ds.FileSetConsistencyFlag = 0
    records = []
    for kind, extra in (("PATIENT", {"PatientID": "FUZZ", "PatientName": "Fuzz^Seed"}),
                        ("STUDY", {"StudyInstanceUID": ROOT + "2", "StudyDate": "20240101"}),
                        ("SERIES", {"SeriesInstanceUID": ROOT + "3.1", "Modality": "MR"}),
                        ("IMAGE", {"ReferencedFileID": ["SUB", "IMG00001"]}),
                        ("IMAGE", {"ReferencedFileID": ["IMG00002"]})):
        r = Dataset()
        r.OffsetOfTheNextDirectoryRecord = 0
        r.RecordInUseFlag = 0xFFFF
        r.OffsetOfReferencedLowerLevelDirectoryEntity = 0
        r.DirectoryRecordType = kind
        for key, value in extra.items():
            setattr(r, key, value)
        if kind == "IMAGE":
            r.ReferencedSOPClassUIDInFile = MR_IMAGE
            r.ReferencedSOPInstanceUIDInFile = ROOT + "1.1"
            r.ReferencedTransferSyntaxUIDInFile = ExplicitVRLittleEndian
        records.append(r)
    ds.DirectoryRecordSequence = Sequence(records)
    return ds


VTP_HEAD = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="{order}"'
            ' header_type="{header}">\n<PolyData>\n')
POINTS = [(0, 0, 0), (10, 0, 0), (0, 10, 0), (0, 0, 10)]
TRIANGLES = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]


def ascii_vtp(cells):
    """ASCII poly data with the given cell kind (Polys or Lines) and point data."""
    cells_text = " ".join(" ".join(map(str, c)) for c in TRIANGLES)
    offsets = " ".join(str(3 * (i + 1)) for i in range(len(TRIANGLES)))
    points = " ".join(" ".join(map(str, p)) for p in POINTS)
    lines, polys = (0, len(TRIANGLES)) if cells == "Polys" else (len(TRIANGLES), 0)
    return (VTP_HEAD.format(order="LittleEndian", header="UInt32") +
            f'<Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="{lines}"'
            f' NumberOfStrips="0" NumberOfPolys="{polys}">\n' +
            '<PointData Normals="Normals" Scalars="region">\n'
            '<DataArray type="Float32" Name="Normals" NumberOfComponents="3" format="ascii">'
            '0 0 1 1 0 0 0 1 0 0 0 -1</DataArray>\n'
            '<DataArray type="Int32" Name="region" format="ascii">1 1 2 2</DataArray>\n'
            '</PointData>\n<Points>\n'
            '<DataArray type="Float32" NumberOfComponents="3" format="ascii">'
            f'{points}</DataArray>\n'
            f'</Points>\n<{cells}>\n'
            f'<DataArray type="Int64" Name="connectivity" format="ascii">{cells_text}</DataArray>\n'
            f'<DataArray type="Int64" Name="offsets" format="ascii">{offsets}</DataArray>\n'
            f'</{cells}>\n</Piece>\n</PolyData>\n</VTKFile>\n')


def appended_vtp(cells, header_format="<Q", header="UInt64"):
    """Raw appended binary poly data, as our writer produces (points, connectivity, offsets)."""
    arrays = [("Float32", 'NumberOfComponents="3"', "Points",
               struct.pack("<12f", *[c for p in POINTS for c in p])),
              ("Int64", 'Name="connectivity"', cells,
               struct.pack(f"<{3 * len(TRIANGLES)}q", *[i for t in TRIANGLES for i in t])),
              ("Int64", 'Name="offsets"', cells,
               struct.pack(f"<{len(TRIANGLES)}q", *[3 * (i + 1) for i in range(len(TRIANGLES))]))]
    blob, declarations, offset = b"", {"Points": "", cells: ""}, 0
    for kind, attributes, section, data in arrays:
        declarations[section] += (f'<DataArray type="{kind}" {attributes} format="appended"'
                                  f' offset="{offset}"/>\n')
        chunk = struct.pack(header_format, len(data)) + data
        blob += chunk
        offset += len(chunk)
    count = "NumberOfPolys" if cells == "Polys" else "NumberOfLines"
    xml = (VTP_HEAD.format(order="LittleEndian", header=header) +
           f'<Piece NumberOfPoints="4" {count}="{len(TRIANGLES)}">\n<PointData/>\n<CellData/>\n'
           f'<Points>\n{declarations["Points"]}</Points>\n'
           f'<{cells}>\n{declarations[cells]}</{cells}>\n'
           '</Piece>\n</PolyData>\n<AppendedData encoding="raw">\n_')
    return xml.encode() + blob + b"\n</AppendedData>\n</VTKFile>\n"


def write_vtp(out):
    out.mkdir(parents=True, exist_ok=True)
    (out / "hand-ascii-triangles.vtp").write_text(ascii_vtp("Polys"))
    (out / "hand-ascii-lines.vtp").write_text(ascii_vtp("Lines"))
    (out / "hand-appended-triangles.vtp").write_bytes(appended_vtp("Polys"))
    (out / "hand-appended-lines-uint32-header.vtp").write_bytes(
        appended_vtp("Lines", "<I", "UInt32"))
    (out / "hand-empty.vtp").write_text(
        VTP_HEAD.format(order="LittleEndian", header="UInt64") +
        '<Piece NumberOfPoints="0" NumberOfPolys="0">\n<Points>\n'
        '<DataArray type="Float32" NumberOfComponents="3" format="ascii"/>\n</Points>\n'
        '</Piece>\n</PolyData>\n</VTKFile>\n')


def write_dicom(out):
    out.mkdir(parents=True, exist_ok=True)
    save(mr_image(1, ExplicitVRLittleEndian), out / "pydicom-siemens-phase-explicit.dcm")
    save(mr_image(2, ExplicitVRBigEndian, phase=False), out / "pydicom-magnitude-big-endian.dcm")
    save(mr_image(3, DeflatedExplicitVRLittleEndian), out / "pydicom-phase-deflated.dcm")
    rle = mr_image(4, ExplicitVRLittleEndian)
    rle.compress(RLELossless)
    save(rle, out / "pydicom-phase-rle.dcm")
    save(nested_sequences(), out / "pydicom-nested-sequences-implicit.dcm")
    save(dicomdir(), out / "pydicom-DICOMDIR")
    for f in sorted(out.glob("pydicom-*")):
        pydicom.dcmread(f)  # every seed must at least be readable


def merge_enhanced(files, out):
    """One Enhanced MR file holding every frame of the given ones (magnitude and velocities), so
    that a single fuzz input can pass planImport and reach decodeImport. Each frame gets its
    file's shared functional groups, which then no longer differ between the files."""
    parts = [pydicom.dcmread(f) for f in files]
    merged = parts[0]
    frames, pixels = [], b""
    for ds in parts:
        shared = ds.SharedFunctionalGroupsSequence[0]
        for item in ds.PerFrameFunctionalGroupsSequence:
            for element in shared:
                if element.tag not in item:
                    item.add(copy.deepcopy(element))
            frames.append(item)
        pixels += ds.PixelData
    merged.PerFrameFunctionalGroupsSequence = Sequence(frames)
    merged.NumberOfFrames = len(frames)
    merged.PixelData = pixels
    merged.save_as(out, write_like_original=False)


if __name__ == "__main__":
    args = sys.argv[1:]
    enhanced = None
    if args[:1] == ["--enhanced"]:
        enhanced, args = Path(args[1]), args[2:]
    corpus = Path(args[0] if args else Path(__file__).parent / "corpus")
    write_dicom(corpus / "dicom")
    write_vtp(corpus / "vtp")
    if enhanced:  # the 4 files of flowlens-cli phantom --style enhanced
        merge_enhanced(sorted(enhanced.glob("EMR_*.dcm")),
                       corpus / "dicom" / "cli-enhanced-all-components-in-one.dcm")
