#!/usr/bin/python3
"""An oblique vessel with a transient swirl, written as DICOM by the independent writer
(tests/integration/vendor_studies/make_vendor_study.py, pydicom), processed by `flowlens-cli
process` with its defaults, and scored against a truth computed here in numpy from the analytic
field: lambda2 of the analytic gradient below 0.2 of the cycle's most negative value, in the lumen.

None of this shares code with FlowLens' phantoms, forward model, writer or score: a Lamb-Oseen
swirl (not the phantoms' profile) moving along a straight tube tilted against every grid axis,
a body with air around it, Gaussian velocity noise from the magnitude's SNR.

  /usr/bin/python3 bench/independent_vortex_study.py CLI WORKDIR [--snr 12] [--style siemens-inplane]
Prints recall, precision (one-voxel tolerance), false regions per frame and in vortex-free frames
for the primary criterion (lambda2) and residual vorticity. Needs Debian's numpy, scipy, pydicom
and python3-vtk9.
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

VENC = 200.0
RADIUS = 9.0                                     # mm
AXIS = np.array([0.3, 0.2, 1.0]) / np.linalg.norm([0.3, 0.2, 1.0])  # LPS
CORE = 4.0                                       # Lamb-Oseen core radius, mm


def frame_basis():
    a = np.cross(AXIS, [1.0, 0.0, 0.0])
    a /= np.linalg.norm(a)
    return a, np.cross(AXIS, a)


def waveform(phase):
    return 0.3 + 0.7 * math.exp(-((phase - 0.25) / 0.12) ** 2)


def swirl(phase):
    """Strength in [0, 1] and centre along the axis (mm) of the swirl, present 0.15 to 0.5."""
    s = (phase - 0.15) / 0.35
    if not 0.0 < s < 1.0:
        return 0.0, 0.0
    return math.sin(math.pi * s) ** 2, -25.0 + 50.0 * s


def analytic_velocity(rel, phase):
    """Velocity (cm/s, LPS) at positions rel[..., 3] (mm from the vessel's centre)."""
    e1, e2 = frame_basis()
    z = rel @ AXIS
    x, y = rel @ e1, rel @ e2
    r = np.hypot(x, y)
    inside = r <= RADIUS
    axial = 90.0 * waveform(phase) * (1.0 - (r / RADIUS) ** 2)
    strength, zc = swirl(phase)
    with np.errstate(invalid="ignore", divide="ignore"):
        lamb = np.where(r > 1e-9, (1.0 - np.exp(-(r / CORE) ** 2)) / (r / CORE), 0.0)
    vtheta = 60.0 * strength * lamb * (1.0 - (r / RADIUS) ** 2) * np.exp(-0.5 * ((z - zc) / 10.0) ** 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        tx = np.where(r > 1e-9, -y / r, 0.0)
        ty = np.where(r > 1e-9, x / r, 0.0)
    v = (axial[..., None] * AXIS + vtheta[..., None] * (tx[..., None] * e1 + ty[..., None] * e2))
    return np.where(inside[..., None], v, 0.0), inside


def true_lambda2(rel, phase, h=1e-3):
    """lambda2 (1/s^2) of the analytic gradient by central differences of step h mm."""
    grad = np.zeros(rel.shape[:-1] + (3, 3))
    for j in range(3):
        d = np.zeros(3)
        d[j] = h
        vp, _ = analytic_velocity(rel + d, phase)
        vm, _ = analytic_velocity(rel - d, phase)
        grad[..., :, j] = (vp - vm) / (2 * h) * 10.0  # cm/s per mm -> 1/s
    s = 0.5 * (grad + np.swapaxes(grad, -1, -2))
    o = 0.5 * (grad - np.swapaxes(grad, -1, -2))
    return np.linalg.eigvalsh(s @ s + o @ o)[..., 1]


def write_study(out, style, snr, seed):
    rng = np.random.default_rng(seed)
    sigma = 1000.0 / snr  # complex noise, blood magnitude 1000

    def velocity_field(pos, t_ms, centre, venc):
        rel = pos - centre  # pos: (nz, ny, nx, 3) mm
        v, inside = analytic_velocity(rel, t_ms / writer.RR_MS)
        m = magnitude_of(rel, inside)
        body = m > 0
        noise = rng.normal(0.0, 1.0, v.shape) * (math.sqrt(2) * venc * sigma / (math.pi * np.maximum(m, 1.0)))[..., None]
        air = rng.uniform(-0.85 * venc, 0.85 * venc, v.shape)
        v = np.where(body[..., None], v + noise, air)
        # Within 0.85 VENC in length, so that no encoding axis (image-relative ones included)
        # aliases: the writer refuses values it cannot store.
        length = np.linalg.norm(v, axis=-1, keepdims=True)
        v = np.where(length > 0.85 * venc, v * (0.85 * venc / np.maximum(length, 1e-9)), v)
        return np.moveaxis(v, -1, 0)

    def magnitude_of(rel, inside):
        body = (rel[..., 0] / 46.0) ** 2 + (rel[..., 1] / 52.0) ** 2 <= 1.0
        return np.where(inside, 1000.0, np.where(body, 550.0, 0.0))

    def magnitude_field(pos, centre, t_ms):
        rel = pos - centre  # pos: (nz, ny, nx, 3) mm
        _, inside = analytic_velocity(rel, 0.0)
        m = magnitude_of(rel, inside)
        noisy = np.abs(m + rng.normal(0.0, sigma, m.shape) + 1j * rng.normal(0.0, sigma, m.shape))
        return noisy

    writer.velocity_field = velocity_field
    writer.magnitude_field = magnitude_field
    args = writer.build_parser().parse_args(
        ["--style", style, "--out", out, "--size", "48x56x32", "--frames", "12",
         "--spacing", "2.2x2.2x2.5", "--orientation", "sagittal", "--tilt-deg", "15,10,5",
         "--venc", str(VENC), "--seed", str(seed)])
    writer.prepare(args)
    writer.generate(args)


def read_vti(path):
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


def main():
    p = argparse.ArgumentParser()
    p.add_argument("cli")
    p.add_argument("work")
    p.add_argument("--snr", type=float, default=12.0)
    p.add_argument("--style", default="siemens-inplane")
    p.add_argument("--seed", type=int, default=3)
    a = p.parse_args()
    marker = os.path.join(a.work, ".independent_vortex_study")
    if os.path.exists(a.work) and os.listdir(a.work) and not os.path.exists(marker):
        sys.exit("independent_vortex_study: %s holds files it did not write" % a.work)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    open(marker, "w").write("written by bench/independent_vortex_study.py\n")
    study = os.path.join(a.work, "study")
    write_study(study, a.style, a.snr, a.seed)
    out = os.path.join(a.work, "out")
    subprocess.run([a.cli, "process", os.path.join(study, "dicom"), "--out", out, "--no-cache", "--quiet"],
                   check=True)
    truth_json = json.load(open(os.path.join(study, "truth.json")))
    geometry = writer.Geometry(truth_json["size_ijk"], truth_json["spacing_mm_ijk"], "sagittal",
                               truth_json["tilt_deg"])
    centre = geometry.centre
    frames = sorted(f for f in os.listdir(os.path.join(out, "analysis")) if f.endswith(".vti"))
    trig = truth_json["trigger_times_ms"]
    data = [read_vti(os.path.join(out, "analysis", f)) for f in frames]
    lps = data[0][1]
    rel = lps - centre
    _, lumen = analytic_velocity(rel, 0.0)
    l2 = np.array([np.where(lumen, true_lambda2(rel, t / writer.RR_MS), 0.0) for t in trig])
    truth = l2 < 0.2 * l2.min()
    print("independent study: %s style, SNR %.0f, oblique tube, Lamb-Oseen swirl phase 0.15-0.5, "
          "%d true vortex voxel-frames" % (a.style, a.snr, truth.sum()))
    near = np.array([ndimage.binary_dilation(t, structure=np.ones((3, 3, 3))) for t in truth])
    for criterion in ("lambda2", "residual_vorticity"):
        det = np.array([d[0][criterion + "_vortex"] > 0.5 for d in data])
        recall = (det & truth).sum() / max(1, truth.sum())
        precision = (det & near).sum() / max(1, det.sum()) if det.sum() else 1.0
        false_regions = free_false = free = 0
        for f in range(len(det)):
            labels, n = ndimage.label(det[f], structure=np.ones((3, 3, 3)))
            bad = sum(1 for r in range(1, n + 1) if not (near[f] & (labels == r)).any())
            false_regions += bad
            if not truth[f].any():
                free += 1
                free_false += bad
        print("%-20s recall %.3f precision %.3f false regions/frame %.2f, %d in %d vortex-free frames"
              % (criterion, recall, precision, false_regions / len(det), free_false, free))


if __name__ == "__main__":
    main()
