"""What the independent vortex studies share (bench/independent_vortex_study.py,
bench/independent_two_vessel_study.py): the noisy study written by the independent pydicom writer
(tests/integration/vendor_studies/make_vendor_study.py) from an analytic field, the run of
`flowlens-cli process`, the truth (lambda2 of the analytic gradient) and the score. None of it
shares code with FlowLens' phantoms, forward model, writer or score.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
from scipy import ndimage

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "integration", "vendor_studies"))
import make_vendor_study as writer  # noqa: E402

TOLERANCE = np.ones((3, 3, 3))  # one voxel, 26-connected


def prepare_workdir(work, marker_name):
    """Empties WORK if it is new, empty or written by this script (its marker), else exits."""
    marker = os.path.join(work, marker_name)
    if os.path.exists(work) and os.listdir(work) and not os.path.exists(marker):
        sys.exit("%s: %s holds files it did not write" % (marker_name.lstrip("."), work))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    open(marker, "w").write("written by bench/%s.py\n" % marker_name.lstrip("."))


def write_noisy_study(args, snr, seed, velocity, magnitude):
    """Writes the study of writer arguments `args`: velocity(rel, phase) -> (cm/s [..., 3], lumen)
    and magnitude(rel, lumen) (blood 1000, 0 in air) at rel mm from the slab's centre. Complex
    noise of sigma 1000 / snr on the magnitude; the velocity noise that goes with it,
    sqrt(2) VENC sigma / (pi magnitude); random phase in air."""
    rng = np.random.default_rng(seed)
    sigma = 1000.0 / snr

    def velocity_field(pos, t_ms, centre, venc):
        rel = pos - centre  # pos: (nz, ny, nx, 3) mm
        v, lumen = velocity(rel, t_ms / writer.RR_MS)
        m = magnitude(rel, lumen)
        noise = rng.normal(0.0, 1.0, v.shape) * (
            math.sqrt(2) * venc * sigma / (math.pi * np.maximum(m, 1.0)))[..., None]
        air = rng.uniform(-0.85 * venc, 0.85 * venc, v.shape)
        v = np.where((m > 0)[..., None], v + noise, air)
        # Within 0.85 VENC in length, so that no encoding axis (image-relative ones included)
        # aliases: the writer refuses values it cannot store.
        length = np.linalg.norm(v, axis=-1, keepdims=True)
        v = np.where(length > 0.85 * venc, v * (0.85 * venc / np.maximum(length, 1e-9)), v)
        return np.moveaxis(v, -1, 0)

    def magnitude_field(pos, centre, t_ms):
        rel = pos - centre
        m = magnitude(rel, velocity(rel, 0.0)[1])
        return np.abs(m + rng.normal(0.0, sigma, m.shape) + 1j * rng.normal(0.0, sigma, m.shape))

    writer.velocity_field = velocity_field
    writer.magnitude_field = magnitude_field
    writer.prepare(args)
    writer.generate(args)


def process(cli, study, out):
    subprocess.run([cli, "process", os.path.join(study, "dicom"), "--out", out, "--no-cache",
                    "--quiet"], check=True)


def true_lambda2(velocity, rel, phase, h=1e-3):
    """lambda2 (1/s^2) of the analytic gradient of velocity(rel, phase)[0] by central differences
    of step h mm."""
    grad = np.zeros(rel.shape[:-1] + (3, 3))
    for j in range(3):
        d = np.zeros(3)
        d[j] = h
        vp, _ = velocity(rel + d, phase)
        vm, _ = velocity(rel - d, phase)
        grad[..., :, j] = (vp - vm) / (2 * h) * 10.0  # cm/s per mm -> 1/s
    s = 0.5 * (grad + np.swapaxes(grad, -1, -2))
    o = 0.5 * (grad - np.swapaxes(grad, -1, -2))
    return np.linalg.eigvalsh(s @ s + o @ o)[..., 1]


def true_vortex(velocity, rel, phases):
    """Per frame, the truth: lambda2 below 0.2 of the cycle's most negative value, in the lumen."""
    _, lumen = velocity(rel, 0.0)
    l2 = np.array([np.where(lumen, true_lambda2(velocity, rel, p), 0.0) for p in phases])
    return l2 < 0.2 * l2.min()


def read_vti(path):
    """The point arrays of a .vti (numpy, [k][j][i]) and every voxel's LPS position (mm)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput()
    dims = d.GetDimensions()
    arrays = {}
    for i in range(d.GetPointData().GetNumberOfArrays()):
        a = d.GetPointData().GetArray(i)
        arrays[a.GetName()] = vtk_to_numpy(a).reshape(dims[2], dims[1], dims[0], -1).squeeze()
    m = d.GetDirectionMatrix()
    direction = np.array([[m.GetElement(i, j) for j in range(3)] for i in range(3)])
    k, j, i = np.meshgrid(range(dims[2]), range(dims[1]), range(dims[0]), indexing="ij")
    ijk = np.stack([i, j, k], -1) * np.array(d.GetSpacing())
    lps = ijk @ direction.T + np.array(d.GetOrigin())
    return arrays, lps


def read_frames(out):
    """Every analysis frame of a processed case: (arrays, LPS positions) per frame."""
    folder = os.path.join(out, "analysis")
    return [read_vti(os.path.join(folder, f)) for f in sorted(os.listdir(folder))
            if f.endswith(".vti")]


def run_study(marker_name, default_style, default_seed, write_study, velocity, orientation):
    """The command line CLI WORKDIR [--snr 12] [--style] [--seed]: writes the study with
    write_study(folder, style, snr, seed), processes it with the defaults, and returns the
    arguments, the analysis frames (read_frames) and the truth on their grid (true_vortex)."""
    p = argparse.ArgumentParser()
    p.add_argument("cli")
    p.add_argument("work")
    p.add_argument("--snr", type=float, default=12.0)
    p.add_argument("--style", default=default_style)
    p.add_argument("--seed", type=int, default=default_seed)
    a = p.parse_args()
    prepare_workdir(a.work, marker_name)
    study = os.path.join(a.work, "study")
    write_study(study, a.style, a.snr, a.seed)
    out = os.path.join(a.work, "out")
    process(a.cli, study, out)
    truth_json = json.load(open(os.path.join(study, "truth.json")))
    geometry = writer.Geometry(truth_json["size_ijk"], truth_json["spacing_mm_ijk"], orientation,
                               truth_json["tilt_deg"])
    data = read_frames(out)
    rel = data[0][1] - geometry.centre
    truth = true_vortex(velocity, rel, [t / writer.RR_MS for t in truth_json["trigger_times_ms"]])
    return a, data, rel, truth


def detections(data, criterion):
    """Per frame, the voxels of `criterion`'s vortex regions (criterion_vortex)."""
    return np.array([d[0][criterion + "_vortex"] > 0.5 for d in data])


def print_score(criterion, det, truth):
    """Recall, precision (one-voxel tolerance), false regions (26-connected, no voxel within
    tolerance of the truth) per frame and in the frames without a true vortex."""
    near = np.array([ndimage.binary_dilation(t, structure=TOLERANCE) for t in truth])
    recall = (det & truth).sum() / max(1, truth.sum())
    precision = (det & near).sum() / max(1, det.sum()) if det.sum() else 1.0
    false_regions = free_false = free = 0
    for f in range(len(det)):
        labels, n = ndimage.label(det[f], structure=TOLERANCE)
        bad = sum(1 for r in range(1, n + 1) if not (near[f] & (labels == r)).any())
        false_regions += bad
        if not truth[f].any():
            free += 1
            free_false += bad
    print("%-20s recall %.3f precision %.3f false regions/frame %.2f, %d in %d vortex-free frames"
          % (criterion, recall, precision, false_regions / len(det), free_false, free))
    return near
