#!/usr/bin/env bash
# Vortex criteria on one demo-size frame, with numpy's eigvalsh lambda2 on the same gradients.
# Usage: bash bench/vortex_criteria_vs_numpy.sh [build-dir]
set -euo pipefail
build="${1:-build}"
work="$(mktemp -d /tmp/flowlens-vortex-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$build/bench/vortex_criteria" "$work/gradients.f64"
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  /usr/bin/python3 "$(dirname "$0")/numpy_lambda2.py" "$work/gradients.f64"
else
  echo "numpy (python3-numpy) not installed: no peer figure"
fi
