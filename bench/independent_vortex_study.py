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
import math

import numpy as np

from independent_study_support import (detections, print_score, run_study, write_noisy_study,
                                       writer)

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


def magnitude_of(rel, inside):
    body = (rel[..., 0] / 46.0) ** 2 + (rel[..., 1] / 52.0) ** 2 <= 1.0
    return np.where(inside, 1000.0, np.where(body, 550.0, 0.0))


def write_study(out, style, snr, seed):
    args = writer.build_parser().parse_args(
        ["--style", style, "--out", out, "--size", "48x56x32", "--frames", "12",
         "--spacing", "2.2x2.2x2.5", "--orientation", "sagittal", "--tilt-deg", "15,10,5",
         "--venc", str(VENC), "--seed", str(seed)])
    write_noisy_study(args, snr, seed, analytic_velocity, magnitude_of)


def main():
    a, data, _, truth = run_study(".independent_vortex_study", "siemens-inplane", 3, write_study,
                                  analytic_velocity, "sagittal")
    print("independent study: %s style, SNR %.0f, oblique tube, Lamb-Oseen swirl phase 0.15-0.5, "
          "%d true vortex voxel-frames" % (a.style, a.snr, truth.sum()))
    for criterion in ("lambda2", "residual_vorticity"):
        print_score(criterion, detections(data, criterion), truth)


if __name__ == "__main__":
    main()
