#!/usr/bin/python3
"""A second independently written vortex study: two parallel oblique vessels, one with a transient
swirl, the other with plain Poiseuille flow and no vortex at all, written as DICOM by the
independent pydicom writer (tests/integration/vendor_studies), processed by `flowlens-cli
process` with its defaults, and scored against lambda2 of the analytic gradient below 0.2 of the
cycle's most negative value, in the lumens (bench/independent_study_support.py). The field was
written by a helper who read neither FlowLens' phantoms nor its score.

Field (LPS, mm, cm/s, from the slab's centre):
  vessel A: radius 10 mm, axis (-0.25, 0.35, 1) normalised, through (12, 0, 0); pulsatile
            Poiseuille flow u0(phase) (1 - (r/R)^2), u0 peaks near 80 cm/s at phase 0.18 and
            dips to about -10 cm/s at phase 0.42; plus a swirl whose azimuthal velocity is
            V env(phase) (r/c) exp(0.5 (1 - (r/c)^2)) (1 - (r/R)^2) exp(-0.5 ((z - zc) / 12)^2)
            (not the phantoms' profile nor a Lamb-Oseen core), c = 5 mm, V = 45 cm/s, env = sin^2
            over phase 0.2 to 0.45, zc moving 3 mm per frame along the axis;
  vessel B: radius 7 mm, parallel, 30 mm away, Poiseuille flow the other way (peak about 45 cm/s).
  A body (elliptic cylinder along S) of static tissue with air around it.

  /usr/bin/python3 bench/independent_two_vessel_study.py CLI WORKDIR [--snr 12]
      [--style enhanced-standard] [--seed 7]
Prints the primary criterion's (lambda2) and residual vorticity's score, lambda2's per frame, and
the detected voxels inside the vortex-free vessel B.
"""
import math

import numpy as np

from independent_study_support import (detections, print_score, run_study, write_noisy_study,
                                       writer)

FRAMES = 14
ORIENTATION = "coronal"
AXIS = np.array([-0.25, 0.35, 1.0]) / np.linalg.norm([-0.25, 0.35, 1.0])  # LPS
PERP = np.array([1.0, 0.0, 0.0]) - AXIS[0] * AXIS
PERP /= np.linalg.norm(PERP)  # perpendicular to the axis, mostly +L
E2 = np.cross(AXIS, PERP)
R_A, R_B = 10.0, 7.0  # mm
FOOT_A = np.array([12.0, 0.0, 0.0])  # mm from the slab's centre
FOOT_B = FOOT_A - 30.0 * PERP
CORE = 5.0  # mm
V_SWIRL = 45.0  # cm/s
AXIAL_SIGMA = 12.0  # mm
STEP_PER_FRAME = 3.0  # mm


def centreline_a(phase):
    return (4.0 + 76.0 * math.exp(-((phase - 0.18) / 0.08) ** 2)
            - 14.0 * math.exp(-((phase - 0.42) / 0.06) ** 2))


def centreline_b(phase):
    return -(6.0 + 39.0 * math.exp(-((phase - 0.30) / 0.12) ** 2))


def swirl(phase):
    """Envelope in [0, 1] and centre along the axis (mm), present from phase 0.2 to 0.45."""
    s = (phase - 0.2) / 0.25
    env = math.sin(math.pi * s) ** 2 if 0.0 < s < 1.0 else 0.0
    return env, STEP_PER_FRAME * FRAMES * (phase - 0.325)


def vessel_coordinates(rel, foot):
    d = rel - foot
    return d @ PERP, d @ E2, d @ AXIS


def lumens(rel):
    xa, ya, _ = vessel_coordinates(rel, FOOT_A)
    xb, yb, _ = vessel_coordinates(rel, FOOT_B)
    return np.hypot(xa, ya) <= R_A, np.hypot(xb, yb) <= R_B


def analytic_velocity(rel, phase):
    """Velocity (cm/s, LPS) at rel[..., 3] (mm from the slab's centre), and the lumens."""
    xa, ya, za = vessel_coordinates(rel, FOOT_A)
    ra = np.hypot(xa, ya)
    poiseuille_a = 1.0 - (ra / R_A) ** 2
    env, zc = swirl(phase)
    q = ra / CORE
    vtheta = (V_SWIRL * env * q * np.exp(0.5 * (1.0 - q ** 2)) * poiseuille_a
              * np.exp(-0.5 * ((za - zc) / AXIAL_SIGMA) ** 2))
    with np.errstate(invalid="ignore", divide="ignore"):
        tx = np.where(ra > 1e-12, -ya / ra, 0.0)
        ty = np.where(ra > 1e-12, xa / ra, 0.0)
    va = ((centreline_a(phase) * poiseuille_a)[..., None] * AXIS
          + vtheta[..., None] * (tx[..., None] * PERP + ty[..., None] * E2))
    xb, yb, _ = vessel_coordinates(rel, FOOT_B)
    vb = (centreline_b(phase) * (1.0 - (np.hypot(xb, yb) / R_B) ** 2))[..., None] * AXIS
    in_a, in_b = lumens(rel)
    v = np.where(in_a[..., None], va, np.where(in_b[..., None], vb, 0.0))
    return v, in_a | in_b


def magnitude_of(rel, lumen):
    body = (rel[..., 0] / 60.0) ** 2 + (rel[..., 1] / 52.0) ** 2 <= 1.0
    return np.where(lumen, 1000.0, np.where(body, 550.0, 0.0))


def write_study(out, style, snr, seed):
    args = writer.build_parser().parse_args(
        ["--style", style, "--out", out, "--size", "52x60x30", "--frames", str(FRAMES),
         "--spacing", "2.5x2.5x2.5", "--orientation", ORIENTATION, "--tilt-deg=8,-12,20",
         "--venc", "150", "--seed", str(seed)])
    write_noisy_study(args, snr, seed, analytic_velocity, magnitude_of)


def main():
    a, data, rel, truth = run_study(".independent_two_vessel_study", "enhanced-standard", 7,
                                    write_study, analytic_velocity, ORIENTATION)
    _, in_b = lumens(rel)
    print("independent two-vessel study: %s style, SNR %.0f, swirl phase 0.2-0.45 in vessel A, "
          "%d true vortex voxel-frames (%d in vessel B)"
          % (a.style, a.snr, truth.sum(), (truth & in_b).sum()))
    for criterion in ("lambda2", "residual_vorticity"):
        det = detections(data, criterion)
        near = print_score(criterion, det, truth)
        print("  detected voxel-frames inside vortex-free vessel B: %d" % (det & in_b[None]).sum())
        if criterion == "lambda2":
            for f in range(len(det)):
                if truth[f].any() or det[f].any():
                    print("  frame %2d: true %d, detected %d, of which within a voxel of the truth "
                          "%d" % (f, truth[f].sum(), det[f].sum(), (det[f] & near[f]).sum()))


if __name__ == "__main__":
    main()
