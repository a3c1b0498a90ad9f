"""What the independent vortex studies share (bench/independent_vortex_study.py,
bench/independent_two_vessel_study.py; with a truth and a score per vortex,
bench/independent_strong_weak_study.py and bench/independent_small_vessel_study.py): the noisy
study written by the independent pydicom writer (tests/integration/vendor_studies/
make_vendor_study.py) from an analytic field, the run of `flowlens-cli process`, the truth
(lambda2 of the analytic gradient) and the score. None of it shares code with FlowLens'
phantoms, forward model, writer or score.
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


def write_and_process(marker_name, default_style, default_seed, write_study, orientation,
                      default_snr=12.0):
    """The command line CLI WORKDIR [--snr] [--style] [--seed]: writes the study with
    write_study(folder, style, snr, seed), processes it with the defaults, and returns the
    arguments, the analysis frames (read_frames), their positions from the slab's centre (mm)
    and the phases (trigger time / RR) of the frames."""
    p = argparse.ArgumentParser()
    p.add_argument("cli")
    p.add_argument("work")
    p.add_argument("--snr", type=float, default=default_snr)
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
    return a, data, rel, [t / writer.RR_MS for t in truth_json["trigger_times_ms"]]


def run_study(marker_name, default_style, default_seed, write_study, velocity, orientation):
    """The command line CLI WORKDIR [--snr 12] [--style] [--seed]: writes the study with
    write_study(folder, style, snr, seed), processes it with the defaults, and returns the
    arguments, the analysis frames (read_frames) and the truth on their grid (true_vortex)."""
    a, data, rel, phases = write_and_process(marker_name, default_style, default_seed,
                                             write_study, orientation)
    truth = true_vortex(velocity, rel, phases)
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


# ----------------------------------------------------------------------------- per vortex, events
# The studies of several vortices (bench/independent_strong_weak_study.py,
# bench/independent_small_vessel_study.py) score each vortex against its own truth: a region
# rule relative to the strongest vortex must not set the truth of the weaker ones.
EVENT_VOXELS = 5  # a (frame, vortex) is an event when its core holds at least this many voxels


def true_vortex_cores(velocity_alone, count, rel, phases, fraction=0.2):
    """Per vortex n (0 .. count - 1), the truth of that vortex alone: velocity_alone(n) is the
    analytic field (rel, phase) -> (cm/s, lumen) with only vortex n added to the vortex-free
    flow (whose lambda2 is 0: axial flow u(r) is a pure shear). Its core in a frame is where
    that field's lambda2 is below `fraction` of its own most negative value over the cycle, in
    the lumen. Returns cores [vortex][frame][k][j][i] (bool) and each vortex's extreme (1/s^2)."""
    _, lumen = velocity_alone(0)(rel, 0.0)
    cores, extremes = [], []
    for n in range(count):
        l2 = np.array([np.where(lumen, true_lambda2(velocity_alone(n), rel, p), 0.0)
                       for p in phases])
        extremes.append(l2.min())
        cores.append(l2 < fraction * l2.min())
    return np.array(cores), np.array(extremes)


def voxel_volume_ml(lps):
    """The volume (ml) of one voxel of the grid of voxel positions lps (LPS mm, [k][j][i])."""
    edges = np.array([lps[0, 0, 1] - lps[0, 0, 0], lps[0, 1, 0] - lps[0, 0, 0],
                      lps[1, 0, 0] - lps[0, 0, 0]])
    return abs(np.linalg.det(edges)) / 1000.0


def events_of(cores):
    """events[vortex][frame]: the vortex's core in that frame holds at least EVENT_VOXELS voxels."""
    return cores.reshape(cores.shape[0], cores.shape[1], -1).sum(-1) >= EVENT_VOXELS


def print_truth_summary(cores, extremes, names, voxel_ml):
    """Per vortex: its extreme lambda2, relative to the strongest, its events' frames and its
    largest core (voxels, ml)."""
    events = events_of(cores)
    strongest = extremes.min()
    for n, name in enumerate(names):
        sizes = cores[n].reshape(cores.shape[1], -1).sum(-1)
        print("  truth %-18s lambda2 extreme %9.0f 1/s^2 (%.3f of the strongest), events in "
              "frames %s, core voxels per frame %s, largest %.3f ml"
              % (name, extremes[n], extremes[n] / strongest,
                 ",".join(str(f) for f in np.nonzero(events[n])[0]) or "none",
                 "/".join(str(int(x)) for x in sizes), sizes.max() * voxel_ml))
    free = ~events.any(0)
    print("  truth: %d events in %d frames; %d frames without an event (%s), of which %d hold no "
          "core voxel at all" % (events.sum(), len(free), free.sum(),
                                 ",".join(str(f) for f in np.nonzero(free)[0]),
                                 (~cores.any(0).reshape(len(free), -1).any(-1)).sum()))


def event_score(det, cores):
    """The per-vortex score of detections det [frame][k][j][i] (bool) against cores
    [vortex][frame][k][j][i] (true_vortex_cores). An event (events_of) is found when a detected
    voxel lies within one voxel (26-neighbourhood) of its core in that frame; core recall:
    detected voxels of the events' cores / those core voxels; precision: detected voxels within
    one voxel of any vortex's core (events or not) / detected voxels; false regions: 26-connected
    detected regions with no voxel within one voxel of any core, per frame and in the frames
    without an event."""
    events = events_of(cores)
    n_vortices, n_frames = events.shape
    found = np.zeros_like(events)
    hit = np.zeros(n_vortices)
    total = np.zeros(n_vortices)
    for n in range(n_vortices):
        for f in range(n_frames):
            if events[n, f]:
                near = ndimage.binary_dilation(cores[n, f], structure=TOLERANCE)
                found[n, f] = (det[f] & near).any()
                hit[n] += (det[f] & cores[n, f]).sum()
                total[n] += cores[n, f].sum()
    any_core = cores.any(0)
    near_any = np.array([ndimage.binary_dilation(c, structure=TOLERANCE) for c in any_core])
    false_per_frame = np.zeros(n_frames, int)
    for f in range(n_frames):
        labels, count = ndimage.label(det[f], structure=TOLERANCE)
        if count:
            touching = np.unique(labels[near_any[f] & (labels > 0)])
            false_per_frame[f] = count - len(touching)
    free = ~events.any(0)
    return {
        "events": int(events.sum()), "found": int(found.sum()),
        "core_recall": hit.sum() / max(1.0, total.sum()),
        "precision": (det & near_any).sum() / det.sum() if det.sum() else 1.0,
        "detected_voxels": int(det.sum()),
        "false_per_frame": false_per_frame.sum() / n_frames,
        "false_free": int(false_per_frame[free].sum()), "free_frames": int(free.sum()),
        "per_vortex": [(int(events[n].sum()), int(found[n].sum()), hit[n] / max(1.0, total[n]))
                       for n in range(n_vortices)],
        "found_matrix": found, "events_matrix": events, "false_matrix": false_per_frame,
    }


def print_event_table(scores, names):
    """scores: [(criterion, event_score)]. A table of every criterion's score, then per vortex."""
    print("| criterion | events found | core recall | precision | false regions / frame | "
          "false regions in event-free frames |")
    print("|---|---|---|---|---|---|")
    for criterion, s in scores:
        print("| %s | %d / %d (%.2f) | %.3f | %.3f | %.2f | %d in %d |"
              % (criterion, s["found"], s["events"], s["found"] / max(1, s["events"]),
                 s["core_recall"], s["precision"], s["false_per_frame"], s["false_free"],
                 s["free_frames"]))
    print()
    print("| criterion | vortex | events found | core recall |")
    print("|---|---|---|---|")
    for criterion, s in scores:
        for name, (events, found, recall) in zip(names, s["per_vortex"]):
            print("| %s | %s | %d / %d | %.3f |" % (criterion, name, found, events, recall))


def print_event_frames(criterion, det, cores, score, names):
    """Per frame: each vortex's core voxels (* where it is an event that was found, - where it is
    an event that was missed), detected voxels, those within one voxel of a core, false regions."""
    near_any = np.array([ndimage.binary_dilation(c, structure=TOLERANCE) for c in cores.any(0)])
    print("  %s per frame: core voxels per vortex (%s; * found event, - missed event), detected "
          "voxels, within a voxel of a core, false regions" % (criterion, ", ".join(names)))
    for f in range(det.shape[0]):
        marks = []
        for n in range(cores.shape[0]):
            c = int(cores[n, f].sum())
            mark = ("*" if score["found_matrix"][n, f] else "-") if score["events_matrix"][n, f] \
                else " "
            marks.append("%4d%s" % (c, mark))
        print("  frame %2d: %s  detected %4d, near %4d, false %d"
              % (f, " ".join(marks), det[f].sum(), (det[f] & near_any[f]).sum(),
                 score["false_matrix"][f]))


def print_measured_extremes(data, cores, names, criterion="lambda2"):
    """FlowLens' own `criterion` array (docs/outputs.md) near each vortex: its most negative value
    within one voxel of that vortex's cores over the cycle, against the cycle's most negative
    value anywhere; what a rule relative to the strongest region sees."""
    values = np.array([d[0][criterion] for d in data])
    overall = values.min()
    parts = []
    for n, name in enumerate(names):
        near = np.array([ndimage.binary_dilation(c, structure=TOLERANCE) for c in cores[n]])
        extreme = values[near].min() if near.any() else 0.0
        parts.append("%s %.0f (%.3f)" % (name, extreme, extreme / overall if overall < 0 else 0.0))
    print("  measured %s extreme near each vortex's cores (of the cycle's %.0f): %s"
          % (criterion, overall, ", ".join(parts)))


def score_per_vortex(data, velocity_alone, vortex_count, rel, phases, names):
    """What both per-vortex studies print after their headline: the truth per vortex, FlowLens'
    measured lambda2 extremes near the cores, the per-frame listing for lambda2 and the table."""
    cores, extremes = true_vortex_cores(velocity_alone, vortex_count, rel, phases)
    print_truth_summary(cores, extremes, names, voxel_volume_ml(data[0][1]))
    print_measured_extremes(data, cores, names)
    scores = []
    for criterion in ("lambda2", "residual_vorticity"):
        det = detections(data, criterion)
        scores.append((criterion, event_score(det, cores)))
        if criterion == "lambda2":
            print_event_frames(criterion, det, cores, scores[-1][1], names)
    print_event_table(scores, names)
