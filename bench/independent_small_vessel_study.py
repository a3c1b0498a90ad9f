#!/usr/bin/python3
"""Two small oblique branches (radius 7 and 6 mm, 1.4 mm voxels), each with one transient swirl
of its own strength and phase, written as DICOM by the independent pydicom writer
(tests/integration/vendor_studies/make_vendor_study.py), processed by `flowlens-cli process` with
its defaults, and scored per vortex against a truth computed here in numpy from the analytic
field. Written by a helper who read neither FlowLens' phantoms, its writer nor its score.

What it measures: vortices in small vessels, whose cores hold a fraction of a millilitre, and a
second vortex weaker than the first. Each vortex has its own truth: its core is where the lambda2
of the analytic field with only that vortex present (the vortex-free flow, pure axial shear, has
lambda2 0) is below 0.2 of that vortex's own most negative value over the cycle, in the lumens.

Field (LPS, mm, cm/s, from the slab's centre; z along a branch's axis, r from it):
  branch A: radius 7 mm, axis (0.18, 0.06, 1) normalised through (22.7, 5, 0); pulsatile
            Poiseuille flow, centreline 10 cm/s to 75 cm/s at phase 0.2;
  branch B: radius 6 mm, axis (-0.17, -0.04, 1) normalised through (-17.6, -2, 0), the two
            axes diverging from a point about 115 mm inferior (a V, 41 mm apart at the slab's
            centre, lumens 11 mm apart at the slab's inferior end); centreline 8 cm/s to 60 cm/s
            at phase 0.26;
  vortex 1 (branch A): azimuthal velocity V env 2 (r/c) / (1 + (r/c)^2) (1 - (r/R)^2)
            exp(-0.5 ((z - zc) / 6)^2) (a Kaufmann-Scully core), V 40 cm/s, c 2.8 mm,
            env = sin(pi s) over phase 0.05 to 0.55, zc from -6 to 2 mm;
  vortex 2 (branch B): V env (r/c) / sqrt(1 + (r/c)^4) (1 - (r/R)^2) exp(-0.5 ((z - zc) / 5.5)^2)
            (a Vatistas n = 2 core, turning the other way), V 50 cm/s, c 2.6 mm, env = sin(pi s)
            over phase 0.45 to 0.88, zc from -10 to -4 mm; its lambda2 extreme is about half of
            vortex 1's, so that the region rule relative to the strongest should keep it;
  A body (elliptic cylinder along S) of static tissue with air around it.
Grid: 64 x 36 x 60 voxels of 1.4 x 1.4 x 1.5 mm, axial tilted 9, -7, 14 degrees, 14 frames over
RR 1000 ms, VENC 120 cm/s.

  /usr/bin/python3 bench/independent_small_vessel_study.py CLI WORKDIR [--snr 10]
      [--style philips-vector] [--seed 13]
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

FRAMES = 14
ORIENTATION = "axial"
VENC = 120.0


def branch(direction, foot, radius, peak, peak_phase, floor):
    axis = np.array(direction) / np.linalg.norm(direction)
    e1 = np.cross(axis, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    return {"axis": axis, "e1": e1, "e2": np.cross(axis, e1), "foot": np.array(foot),
            "radius": radius, "peak": peak, "peak_phase": peak_phase, "floor": floor}


BRANCHES = [branch((0.18, 0.06, 1.0), (22.7, 5.0, 0.0), 7.0, 75.0, 0.20, 10.0),
            branch((-0.17, -0.04, 1.0), (-17.6, -2.0, 0.0), 6.0, 60.0, 0.26, 8.0)]


def kaufmann(r2, core):
    """v_theta / r of 2 (r/c) / (1 + (r/c)^2), without 1/r."""
    return 2.0 / (core * (1.0 + r2 / core ** 2))


def vatistas2(r2, core):
    """v_theta / r of (r/c) / sqrt(1 + (r/c)^4), without 1/r."""
    return 1.0 / (core * np.sqrt(1.0 + (r2 / core ** 2) ** 2))


# name, branch, profile, V (cm/s, signed: the sense of turning), core c (mm), axial sigma (mm),
# life (phase), zc at its start and end (mm)
VORTICES = [("vortex 1 (branch A)", 0, kaufmann, 40.0, 2.8, 6.0, (0.05, 0.55), (-6.0, 2.0)),
            ("vortex 2 (branch B)", 1, vatistas2, -50.0, 2.6, 5.5, (0.45, 0.88), (-10.0, -4.0))]
NAMES = [v[0] for v in VORTICES]


def centreline(b, phase):
    return b["floor"] + (b["peak"] - b["floor"]) * math.exp(-((phase - b["peak_phase"]) / 0.1) ** 2)


def envelope(vortex, phase):
    """Strength in [0, 1] and centre along its branch's axis (mm) of a vortex at phase."""
    (start, end), (z0, z1) = vortex[6], vortex[7]
    s = (phase - start) / (end - start)
    if not 0.0 < s < 1.0:
        return 0.0, z0
    return math.sin(math.pi * s), z0 + (z1 - z0) * s


def velocity_with(vortices):
    """The analytic field with the given vortices: (rel, phase) -> (cm/s [..., 3], lumens)."""
    def velocity(rel, phase):
        v = np.zeros(rel.shape)
        lumens = np.zeros(rel.shape[:-1], bool)
        for n, b in enumerate(BRANCHES):
            d = rel - b["foot"]
            x, y, z = d @ b["e1"], d @ b["e2"], d @ b["axis"]
            r2 = x * x + y * y
            lumen = r2 <= b["radius"] ** 2
            taper = 1.0 - r2 / b["radius"] ** 2
            vb = (centreline(b, phase) * taper)[..., None] * b["axis"]
            for vortex in vortices:
                if vortex[1] != n:
                    continue
                env, zc = envelope(vortex, phase)
                if env == 0.0:
                    continue
                _, _, profile, speed, core, sigma, _, _ = vortex
                omega = (speed * env * profile(r2, core) * taper
                         * np.exp(-0.5 * ((z - zc) / sigma) ** 2))
                vb = vb + omega[..., None] * (x[..., None] * b["e2"] - y[..., None] * b["e1"])
            v = np.where(lumen[..., None], vb, v)
            lumens |= lumen
        return v, lumens
    return velocity


analytic_velocity = velocity_with(VORTICES)


def velocity_alone(n):
    return velocity_with([VORTICES[n]])


def magnitude_of(rel, lumen):
    body = (rel[..., 0] / 46.0) ** 2 + (rel[..., 1] / 24.0) ** 2 <= 1.0
    return np.where(lumen, 1000.0, np.where(body, 550.0, 0.0))


def write_study(out, style, snr, seed):
    args = writer.build_parser().parse_args(
        ["--style", style, "--out", out, "--size", "64x36x60", "--frames", str(FRAMES),
         "--spacing", "1.4x1.4x1.5", "--orientation", ORIENTATION, "--tilt-deg=9,-7,14",
         "--venc", str(VENC), "--seed", str(seed)])
    write_noisy_study(args, snr, seed, analytic_velocity, magnitude_of)


def main():
    a, data, rel, phases = write_and_process(".independent_small_vessel_study", "philips-vector",
                                             13, write_study, ORIENTATION, default_snr=10.0)
    print("independent small-vessel study: %s style, SNR %g, seed %d, two oblique branches "
          "(R 7 and 6 mm, 1.4 mm voxels), one swirl in each (phase 0.05-0.55, 0.45-0.88), %d frames"
          % (a.style, a.snr, a.seed, FRAMES))
    score_per_vortex(data, velocity_alone, len(VORTICES), rel, phases, NAMES)


if __name__ == "__main__":
    main()
