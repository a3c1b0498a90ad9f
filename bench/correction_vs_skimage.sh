#!/usr/bin/env bash
# Correction benchmark: FlowLens' unwrap methods and eddy-current correction on a demo-size
# phantom, next to scikit-image's 3D unwrap_phase (frame by frame) on the same wrapped phase.
# Usage: bash bench/correction_vs_skimage.sh [build-dir] [v_peak/VENC] [SNR] [skimage-frames]
set -euo pipefail
build="${1:-build}"
ratio="${2:-1.5}"
snr="${3:-15}"
frames="${4:-20}"
work="$(mktemp -d /tmp/flowlens-unwrap-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$build/bench/correction_stages" "$ratio" "$snr" "$work"
if /usr/bin/python3 -c 'import skimage' 2>/dev/null; then
  /usr/bin/python3 "$(dirname "$0")/skimage_unwrap.py" "$work" "$frames"
else
  echo "scikit-image (python3-skimage) not installed: no peer figures"
fi
