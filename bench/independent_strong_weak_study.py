#!/usr/bin/python3
"""A strong and a weak transient swirl in one oblique vessel, at different places and (mostly)
different phases, written as DICOM by the independent pydicom writer
(tests/integration/vendor_studies/make_vendor_study.py), processed by `flowlens-cli process` with
its defaults, and scored per vortex against a truth computed here in numpy from the analytic
field. Written by a helper who read neither FlowLens' phantoms, its writer nor its score.

What it measures: a region rule relative to the cycle's strongest region drops a weak vortex that
is well above the noise. The truth gives each vortex its own level: its core is where the lambda2
of the analytic field with only that vortex present (the vortex-free flow, pure axial shear, has
lambda2 0) is below 0.2 of that vortex's own most negative value over the cycle, in the lumen.

Field (LPS, mm, cm/s, from the slab's centre; z along the axis, r from it):
  vessel: radius 10 mm, axis (0.28, 0.18, 1) normalised through (4, -3, 0); pulsatile Poiseuille
          flow u0(phase) (1 - (r/R)^2), u0 from 12 cm/s to 90 cm/s at phase 0.22, a dip to
          about 4 cm/s at phase 0.5;
  swirls: azimuthal velocity V env(phase) 2 (r/c) / (1 + (r/c)^2) (1 - (r/R)^2)
          exp(-0.5 ((z - zc) / 9)^2) (a Kaufmann-Scully core), env = sin(pi s) over its life,
          zc moving downstream during it;
    strong: V 55 cm/s, c 4.5 mm, life phase 0.09 to 0.52, zc from -24 to -14 mm;
    weak:   V 19 cm/s, c 4 mm, turning the other way, life phase 0.36 to 0.78, zc from 22 to 30 mm;
  about 40 mm apart along the axis in the frame where both are present (frame 7).
  A body (elliptic cylinder along S) of static tissue with air around it.
Grid: 44 x 60 x 30 voxels of 2.2 x 2.2 x 2.4 mm, coronal tilted -10, 12, 7 degrees, 16 frames over
RR 1000 ms, VENC 150 cm/s.

  /usr/bin/python3 bench/independent_strong_weak_study.py CLI WORKDIR [--snr 10]
      [--style ge-scale] [--seed 11]
Prints the truth per vortex (its lambda2 extreme, its events' frames, its cores' size), FlowLens'
own lambda2 extreme near each vortex's cores, lambda2's detections per frame, then per criterion
(lambda2, residual vorticity): events found, core recall, precision, false regions per frame and
in the frames without an event, and events found and core recall per vortex. SNR 1000 stands
for noiseless (the noise hooks need an SNR). Needs Debian's numpy, scipy, pydicom and python3-vtk9.
"""
import math

import numpy as np

from independent_study_support import (score_per_vortex, write_and_process, write_noisy_study,
                                       writer)

FRAMES = 16
ORIENTATION = "coronal"
VENC = 150.0
AXIS = np.array([0.28, 0.18, 1.0]) / np.linalg.norm([0.28, 0.18, 1.0])  # LPS
E1 = np.cross(AXIS, [0.0, 1.0, 0.0])
E1 /= np.linalg.norm(E1)
E2 = np.cross(AXIS, E1)
FOOT = np.array([4.0, -3.0, 0.0])  # mm from the slab's centre
RADIUS = 10.0  # mm
AXIAL_SIGMA = 9.0  # mm
# name, V (cm/s, signed: the sense of turning), core c (mm), life (phase), zc at its start and end
VORTICES = [("strong", 55.0, 4.5, (0.09, 0.52), (-24.0, -14.0)),
            ("weak", -19.0, 4.0, (0.36, 0.78), (22.0, 30.0))]
NAMES = ["%s (vortex %d)" % (v[0], n + 1) for n, v in enumerate(VORTICES)]


def centreline(phase):
    return (12.0 + 78.0 * math.exp(-((phase - 0.22) / 0.10) ** 2)
            - 8.0 * math.exp(-((phase - 0.50) / 0.06) ** 2))


def envelope(vortex, phase):
    """Strength in [0, 1] and centre along the axis (mm) of a vortex at phase."""
    _, _, _, (start, end), (z0, z1) = vortex
    s = (phase - start) / (end - start)
    if not 0.0 < s < 1.0:
        return 0.0, z0
    return math.sin(math.pi * s), z0 + (z1 - z0) * s


def velocity_with(vortices):
    """The analytic field with the given vortices: (rel, phase) -> (cm/s [..., 3], lumen)."""
    def velocity(rel, phase):
        d = rel - FOOT
        x, y, z = d @ E1, d @ E2, d @ AXIS
        r2 = x * x + y * y
        lumen = r2 <= RADIUS ** 2
        taper = 1.0 - r2 / RADIUS ** 2
        v = (centreline(phase) * taper)[..., None] * AXIS
        for vortex in vortices:
            env, zc = envelope(vortex, phase)
            if env == 0.0:
                continue
            _, speed, core, _, _ = vortex
            # v_theta / r of the Kaufmann-Scully core 2 V (r/c) / (1 + (r/c)^2), without 1/r
            omega = (speed * env * 2.0 / (core * (1.0 + r2 / core ** 2)) * taper
                     * np.exp(-0.5 * ((z - zc) / AXIAL_SIGMA) ** 2))
            v = v + omega[..., None] * (x[..., None] * E2 - y[..., None] * E1)
        return np.where(lumen[..., None], v, 0.0), lumen
    return velocity


analytic_velocity = velocity_with(VORTICES)


def velocity_alone(n):
    return velocity_with([VORTICES[n]])


def magnitude_of(rel, lumen):
    body = (rel[..., 0] / 42.0) ** 2 + (rel[..., 1] / 31.0) ** 2 <= 1.0
    return np.where(lumen, 1000.0, np.where(body, 550.0, 0.0))


def write_study(out, style, snr, seed):
    args = writer.build_parser().parse_args(
        ["--style", style, "--out", out, "--size", "44x60x30", "--frames", str(FRAMES),
         "--spacing", "2.2x2.2x2.4", "--orientation", ORIENTATION, "--tilt-deg=-10,12,7",
         "--venc", str(VENC), "--seed", str(seed)])
    write_noisy_study(args, snr, seed, analytic_velocity, magnitude_of)


def main():
    a, data, rel, phases = write_and_process(".independent_strong_weak_study", "ge-scale", 11,
                                             write_study, ORIENTATION, default_snr=10.0)
    print("independent strong/weak study: %s style, SNR %g, seed %d, one oblique vessel (R 10 mm, "
          "2.2 mm voxels), a strong swirl (phase 0.09-0.52) and a weak one (0.36-0.78), %d frames"
          % (a.style, a.snr, a.seed, FRAMES))
    score_per_vortex(data, velocity_alone, len(VORTICES), rel, phases, NAMES)


if __name__ == "__main__":
    main()
