#!/usr/bin/env bash
# Segmentation, POD, gradients, lambda2 and residual vorticity on the demo-size aorta, with
# numpy's thin SVD of the same snapshot matrix next to FlowLens' POD.
# Usage: bash bench/pod_vs_numpy.sh [build-dir]
set -euo pipefail
build="${1:-build}"
work="$(mktemp -d /tmp/flowlens-pod-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$build/bench/analysis_stages" "$work/snapshots.f64"
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  /usr/bin/python3 "$(dirname "$0")/numpy_pod_svd.py" "$work/snapshots.f64"
else
  echo "numpy (python3-numpy) not installed: no peer figure"
fi
