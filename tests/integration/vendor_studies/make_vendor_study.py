#!/usr/bin/python3
"""Independent writer of small phase-contrast (4D flow) MRI DICOM studies in vendor conventions.

Written from the public conventions only (see README.md next to this file), not from FlowLens'
own writer or reader, so that the importer can be checked against data it did not write itself.

  /usr/bin/python3 make_vendor_study.py --style STYLE --out DIR [--size 24x20x6] [--frames 3]
        [--spacing 2.0x2.2x3.0] [--orientation sagittal|coronal|axial] [--tilt-deg 0,0,0]
        [--venc 150] [--seed 1] [--variant NAME ...]
  /usr/bin/python3 make_vendor_study.py --self-check DIR
  /usr/bin/python3 make_vendor_study.py --check-all DIR   (every style/variant, each self-checked)

Writes DIR/dicom/IM_nnnn.dcm, DIR/truth.json and DIR/truth_velocity.f32 (little-endian float32,
C order [frame][component L,P,S][k][j][i], cm/s). --self-check reads DIR/dicom back, decodes the
velocity with only the documented vendor rule (decode_study) and compares it with the truth.
Needs pydicom and numpy (Debian's /usr/bin/python3 has both).
"""
import argparse
import datetime
import json
import math
import os
import re
import sys

import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileDataset, FileMetaDataset
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian
from pydicom.uid import generate_uid as _pydicom_generate_uid

MR_STORAGE = "1.2.840.10008.5.1.4.1.1.4"
ENHANCED_MR_STORAGE = "1.2.840.10008.5.1.4.1.1.4.1"
RR_MS = 1000.0
UID_ROOT = "1.2.826.0.1.3680043.8.498."  # pydicom's root, used by generate_uid

STYLES = {
    "ge-scale": ["scale-disagrees", "with-complex-difference", "oblique-flags"],
    "philips-vector": ["pc-velocity-only", "negative-pc-velocity", "description-only"],
    "siemens-inplane": ["private-string", "no-star"],
    "siemens-xa-enhanced": ["single-object"],
    "enhanced-standard": ["pixel-value-transformation"],
}
AXES = np.eye(3)  # L, P, S
AXIS_NAMES = ["L", "P", "S"]


_UID_STATE = {"seed": "0", "n": 0}


def generate_uid():
    """Deterministic UIDs: the same command line writes the same UIDs."""
    _UID_STATE["n"] += 1
    return _pydicom_generate_uid(entropy_srcs=[_UID_STATE["seed"], str(_UID_STATE["n"])])


# ----------------------------------------------------------------------------- geometry, truth
def rot(tilt):
    a, b, c = [math.radians(x) for x in tilt]
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
    return rz @ ry @ rx


def ds_str(x):
    """A decimal string of at most 16 characters (DICOM DS)."""
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    for prec in range(14, 4, -1):
        s = "%.*g" % (prec, x)
        if len(s) <= 16:
            return s
    raise ValueError(x)


def ds_round(v):
    return np.array([float(ds_str(x)) for x in v])


class Geometry:
    def __init__(self, size, spacing, orientation, tilt, centre=(-20.0, 10.0, 5.0)):
        self.nx, self.ny, self.nz = size
        self.sx, self.sy, self.sz = spacing
        base = {"sagittal": ((0, 1, 0), (0, 0, -1)), "coronal": ((1, 0, 0), (0, 0, -1)),
                "axial": ((1, 0, 0), (0, 1, 0))}[orientation]
        r = rot(tilt)
        # The directions written to the header (DS, 16 characters) are the truth.
        self.row = ds_round(r @ np.array(base[0], float))
        self.col = ds_round(r @ np.array(base[1], float))
        self.normal = np.cross(self.row, self.col)
        self.normal /= np.linalg.norm(self.normal)
        c = np.array(centre, float)
        self.origin = ds_round(c - 0.5 * ((self.nx - 1) * self.sx * self.row + (self.ny - 1) * self.sy * self.col
                                          + (self.nz - 1) * self.sz * self.normal))
        self.centre = c

    def ipp(self, k):
        return ds_round(self.origin + k * self.sz * self.normal)

    def positions(self):
        k, j, i = np.meshgrid(np.arange(self.nz), np.arange(self.ny), np.arange(self.nx), indexing="ij")
        ipps = np.array([self.ipp(kk) for kk in range(self.nz)])  # as written
        return (ipps[k] + i[..., None] * self.sx * self.row + j[..., None] * self.sy * self.col)


def velocity_field(pos, t_ms, centre, venc):
    """Analytic velocity (cm/s) along L, P, S at positions pos[..., 3] (mm), time t_ms."""
    q = (pos - centre) / 30.0
    w = 2 * math.pi * t_ms / RR_MS
    g = np.exp(-(q ** 2).sum(-1) / 4.0)
    a = venc / 150.0
    vl = a * 40 * (0.6 + 0.4 * math.sin(w + 0.3)) * (1 + 0.5 * q[..., 1]) * g + a * 8 * q[..., 2]
    vp = a * -25 * (0.5 + 0.5 * math.cos(w - 0.7)) * (1 + 0.4 * q[..., 2]) + a * 10 * q[..., 0]
    vs = a * 60 * (0.3 + 0.7 * math.sin(w / 2 + 0.5)) * g - a * 15 * q[..., 1] * (1 + 0.3 * math.cos(w))
    return np.stack([vl, vp, vs])  # (3, nz, ny, nx)


def magnitude_field(pos, centre, t_ms):
    q = (pos - centre) / 20.0
    return 1000 + 500 * np.exp(-(q ** 2).sum(-1)) + 50 * math.cos(2 * math.pi * t_ms / RR_MS)


# ----------------------------------------------------------------------------- DICOM helpers
class Writer:
    def __init__(self, args, geom):
        self.args = args
        self.g = geom
        self.rng = np.random.default_rng(args.seed)
        self.study_uid = generate_uid()
        self.for_uid = generate_uid()
        self.study_date = "20240517"
        self.pending = []  # datasets to write, named in random order at the end
        self.instance = 0

    def base(self, sop_class, manufacturer, series_uid, series_number, series_desc, series_time):
        meta = FileMetaDataset()
        meta.MediaStorageSOPClassUID = sop_class
        meta.MediaStorageSOPInstanceUID = generate_uid()
        meta.TransferSyntaxUID = ExplicitVRLittleEndian
        meta.ImplementationClassUID = UID_ROOT + "1"
        meta.ImplementationVersionName = "VENDORSTUDY1"
        ds = FileDataset("x", {}, file_meta=meta, preamble=b"\0" * 128)
        ds.is_little_endian = True
        ds.is_implicit_VR = False
        ds.SpecificCharacterSet = "ISO_IR 100"
        ds.SOPClassUID = sop_class
        ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
        ds.StudyDate = ds.SeriesDate = ds.AcquisitionDate = ds.ContentDate = self.study_date
        ds.StudyTime = "101500"
        ds.SeriesTime = series_time
        ds.AcquisitionTime = ds.ContentTime = series_time
        ds.AccessionNumber = ""
        ds.Modality = "MR"
        ds.Manufacturer = manufacturer
        ds.InstitutionName = "Phantom Institute"
        ds.ReferringPhysicianName = ""
        ds.StationName = "PHANTOM1"
        ds.StudyDescription = "4D flow phantom"
        ds.SeriesDescription = series_desc
        ds.ManufacturerModelName = {"GE MEDICAL SYSTEMS": "DISCOVERY MR750", "SIEMENS": "Prisma",
                                    "Philips Medical Systems": "Ingenia Ambition X"}.get(manufacturer, "Model")
        ds.PatientName = "Phantom^Flow"
        ds.PatientID = "VS%04d" % self.args.seed
        ds.PatientBirthDate = ""
        ds.PatientSex = "O"
        ds.PatientWeight = 70
        ds.StudyInstanceUID = self.study_uid
        ds.SeriesInstanceUID = series_uid
        ds.StudyID = "1"
        ds.SeriesNumber = series_number
        ds.FrameOfReferenceUID = self.for_uid
        ds.PositionReferenceIndicator = ""
        ds.PatientPosition = "HFS"
        ds.BodyPartExamined = "HEART"
        return ds

    def classic_geometry(self, ds, k):
        g = self.g
        ds.ImagePositionPatient = [ds_str(x) for x in g.ipp(k)]
        ds.ImageOrientationPatient = [ds_str(x) for x in list(g.row) + list(g.col)]
        ds.PixelSpacing = [ds_str(g.sy), ds_str(g.sx)]  # row spacing, column spacing
        ds.SliceThickness = ds_str(g.sz)
        ds.SpacingBetweenSlices = ds_str(g.sz)
        ds.SliceLocation = ds_str(float(np.dot(g.ipp(k), g.normal)))

    def mr_common(self, ds):
        ds.ScanningSequence = "GR"
        ds.SequenceVariant = "SP"
        ds.ScanOptions = "CG"
        ds.MRAcquisitionType = "3D"
        ds.RepetitionTime = "5.2"
        ds.EchoTime = "2.5"
        ds.EchoTrainLength = 1
        ds.NumberOfAverages = "1"
        ds.ImagingFrequency = "123.2"
        ds.ImagedNucleus = "1H"
        ds.MagneticFieldStrength = "3"
        ds.FlipAngle = "15"
        ds.HeartRate = 60
        ds.NominalInterval = int(RR_MS)
        ds.CardiacNumberOfImages = self.args.frames
        ds.PatientPosition = "HFS"

    def pixels(self, ds, arr, bits_stored, signed):
        ds.SamplesPerPixel = 1
        ds.PhotometricInterpretation = "MONOCHROME2"
        ds.Rows = self.g.ny
        ds.Columns = self.g.nx
        ds.BitsAllocated = 16
        ds.BitsStored = bits_stored
        ds.HighBit = bits_stored - 1
        ds.PixelRepresentation = 1 if signed else 0
        lo, hi = ((-(1 << (bits_stored - 1)), (1 << (bits_stored - 1)) - 1) if signed else (0, (1 << bits_stored) - 1))
        a = np.asarray(arr)
        if a.min() < lo or a.max() > hi:
            raise SystemExit("internal: stored value out of range %s..%s: %s..%s" % (lo, hi, a.min(), a.max()))
        ds.PixelData = a.astype("<i2" if signed else "<u2").tobytes()

    def emit(self, ds):
        self.instance += 1
        self.pending.append(ds)

    def save_all(self, out):
        d = os.path.join(out, "dicom")
        os.makedirs(d, exist_ok=True)
        for name in os.listdir(d):
            if name.endswith(".dcm"):
                os.remove(os.path.join(d, name))
        order = self.rng.permutation(len(self.pending))
        names = []
        for n, idx in enumerate(order):
            name = "IM_%04d.dcm" % (n + 1)
            self.pending[idx].save_as(os.path.join(d, name), write_like_original=False)
            names.append(name)
        return sorted(names)


def put_private(ds, group, creator, block, elem, vr, value):
    """Private element (group, block<<8 | elem) with its creator at (group, block)."""
    ctag = (group, block)
    if ctag in ds:
        if ds[ctag].value != creator:
            raise SystemExit("internal: private block clash")
    else:
        ds.add_new(ctag, "LO", creator)
    ds.add_new((group, (block << 8) | elem), vr, value)


# ----------------------------------------------------------------------------- truth per style
def siemens_directions(orientation, row, col, normal, codes):
    """Encoded unit direction (what a positive stored value means) of each Siemens code.

    vendor-dicom.md 'encoding direction' + 'sign': codes are relative to the image; in-plane
    codes use whichever of row/col lies closest to the named patient axis, signed towards the
    named direction; SlicerHeart-verified signs: sagittal through->L, ap->P, fh->S; coronal
    rl->R (sic), through->P, fh->S; axial (unverified) through->S, rl->L, ap->P."""
    through_axis = {"sagittal": 0, "coronal": 1, "axial": 2}[orientation]
    out = []
    for code in codes:
        if code == "in":
            e = normal * (1 if normal[through_axis] > 0 else -1)
        else:
            a = {"rl": 0, "ap": 1, "fh": 2}[code]
            e = row if abs(row[a]) >= abs(col[a]) else col
            target = -1 if (code == "rl" and orientation == "coronal") else 1
            e = e * (1 if e[a] * target > 0 else -1)
        out.append(np.array(e, float))
    return out


SIEMENS_CODES = {"sagittal": ["in", "ap", "fh"], "coronal": ["rl", "in", "fh"], "axial": ["rl", "ap", "in"]}
SIEMENS_LONG = {"in": "through", "rl": "inplane_rl", "ap": "inplane_ap", "fh": "inplane_fh"}


# ----------------------------------------------------------------------------- style writers
def write_ge(w, truth_v, mag, trig):
    a, g = w.args, w.g
    variants = set(a.variant)
    venc_mm = int(round(a.venc * 10))
    scale = venc_mm / math.pi
    if "scale-disagrees" in variants:
        scale *= 1.10
    flags = [9, 10, 11] if "oblique-flags" in variants else [3, 4, 5]
    series = [("mag", 2, None), ("RL", flags[0], 0), ("AP", flags[1], 1), ("SI", flags[2], 2)]
    if "with-complex-difference" in variants:
        series.append(("CD", 7, None))
    series_time = "103012"
    notes = ["GE: pixel = velocity in mm/s (signed 16 bit, no rescale); (0019,10E2) = VENC_mm_s/pi%s." %
             (" x 1.10 (scale-disagrees: scale*pi is 10% above (0019,10CC); the pixel is still mm/s)"
              if "scale-disagrees" in variants else "")]
    if "oblique-flags" in variants:
        notes.append("oblique-flags: velocity flags 9,10,11 (magnitude keeps flag 2); treated as R/L, A/P, S/I.")
    files_dirs = []
    for sn, (label, flag, comp) in enumerate(series):
        suid = generate_uid()
        for f in range(a.frames):
            for k in range(g.nz):
                ds = w.base(MR_STORAGE, "GE MEDICAL SYSTEMS", suid, 100 * (sn + 1) + 1,
                            "4D Flow %s" % label, series_time)
                ds.ImageType = ["ORIGINAL", "PRIMARY", "OTHER"]
                ds.SoftwareVersions = ["27", "LX", "MR Software release:DV27.0_R02"]
                w.mr_common(ds)
                ds.SequenceName = "mm4dflow"
                ds.AcquisitionNumber = 1
                ds.InstanceNumber = f * g.nz + k + 1
                ds.TriggerTime = ds_str(trig[f])
                w.classic_geometry(ds, k)
                put_private(ds, 0x0019, "GEMS_ACQU_01", 0x10, 0xCC, "SS", venc_mm)
                put_private(ds, 0x0019, "GEMS_ACQU_01", 0x10, 0xE2, "DS", ds_str(scale))
                put_private(ds, 0x0043, "GEMS_PARM_01", 0x10, 0x30, "SS", flag)
                if comp is None:
                    img = mag[f, k] if flag == 2 else 0.3 * mag[f, k]
                    arr = np.rint(img)
                else:
                    arr = np.rint(truth_v[f, comp, k] * 10.0)  # mm/s
                w.pixels(ds, arr, 16, True)
                w.emit(ds)
        if comp is not None:
            files_dirs.append(AXES[comp])
    return files_dirs, 0.1, notes


def write_philips(w, truth_v, mag, trig):
    a, g = w.args, w.g
    variants = set(a.variant)
    neg = 1 if "negative-pc-velocity" in variants else None  # A/P component encoded towards A
    labels = ["RL", "AP", "FH"]
    dirs = [AXES[c] * (-1 if c == neg else 1) for c in range(3)]
    separate = "description-only" in variants
    series_time = "104500"
    acq = 3
    max_slope = 0.0
    suid_single = generate_uid()
    comps = [None, 0, 1, 2]
    notes = ["Philips: stored 12 bit unsigned; v(cm/s) = stored*RescaleSlope + RescaleIntercept, slope "
             "2*VENC/4095*(1+1e-4*frame index) differs per trigger phase; intercept -VENC. (2005,140F) creator "
             "'Philips MR Imaging DD 005' at (2005,0014) (as in real exports); (2005,1011) creator 'Philips MR "
             "Imaging DD 001'."]
    if separate:
        notes.append("description-only: no (2005,140F) and no (2001,101A); one series per component, "
                     "SeriesDescription ends _RL/_AP/_FH.")
    else:
        notes.append("All four image types (magnitude + 3 velocity) are in ONE series (as Philips exports); "
                     "tell them apart per image.")
    if neg is not None:
        notes.append("negative-pc-velocity: the A/P component has PC Velocity 0\\-VENC\\0 and "
                     "(0018,9090) = (0,-1,0): positive stored value points to A.")
    for sn, comp in enumerate(comps):
        suid = generate_uid() if separate else suid_single
        for f in range(a.frames):
            for k in range(g.nz):
                desc = "4D_Flow" + ("_" + labels[comp] if (separate and comp is not None) else
                                    ("_M" if separate else ""))
                ds = w.base(MR_STORAGE, "Philips Medical Systems", suid, (sn + 1) * 100 + 1 if separate else 1401,
                            desc, series_time)
                ds.SoftwareVersions = ["5.6.1", "5.6.1.2"]
                w.mr_common(ds)
                ds.SequenceName = ""
                ds.AcquisitionNumber = acq
                ds.InstanceNumber = (sn * a.frames + f) * g.nz + k + 1
                ds.TriggerTime = ds_str(trig[f])
                w.classic_geometry(ds, k)
                put_private(ds, 0x2001, "Philips Imaging DD 001", 0x10, 0x08, "IS", str(f + 1))
                put_private(ds, 0x2001, "Philips Imaging DD 001", 0x10, 0x16, "SS", 3)
                if comp is None:
                    ds.ImageType = ["ORIGINAL", "PRIMARY", "M_PCA", "M", "PCA"]
                    put_private(ds, 0x2005, "Philips MR Imaging DD 001", 0x10, 0x11, "CS", "M")
                    if not separate:
                        put_private(ds, 0x2001, "Philips Imaging DD 001", 0x10, 0x1A, "FL",
                                    [float(a.venc)] * 3)
                    ds.RescaleIntercept = "0"
                    ds.RescaleSlope = "1"
                    ds.RescaleType = "normalized"
                    w.pixels(ds, np.rint(mag[f, k]), 12, False)
                else:
                    ds.ImageType = ["ORIGINAL", "PRIMARY", "VELOCITY MAP", "P", "PCA"]
                    put_private(ds, 0x2005, "Philips MR Imaging DD 001", 0x10, 0x11, "CS", "P")
                    if not separate:
                        pcv = [0.0, 0.0, 0.0]
                        pcv[comp] = float(a.venc) * (-1 if comp == neg else 1)
                        put_private(ds, 0x2001, "Philips Imaging DD 001", 0x10, 0x1A, "FL", pcv)
                    if not separate and "pc-velocity-only" not in variants:
                        item = Dataset()
                        item.VelocityEncodingDirection = [float(x) for x in dirs[comp]]
                        item.add_new((0x2001, 0x0010), "LO", "Philips Imaging DD 001")
                        item.add_new((0x2001, 0x1008), "IS", str(f + 1))
                        put_private(ds, 0x2005, "Philips MR Imaging DD 005", 0x14, 0x0F, "SQ", Sequence([item]))
                    slope = 2.0 * a.venc / 4095.0 * (1 + 1e-4 * f)
                    slope = float(ds_str(slope))
                    inter = -float(a.venc)
                    max_slope = max(max_slope, slope)
                    ds.RescaleIntercept = ds_str(inter)
                    ds.RescaleSlope = ds_str(slope)
                    ds.RescaleType = "cm/s"
                    vals = np.tensordot(dirs[comp], truth_v[f, :, k], axes=(0, 0))
                    stored = np.rint((vals - inter) / slope)
                    w.pixels(ds, stored, 12, False)
                w.emit(ds)
    return dirs, max_slope, notes


def write_siemens(w, truth_v, mag, trig):
    a, g = w.args, w.g
    variants = set(a.variant)
    codes = SIEMENS_CODES[a.orientation]
    dirs = siemens_directions(a.orientation, g.row, g.col, g.normal, codes)
    venc = int(round(a.venc))
    star = "" if "no-star" in variants else "*"
    series_time = "110203"
    notes = ["Siemens classic: v = (stored*2 - 4096)/4096*VENC along the encoded direction (codes relative to "
             "the image, SlicerHeart sign table)."]
    if a.orientation == "axial":
        notes.append("axial slab: sign convention unverified (through->S, rl->L, ap->P assumed).")
    if "private-string" in variants:
        notes.append("private-string: SequenceName *fl3d1 for velocity; VENC/direction in (0051,1014) SH "
                     "(SIEMENS MR HEADER).")
    if "no-star" in variants:
        notes.append("no-star: SequenceName without the leading '*'.")
    series = [None] + list(range(3))
    for sn, c in enumerate(series):
        suid = generate_uid()
        for f in range(a.frames):
            for k in range(g.nz):
                if c is None:
                    desc = "fl3d_4dflow_MAG"
                else:
                    desc = "fl3d_4dflow_P_%s" % codes[c].upper()
                ds = w.base(MR_STORAGE, "SIEMENS", suid, 20 + sn, desc, series_time)
                ds.SoftwareVersions = "syngo MR E11"
                w.mr_common(ds)
                ds.AcquisitionNumber = 1
                ds.InstanceNumber = f * g.nz + k + 1
                ds.TriggerTime = ds_str(trig[f])
                w.classic_geometry(ds, k)
                if c is None:
                    ds.ImageType = ["ORIGINAL", "PRIMARY", "M", "ND"]
                    ds.SequenceName = star + "fl3d1r3"
                    ds.RescaleIntercept = "0"
                    ds.RescaleSlope = "1"
                    ds.RescaleType = "US"
                    w.pixels(ds, np.rint(mag[f, k]), 12, False)
                else:
                    ds.ImageType = ["ORIGINAL", "PRIMARY", "P", "ND"]
                    if "private-string" in variants:
                        ds.SequenceName = star + "fl3d1"
                        put_private(ds, 0x0051, "SIEMENS MR HEADER", 0x10, 0x14, "SH",
                                    "v%d_%s" % (venc, SIEMENS_LONG[codes[c]]))
                    else:
                        ds.SequenceName = "%sfl3d1_v%d%s" % (star, venc, codes[c])
                    ds.RescaleIntercept = "-4096"
                    ds.RescaleSlope = "2"
                    ds.RescaleType = "US"
                    vals = np.tensordot(dirs[c], truth_v[f, :, k], axes=(0, 0))
                    stored = np.rint((vals / a.venc * 4096.0 + 4096.0) / 2.0)
                    w.pixels(ds, stored, 12, False)
                w.emit(ds)
    return dirs, 2.0 * a.venc / 4096.0, notes


# ----------------------------------------------------------------------------- enhanced MR
def code_item(value, scheme, meaning):
    it = Dataset()
    it.CodeValue = value
    it.CodingSchemeDesignator = scheme
    it.CodeMeaning = meaning
    return it


def enhanced_object(w, manufacturer, suid, sn, desc, frames_spec, image_type, signed, bits,
                    orientation_per_frame, xa_private):
    """One Enhanced MR Image object. frames_spec: list of dicts with keys
    k, f, stack, kind ('MAGNITUDE'|'PHASE'), pixels (stored array), slope, inter, rwvm (None or
    (slope, inter, unit)), venc_dir (None or vector), flow_string, venc."""
    a, g = w.args, w.g
    ds = w.base(ENHANCED_MR_STORAGE, manufacturer, suid, sn, desc, "112233")
    del ds.AcquisitionDate, ds.AcquisitionTime
    ds.SoftwareVersions = "syngo MR XA20" if xa_private else "PhantomWriter 1"
    ds.DeviceSerialNumber = "12345"
    ds.ImageType = image_type
    ds.InstanceNumber = 1
    ds.AcquisitionNumber = 1
    ds.AcquisitionDateTime = w.study_date + "112233.000000"
    ds.AcquisitionDuration = 300.0
    ds.ContentQualification = "PRODUCT"
    ds.ResonantNucleus = "1H"
    ds.KSpaceFiltering = "NONE"
    ds.MagneticFieldStrength = "3"
    ds.ApplicableSafetyStandardAgency = "IEC"
    ds.ImageComments = ""
    ds.BurnedInAnnotation = "NO"
    ds.LossyImageCompression = "00"
    ds.PresentationLUTShape = "IDENTITY"
    ds.PixelPresentation = "MONOCHROME"
    ds.VolumetricProperties = "VOLUME"
    ds.VolumeBasedCalculationTechnique = "NONE"
    kinds = {fs["kind"] for fs in frames_spec}
    ds.ComplexImageComponent = kinds.pop() if len(kinds) == 1 else "MIXED"
    ds.AcquisitionContrast = "FLOW_ENCODED"
    # MR Pulse Sequence module
    ds.PulseSequenceName = "fl3d_flow"
    ds.MRAcquisitionType = "3D"
    ds.EchoPulseSequence = "GRADIENT"
    ds.MultiPlanarExcitation = "NO"
    ds.PhaseContrast = "YES"
    ds.VelocityEncodingAcquisitionSequence = Sequence([Dataset() for _ in range(3)])
    for it, e in zip(ds.VelocityEncodingAcquisitionSequence, AXES):
        it.VelocityEncodingDirection = [float(x) for x in e]
    ds.TimeOfFlightContrast = "NO"
    ds.SteadyStatePulseSequence = "NONE"
    ds.EchoPlanarPulseSequence = "NO"
    ds.SaturationRecovery = "NO"
    ds.SpectrallySelectedSuppression = "NONE"
    ds.OversamplingPhase = "NONE"
    ds.GeometryOfKSpaceTraversal = "RECTILINEAR"
    ds.SegmentedKSpaceTraversal = "PARTIAL"
    ds.RectilinearPhaseEncodeReordering = "LINEAR"
    ds.NumberOfKSpaceTrajectories = 1
    ds.CoverageOfKSpace = "FULL"
    ds.BodyPartExamined = "HEART"
    # Cardiac synchronisation module
    ds.CardiacSynchronizationTechnique = "RETROSPECTIVE"
    ds.CardiacSignalSource = "ECG"
    ds.CardiacRRIntervalSpecified = RR_MS
    ds.CardiacBeatRejectionTechnique = "NONE"
    ds.LowRRValue = 800
    ds.HighRRValue = 1200
    ds.IntervalsAcquired = 100
    ds.IntervalsRejected = 0
    ds.AcquisitionContextSequence = Sequence()
    ds.NumberOfFrames = len(frames_spec)
    # Dimensions: stack, in-stack position, temporal position.
    dim_uid = generate_uid()
    org = Dataset()
    org.DimensionOrganizationUID = dim_uid
    ds.DimensionOrganizationSequence = Sequence([org])
    ds.DimensionOrganizationType = "3D_TEMPORAL"
    dims = []
    for ptr, desc_ in ((0x00209056, "Stack ID"), (0x00209057, "In-Stack Position Number"),
                       (0x00209128, "Temporal Position Index")):
        d = Dataset()
        d.DimensionOrganizationUID = dim_uid
        d.DimensionIndexPointer = ptr
        d.FunctionalGroupPointer = 0x00209111
        d.DimensionDescriptionLabel = desc_
        dims.append(d)
    ds.DimensionIndexSequence = Sequence(dims)

    shared = Dataset()
    pm = Dataset()
    pm.PixelSpacing = [ds_str(g.sy), ds_str(g.sx)]
    pm.SliceThickness = ds_str(g.sz)
    pm.SpacingBetweenSlices = ds_str(g.sz)
    shared.PixelMeasuresSequence = Sequence([pm])
    po = Dataset()
    po.ImageOrientationPatient = [ds_str(x) for x in list(g.row) + list(g.col)]
    if not orientation_per_frame:
        shared.PlaneOrientationSequence = Sequence([po])
    fa = Dataset()
    fa.AnatomicRegionSequence = Sequence([code_item("80891009", "SCT", "Heart")])
    fa.FrameLaterality = "U"
    shared.FrameAnatomySequence = Sequence([fa])
    tm = Dataset()
    tm.RepetitionTime = 5.2
    tm.FlipAngle = 15
    tm.EchoTrainLength = 1
    tm.RFEchoTrainLength = 1
    tm.GradientEchoTrainLength = 1
    tm.GradientOutputType = "DB_DT"
    tm.GradientOutput = 10.0
    sar = Dataset()
    sar.SpecificAbsorptionRateDefinition = "IEC_WHOLE_BODY"
    sar.SpecificAbsorptionRateValue = 0.4
    tm.SpecificAbsorptionRateSequence = Sequence([sar])
    ops = []
    for typ in ("STATIC FIELD", "RF", "GRADIENT"):
        om = Dataset()
        om.OperatingModeType = typ
        om.OperatingMode = "IEC_NORMAL"
        ops.append(om)
    tm.OperatingModeSequence = Sequence(ops)
    shared.MRTimingAndRelatedParametersSequence = Sequence([tm])
    av = Dataset()
    av.NumberOfAverages = 1
    shared.MRAveragesSequence = Sequence([av])
    fov = Dataset()
    fov.InPlanePhaseEncodingDirection = "ROW"
    fov.MRAcquisitionFrequencyEncodingSteps = g.ny
    fov.MRAcquisitionPhaseEncodingStepsInPlane = g.nx
    fov.MRAcquisitionPhaseEncodingStepsOutOfPlane = g.nz
    fov.PercentSampling = 100.0
    fov.PercentPhaseFieldOfView = 100.0
    shared.MRFOVGeometrySequence = Sequence([fov])
    im = Dataset()
    im.MagnetizationTransfer = "NONE"
    im.BloodSignalNulling = "NO"
    im.Tagging = "NONE"
    im.TransmitterFrequency = 123.2
    im.PixelBandwidth = 600.0
    shared.MRImagingModifierSequence = Sequence([im])
    rc = Dataset()
    rc.ReceiveCoilName = "Body18"
    rc.ReceiveCoilManufacturerName = manufacturer
    rc.ReceiveCoilType = "MULTICOIL"
    rc.QuadratureReceiveCoil = "NO"
    mc = Dataset()
    mc.MultiCoilElementName = "B1"
    mc.MultiCoilElementUsed = "YES"
    rc.MultiCoilDefinitionSequence = Sequence([mc])
    shared.MRReceiveCoilSequence = Sequence([rc])
    tc = Dataset()
    tc.TransmitCoilName = "Body"
    tc.TransmitCoilManufacturerName = manufacturer
    tc.TransmitCoilType = "BODY"
    shared.MRTransmitCoilSequence = Sequence([tc])
    ec = Dataset()
    ec.EffectiveEchoTime = 2.5
    shared.MREchoSequence = Sequence([ec])
    mo = Dataset()
    mo.InversionRecovery = "NO"
    mo.FlowCompensation = "NONE"
    mo.Spoiling = "RF"
    mo.T2Preparation = "NO"
    mo.SpectrallySelectedExcitation = "NONE"
    mo.SpatialPresaturation = "NONE"
    mo.PartialFourier = "NO"
    mo.ParallelAcquisition = "NO"
    shared.MRModifierSequence = Sequence([mo])
    ds.SharedFunctionalGroupsSequence = Sequence([shared])

    per = []
    pix = []
    t0 = datetime.datetime(2024, 5, 17, 11, 22, 33)
    for fs in frames_spec:
        it = Dataset()
        fc = Dataset()
        tt = fs["f"] * RR_MS / a.frames
        fc.FrameAcquisitionDateTime = (t0 + datetime.timedelta(milliseconds=tt)).strftime("%Y%m%d%H%M%S.%f")
        fc.FrameReferenceDateTime = fc.FrameAcquisitionDateTime
        fc.FrameAcquisitionDuration = RR_MS / a.frames
        fc.StackID = str(fs["stack"])
        fc.InStackPositionNumber = fs["k"] + 1
        fc.TemporalPositionIndex = fs["f"] + 1
        fc.DimensionIndexValues = [fs["stack"], fs["k"] + 1, fs["f"] + 1]
        it.FrameContentSequence = Sequence([fc])
        pp = Dataset()
        pp.ImagePositionPatient = [ds_str(x) for x in g.ipp(fs["k"])]
        it.PlanePositionSequence = Sequence([pp])
        if orientation_per_frame:
            po2 = Dataset()
            po2.ImageOrientationPatient = list(po.ImageOrientationPatient)
            it.PlaneOrientationSequence = Sequence([po2])
        cs = Dataset()
        cs.NominalCardiacTriggerDelayTime = tt
        cs.NominalPercentageOfCardiacPhase = 100.0 * fs["f"] / a.frames
        cs.ActualCardiacTriggerDelayTime = tt
        cs.IntervalsAcquired = 100
        cs.IntervalsRejected = 0
        cs.HeartRate = 60
        cs.RRIntervalTimeNominal = RR_MS
        it.CardiacSynchronizationSequence = Sequence([cs])
        ft = Dataset()
        ft.FrameType = ["ORIGINAL", "PRIMARY", image_type[2], "NONE"]
        ft.PixelPresentation = "MONOCHROME"
        ft.VolumetricProperties = "VOLUME"
        ft.VolumeBasedCalculationTechnique = "NONE"
        ft.ComplexImageComponent = fs["kind"]
        ft.AcquisitionContrast = "FLOW_ENCODED"
        it.MRImageFrameTypeSequence = Sequence([ft])
        pv = Dataset()
        pv.RescaleIntercept = ds_str(fs["inter"])
        pv.RescaleSlope = ds_str(fs["slope"])
        pv.RescaleType = fs.get("rescale_type", "US")
        it.PixelValueTransformationSequence = Sequence([pv])
        if fs.get("rwvm"):
            rs, ri, unit = fs["rwvm"]
            rw = Dataset()
            vr = "SS" if signed else "US"
            lo, hi = ((-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1))
            rw.add_new(0x00409216, vr, lo)
            rw.add_new(0x00409211, vr, hi)
            rw.RealWorldValueIntercept = float(ri)
            rw.RealWorldValueSlope = float(rs)
            rw.LUTExplanation = "velocity" if unit == "cm/s" else "magnitude"
            rw.LUTLabel = "VEL" if unit == "cm/s" else "MAG"
            rw.MeasurementUnitsCodeSequence = Sequence([
                code_item("cm/s", "UCUM", "centimeter per second") if unit == "cm/s"
                else code_item("1", "UCUM", "no units")])
            it.RealWorldValueMappingSequence = Sequence([rw])
        if fs.get("venc_dir") is not None:
            ve = Dataset()
            ve.VelocityEncodingDirection = [float(x) for x in fs["venc_dir"]]
            ve.VelocityEncodingMinimumValue = -float(fs["venc"])
            ve.VelocityEncodingMaximumValue = float(fs["venc"])
            it.MRVelocityEncodingSequence = Sequence([ve])
        if xa_private:
            sdi = Dataset()
            sdi.add_new((0x0021, 0x0011), "LO", "SIEMENS MR SDI 02")
            if fs.get("flow_string"):
                sdi.add_new((0x0021, 0x1129), "SH", fs["flow_string"])
                sdi.add_new((0x0021, 0x1134), "FD", float(fs["venc"]))
            put_private(it, 0x0021, "SIEMENS MR SDI 02", 0x11, 0xFE, "SQ", Sequence([sdi]))
        per.append(it)
        pix.append(fs["pixels"])
    ds.PerFrameFunctionalGroupsSequence = Sequence(per)
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.Rows, ds.Columns = g.ny, g.nx
    ds.BitsAllocated = 16
    ds.BitsStored = bits
    ds.HighBit = bits - 1
    ds.PixelRepresentation = 1 if signed else 0
    arr = np.stack(pix)
    lo, hi = ((-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1))
    if arr.min() < lo or arr.max() > hi:
        raise SystemExit("internal: stored out of range")
    ds.PixelData = arr.astype("<i2" if signed else "<u2").tobytes()
    w.emit(ds)


def write_xa(w, truth_v, mag, trig):
    a, g = w.args, w.g
    codes = SIEMENS_CODES[a.orientation]
    dirs = siemens_directions(a.orientation, g.row, g.col, g.normal, codes)
    venc = int(round(a.venc))
    single = "single-object" in a.variant
    notes = ["Siemens XA enhanced: no (0018,9197); per-frame private (0021,11FE) (creator 'SIEMENS MR SDI 02' at "
             "(0021,0011)) holds (0021,1129) SH e.g. v150_through and (0021,1134) FD VENC. Stored 12 bit unsigned, "
             "per-frame Pixel Value Transformation slope 2 intercept -4096; v = value/4096*VENC. Plane Orientation "
             "in the shared groups."]
    if a.orientation == "axial":
        notes.append("axial slab: sign convention unverified (through->S, rl->L, ap->P assumed).")
    notes.append("single-object: magnitude and the 3 phase stacks in one object (Stack ID 1..4)." if single else
                 "one Enhanced MR object per component (magnitude + 3 phase), one series each.")
    comps = [None, 0, 1, 2]
    all_frames = []
    for sn, c in enumerate(comps):
        frames = []
        for f in range(a.frames):
            for k in range(g.nz):
                if c is None:
                    frames.append(dict(k=k, f=f, stack=sn + 1, kind="MAGNITUDE", pixels=np.rint(mag[f, k]),
                                       slope=1, inter=0))
                else:
                    vals = np.tensordot(dirs[c], truth_v[f, :, k], axes=(0, 0))
                    stored = np.rint((vals / a.venc * 4096.0 + 4096.0) / 2.0)
                    frames.append(dict(k=k, f=f, stack=sn + 1, kind="PHASE", pixels=stored, slope=2, inter=-4096,
                                       flow_string="v%d_%s" % (venc, SIEMENS_LONG[codes[c]]), venc=a.venc))
        if single:
            all_frames += frames
        else:
            enhanced_object(w, "SIEMENS", generate_uid(), 30 + sn,
                            "fl3d_4dflow_" + ("MAG" if c is None else "P_" + codes[c].upper()), frames,
                            ["ORIGINAL", "PRIMARY", "FLOW_ENCODED", "NONE"], False, 12, False, True)
    if single:
        enhanced_object(w, "SIEMENS", generate_uid(), 30, "fl3d_4dflow", all_frames,
                        ["ORIGINAL", "PRIMARY", "FLOW_ENCODED", "NONE"], False, 12, False, True)
    return dirs, 2.0 * a.venc / 4096.0, notes


def write_enhanced_standard(w, truth_v, mag, trig):
    a, g = w.args, w.g
    dirs = [g.row.copy(), g.col.copy(), g.normal.copy()]
    pvt = "pixel-value-transformation" in a.variant
    notes = ["Enhanced standard: one Enhanced MR object, magnitude + 3 velocity stacks (Stack ID 1..4), per-frame "
             "(0018,9197) with (0018,9090) = row direction, column direction, slice normal (LPS); Plane Orientation "
             "per frame. Stored signed 16 bit."]
    notes.append("pixel-value-transformation: no Real World Value Mapping; per-frame Pixel Value Transformation "
                 "gives cm/s (RescaleType cm/s)." if pvt else
                 "cm/s from per-frame Real World Value Mapping (slope VENC/16384*(1+1e-4*frame), intercept 0, "
                 "units UCUM cm/s); Pixel Value Transformation is identity.")
    frames = []
    max_slope = 0.0
    for sn, c in enumerate([None, 0, 1, 2]):
        for f in range(a.frames):
            for k in range(g.nz):
                if c is None:
                    frames.append(dict(k=k, f=f, stack=1, kind="MAGNITUDE", pixels=np.rint(mag[f, k]), slope=1,
                                       inter=0, rwvm=None if pvt else (1.0, 0.0, "1")))
                    continue
                slope = float(ds_str(a.venc / 16384.0 * (1 + 1e-4 * f)))
                max_slope = max(max_slope, slope)
                vals = np.tensordot(dirs[c], truth_v[f, :, k], axes=(0, 0))
                stored = np.rint(vals / slope)
                fr = dict(k=k, f=f, stack=sn + 1, kind="PHASE", pixels=stored, venc=a.venc, venc_dir=dirs[c])
                if pvt:
                    fr.update(slope=slope, inter=0, rescale_type="cm/s")
                else:
                    fr.update(slope=1, inter=0, rwvm=(slope, 0.0, "cm/s"))
                frames.append(fr)
    enhanced_object(w, "PhantomVendor", generate_uid(), 40, "4D flow enhanced", frames,
                    ["ORIGINAL", "PRIMARY", "FLOW_ENCODED", "NONE"], True, 16, True, False)
    return dirs, max_slope, notes


WRITERS = {"ge-scale": write_ge, "philips-vector": write_philips, "siemens-inplane": write_siemens,
           "siemens-xa-enhanced": write_xa, "enhanced-standard": write_enhanced_standard}


def generate(args):
    for v in args.variant:
        if v not in STYLES[args.style]:
            raise SystemExit("variant %s not known for style %s (known: %s)" % (v, args.style, STYLES[args.style]))
    size = [int(x) for x in args.size.split("x")]
    spacing = [float(x) for x in args.spacing.split("x")]
    tilt = [float(x) for x in args.tilt_deg.split(",")]
    g = Geometry(size, spacing, args.orientation, tilt)
    w = Writer(args, g)
    pos = g.positions()
    trig = [f * RR_MS / args.frames for f in range(args.frames)]
    truth_v = np.stack([velocity_field(pos, t, g.centre, args.venc) for t in trig])  # (F,3,nz,ny,nx)
    if np.abs(truth_v).max() > 0.9 * args.venc:
        raise SystemExit("internal: truth exceeds 0.9*VENC (%.1f)" % np.abs(truth_v).max())
    mag = np.stack([magnitude_field(pos, g.centre, t) for t in trig])
    dirs, step, notes = WRITERS[args.style](w, truth_v, mag, trig)
    files = w.save_all(args.out)
    truth_v.astype("<f4").tofile(os.path.join(args.out, "truth_velocity.f32"))
    truth = {
        "style": args.style, "variant": list(args.variant), "size_ijk": size, "spacing_mm_ijk": spacing,
        "origin_lps_mm": [float(x) for x in g.origin], "row_direction_lps": [float(x) for x in g.row],
        "column_direction_lps": [float(x) for x in g.col], "slice_normal_lps": [float(x) for x in g.normal],
        "orientation": args.orientation, "tilt_deg": tilt,
        "frames": args.frames, "trigger_times_ms": trig, "venc_cm_s": args.venc,
        "encoded_directions_lps": [[float(x) + 0.0 for x in d] for d in dirs],
        "quantisation_step_cm_s": step, "files": ["dicom/" + f for f in files],
        "truth_velocity_layout": "float32 LE, C order [frame][component L,P,S][k][j][i], cm/s",
        "notes": notes,
    }
    with open(os.path.join(args.out, "truth.json"), "w") as fh:
        json.dump(truth, fh, indent=1)
    print("wrote %d files to %s" % (len(files), os.path.join(args.out, "dicom")))


# ============================================================================= independent decoder
def private_value(ds, group, creator, elem):
    """Value of private element elem (low byte) of the block reserved by creator in group, or None."""
    for blk in range(0x10, 0x100):
        t = (group << 16) | blk
        if t in ds and str(ds[t].value).strip() == creator:
            tag = (group << 16) | (blk << 8) | elem
            return ds[tag].value if tag in ds else None
    return None


def siemens_code_direction(code, iop):
    """Decode rule for Siemens image-relative codes (vendor-dicom.md table)."""
    row, col = np.array(iop[:3], float), np.array(iop[3:], float)
    n = np.cross(row, col)
    n /= np.linalg.norm(n)
    orient = ["sagittal", "coronal", "axial"][int(np.argmax(np.abs(n)))]
    return siemens_directions(orient, row, col, n, [code])[0]


SIEMENS_SEQ_RE = re.compile(r"_v(\d+)(in|rl|ap|fh)$")
SIEMENS_STR_RE = re.compile(r"^v(\d+)_(through|inplane_rl|inplane_ap|inplane_fh)$")
LONG_TO_CODE = {v: k for k, v in SIEMENS_LONG.items()}


def parse_siemens_code(seqname, private_string):
    if private_string:
        m = SIEMENS_STR_RE.match(str(private_string).strip())
        if m:
            return float(m.group(1)), LONG_TO_CODE[m.group(2)]
    m = SIEMENS_SEQ_RE.search(str(seqname or "").strip())
    if m:
        return float(m.group(1)), m.group(2)
    return None


def classify_classic(ds, warnings):
    """(component key, direction or None, velocity array cm/s) for a velocity image, None otherwise."""
    man = str(ds.get("Manufacturer", ""))
    px = ds.pixel_array.astype(np.float64)
    if man.startswith("GE"):
        flag = private_value(ds, 0x0043, "GEMS_PARM_01", 0x30)
        venc_mm = private_value(ds, 0x0019, "GEMS_ACQU_01", 0xCC)
        scale = private_value(ds, 0x0019, "GEMS_ACQU_01", 0xE2)
        if flag is not None and int(flag) in (3, 4, 5, 9, 10, 11):
            if scale is not None and venc_mm and abs(float(scale) * math.pi - float(venc_mm)) > 0.01 * float(venc_mm):
                warnings.add("GE: Velocity Encode Scale*pi %.1f != VENC %s mm/s" % (float(scale) * math.pi, venc_mm))
            if int(flag) >= 9:
                warnings.add("GE: oblique vas_collapse flags, treated as R/L, A/P, S/I")
            axis = {3: 0, 4: 1, 5: 2, 9: 0, 10: 1, 11: 2}[int(flag)]
            return ("ge", str(ds.SeriesTime), axis), AXES[axis], px / 10.0
        return None
    if man.startswith("Philips"):
        itype = [str(x) for x in ds.get("ImageType", [])]
        kind = private_value(ds, 0x2005, "Philips MR Imaging DD 001", 0x11)
        if not ("VELOCITY MAP" in itype or (kind is not None and str(kind).strip() == "P")):
            return None
        e = None
        sq = private_value(ds, 0x2005, "Philips MR Imaging DD 005", 0x0F)
        if sq is not None and len(sq) and "VelocityEncodingDirection" in sq[0]:
            e = np.array(sq[0].VelocityEncodingDirection, float)
        if e is None:
            pcv = private_value(ds, 0x2001, "Philips Imaging DD 001", 0x1A)
            if pcv is not None:
                pcv = [float(x) for x in (pcv if isinstance(pcv, (list, pydicom.multival.MultiValue)) else [pcv])]
                nz = [i for i, x in enumerate(pcv) if x != 0]
                if len(nz) == 1:
                    e = AXES[nz[0]] * (1 if pcv[nz[0]] > 0 else -1)
        if e is None:
            desc = str(ds.get("SeriesDescription", "")).upper()
            for suffix, ax in (("RL", 0), ("AP", 1), ("FH", 2)):
                if desc.endswith(suffix):
                    e = AXES[ax]
        if e is None:
            raise SystemExit("Philips velocity image without direction")
        v = px * float(ds.RescaleSlope) + float(ds.RescaleIntercept)
        return ("ph", int(ds.AcquisitionNumber), tuple(np.round(e, 6))), e, v
    if man.startswith("SIEMENS"):
        itype = [str(x) for x in ds.get("ImageType", [])]
        if len(itype) < 3 or itype[2] != "P":
            return None
        code = parse_siemens_code(ds.get("SequenceName", ""), private_value(ds, 0x0051, "SIEMENS MR HEADER", 0x14))
        if code is None:
            raise SystemExit("Siemens phase image without VENC/direction code")
        venc, c = code
        e = siemens_code_direction(c, [float(x) for x in ds.ImageOrientationPatient])
        value = px * float(ds.RescaleSlope) + float(ds.RescaleIntercept)
        return ("si", int(ds.AcquisitionNumber), c), e, value / 4096.0 * venc
    raise SystemExit("unknown manufacturer %r" % man)


def decode_study(dicom_dir):
    """Read every file; returns {component key: (direction, [(ipp, iop, spacing, trigger, 2D velocity)])}."""
    comps = {}
    warnings = set()
    for name in sorted(os.listdir(dicom_dir)):
        ds = pydicom.dcmread(os.path.join(dicom_dir, name))
        if "PerFrameFunctionalGroupsSequence" in ds:
            shared = ds.SharedFunctionalGroupsSequence[0]
            arr = ds.pixel_array
            if arr.ndim == 2:
                arr = arr[None]
            for n, fr in enumerate(ds.PerFrameFunctionalGroupsSequence):
                def grp(name):
                    return fr.get(name) or shared.get(name)
                ft = grp("MRImageFrameTypeSequence")[0]
                if ft.ComplexImageComponent != "PHASE":
                    continue
                px = arr[n].astype(np.float64)
                pv = grp("PixelValueTransformationSequence")
                rw = grp("RealWorldValueMappingSequence")
                ve = grp("MRVelocityEncodingSequence")
                if ve is not None:
                    e = np.array(ve[0].VelocityEncodingDirection, float)
                    if rw is not None:
                        v = px * float(rw[0].RealWorldValueSlope) + float(rw[0].RealWorldValueIntercept)
                    else:
                        v = px * float(pv[0].RescaleSlope) + float(pv[0].RescaleIntercept)
                    key = ("std", tuple(np.round(e, 6)))
                else:
                    sdi = private_value(fr, 0x0021, "SIEMENS MR SDI 02", 0xFE)
                    s = private_value(sdi[0], 0x0021, "SIEMENS MR SDI 02", 0x29)
                    venc_fd = private_value(sdi[0], 0x0021, "SIEMENS MR SDI 02", 0x34)
                    venc, c = parse_siemens_code(None, s)
                    if venc_fd is not None and abs(float(venc_fd) - venc) > 1e-6:
                        warnings.add("XA: FlowVENC %s != string VENC %s" % (venc_fd, venc))
                    iop = [float(x) for x in grp("PlaneOrientationSequence")[0].ImageOrientationPatient]
                    e = siemens_code_direction(c, iop)
                    value = px * float(pv[0].RescaleSlope) + float(pv[0].RescaleIntercept)
                    v = value / 4096.0 * venc
                    key = ("xa", c)
                ipp = [float(x) for x in grp("PlanePositionSequence")[0].ImagePositionPatient]
                iop = [float(x) for x in grp("PlaneOrientationSequence")[0].ImageOrientationPatient]
                sp = [float(x) for x in grp("PixelMeasuresSequence")[0].PixelSpacing]
                trig = float(grp("CardiacSynchronizationSequence")[0].NominalCardiacTriggerDelayTime)
                comps.setdefault(key, (e, []))[1].append((ipp, iop, sp, trig, v))
            continue
        r = classify_classic(ds, warnings)
        if r is None:
            continue
        key, e, v = r
        comps.setdefault(key, (e, []))[1].append(
            ([float(x) for x in ds.ImagePositionPatient], [float(x) for x in ds.ImageOrientationPatient],
             [float(x) for x in ds.PixelSpacing], float(ds.TriggerTime), v))
    return comps, warnings


def assemble(images):
    """Stack decoded images into [frame][k][j][i] using positions and trigger times; returns geometry too."""
    iop = np.array(images[0][1])
    row, col = iop[:3], iop[3:]
    n = np.cross(row, col)
    n /= np.linalg.norm(n)
    d = np.array([np.dot(im[0], n) for im in images])
    slices = np.unique(np.round(d, 3))
    times = np.unique(np.round([im[3] for im in images], 3))
    sz = float(np.median(np.diff(slices))) if len(slices) > 1 else 1.0
    ny, nx = images[0][4].shape
    vol = np.full((len(times), len(slices), ny, nx), np.nan)
    origin = None
    for ipp, _, _, t, v in images:
        k = int(np.searchsorted(slices, round(float(np.dot(ipp, n)), 3)))
        f = int(np.searchsorted(times, round(t, 3)))
        if not np.all(np.isnan(vol[f, k])):
            raise SystemExit("duplicate image at slice %d frame %d" % (k, f))
        vol[f, k] = v
        if k == 0:
            origin = np.array(ipp)
    if np.isnan(vol).any():
        raise SystemExit("missing images")
    return vol, dict(origin=origin, row=row, col=col, normal=n, sz=sz, spacing=images[0][2], times=list(times))


def self_check(out):
    with open(os.path.join(out, "truth.json")) as fh:
        truth = json.load(fh)
    nx, ny, nz = truth["size_ijk"]
    F = truth["frames"]
    tv = np.fromfile(os.path.join(out, "truth_velocity.f32"), "<f4").reshape(F, 3, nz, ny, nx).astype(np.float64)
    comps, warnings = decode_study(os.path.join(out, "dicom"))
    step = truth["quantisation_step_cm_s"]
    tol = 0.5 * step + 1e-3
    problems = []
    if len(comps) != 3:
        problems.append("found %d velocity components, expected 3: %s" % (len(comps), list(comps)))
    dec_dirs, dec_vols = [], []
    for key, (e, images) in comps.items():
        vol, geo = assemble(images)
        for name, a, b in (("origin", geo["origin"], truth["origin_lps_mm"]),
                           ("row", geo["row"], truth["row_direction_lps"]),
                           ("col", geo["col"], truth["column_direction_lps"])):
            if np.abs(np.array(a) - np.array(b)).max() > 1e-4:
                problems.append("%s: %s %s != truth %s" % (key, name, a, b))
        if abs(geo["sz"] - truth["spacing_mm_ijk"][2]) > 1e-3 or \
                abs(geo["spacing"][1] - truth["spacing_mm_ijk"][0]) > 1e-6 or \
                abs(geo["spacing"][0] - truth["spacing_mm_ijk"][1]) > 1e-6:
            problems.append("%s: spacing mismatch" % (key,))
        if np.abs(np.array(geo["times"]) - np.array(truth["trigger_times_ms"])).max() > 1e-3:
            problems.append("%s: trigger times %s" % (key, geo["times"]))
        # the decoded direction must be one of the truth's encoded directions
        match = [i for i, d in enumerate(truth["encoded_directions_lps"]) if np.dot(d, e) > 1 - 1e-6]
        if len(match) != 1:
            problems.append("%s: decoded direction %s not in truth" % (key, e))
        expect = np.tensordot(e, tv, axes=(0, 1))  # (F, nz, ny, nx)
        err = np.abs(vol - expect).max()
        if err > tol:
            problems.append("%s: max |decoded - truth.e| = %.4f cm/s > %.4f" % (key, err, tol))
        dec_dirs.append(e)
        dec_vols.append(vol)
    if len(comps) == 3 and not problems:
        m = np.array(dec_dirs)  # rows: directions; stored = m @ v
        v = np.einsum("ij,jfkyx->fikyx", np.linalg.inv(m), np.array(dec_vols))
        err = np.abs(v - tv).max()
        bound = 0.5 * step * np.abs(np.linalg.inv(m)).sum(1).max() + 1e-3
        if err > bound:
            problems.append("LPS velocity error %.4f > %.4f" % (err, bound))
        else:
            print("LPS velocity max error %.4f cm/s (bound %.4f)" % (err, bound))
    for wmsg in sorted(warnings):
        print("warning:", wmsg)
    label = "%s %s" % (truth["style"], ",".join(truth["variant"]) or "(default)")
    if problems:
        for p in problems:
            print("FAIL:", p)
        print("SELF-CHECK FAILED:", label)
        return 1
    print("SELF-CHECK OK: %s, %d components, quantisation step %.5f cm/s" % (label, len(comps), step))
    return 0


# Every style and variant, as the checks run them (oblique where the encoding is image-relative).
CHECK_MATRIX = [
    ("ge-scale", [], "sagittal", "0,0,0"),
    ("ge-scale", ["scale-disagrees"], "sagittal", "0,0,0"),
    ("ge-scale", ["with-complex-difference"], "coronal", "0,0,0"),
    ("ge-scale", ["oblique-flags"], "axial", "10,-5,20"),
    ("philips-vector", [], "coronal", "10,-15,20"),
    ("philips-vector", ["pc-velocity-only"], "sagittal", "0,0,0"),
    ("philips-vector", ["negative-pc-velocity"], "sagittal", "0,0,0"),
    ("philips-vector", ["description-only"], "axial", "0,0,0"),
    ("siemens-inplane", [], "sagittal", "12,-8,15"),
    ("siemens-inplane", [], "coronal", "-10,14,8"),
    ("siemens-inplane", [], "axial", "9,11,-13"),
    ("siemens-inplane", ["private-string"], "sagittal", "12,-8,15"),
    ("siemens-inplane", ["no-star"], "coronal", "-10,14,8"),
    ("siemens-xa-enhanced", [], "sagittal", "12,-8,15"),
    ("siemens-xa-enhanced", ["single-object"], "coronal", "-10,14,8"),
    ("enhanced-standard", [], "sagittal", "12,-8,15"),
    ("enhanced-standard", ["pixel-value-transformation"], "axial", "20,10,30"),
]


def check_all(root):
    failed = 0
    for n, (style, variants, orient, tilt) in enumerate(CHECK_MATRIX):
        out = os.path.join(root, "%02d_%s%s" % (n, style, "".join("_" + v for v in variants)))
        cmd = ["--style", style, "--out", out, "--orientation", orient, "--tilt-deg=" + tilt]
        for v in variants:
            cmd += ["--variant", v]
        print("$ make_vendor_study.py " + " ".join(cmd))
        args = build_parser().parse_args(cmd)
        prepare(args)
        generate(args)
        failed += self_check(out) != 0
    print("check-all: %d of %d failed" % (failed, len(CHECK_MATRIX)))
    return 1 if failed else 0


def prepare(args):
    args.variant = [v for vv in args.variant for v in vv.split(",") if v]
    _UID_STATE["seed"] = "%s|%s|%s|%s" % (args.style, ",".join(args.variant), args.seed, args.orientation)
    _UID_STATE["n"] = 0


def build_parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--style", choices=sorted(STYLES))
    p.add_argument("--out")
    p.add_argument("--size", default="24x20x6")
    p.add_argument("--frames", type=int, default=3)
    p.add_argument("--spacing", default="2.0x2.2x3.0")
    p.add_argument("--orientation", default="sagittal", choices=["sagittal", "coronal", "axial"])
    p.add_argument("--tilt-deg", default="0,0,0")
    p.add_argument("--venc", type=float, default=150.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--variant", action="append", default=[])
    p.add_argument("--self-check", metavar="DIR", help="decode DIR/dicom and compare with DIR/truth.json")
    p.add_argument("--check-all", metavar="DIR", help="write every style/variant below DIR and self-check each")
    return p


def main():
    p = build_parser()
    args = p.parse_args()
    if args.self_check:
        return self_check(args.self_check)
    if args.check_all:
        return check_all(args.check_all)
    if not args.style or not args.out:
        p.error("--style and --out are required (or --self-check DIR / --check-all DIR)")
    prepare(args)
    generate(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
