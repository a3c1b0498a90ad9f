#!/usr/bin/env bash
# The whole `flowlens-cli process` run on the demo-size phantom (192 x 144 x 26, 20 frames,
# 2080 DICOM files, aliased, order-2 eddy currents): without the cache, then again with a changed
# vortex level so that correction and segmentation come from the cache.
# Usage: bash bench/process_whole.sh [build-dir]
set -euo pipefail
build="${1:-build}"
cli="$build/app/cli/flowlens-cli"
work="$(mktemp -d /tmp/flowlens-process-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$cli" phantom --out "$work/case" --venc 100 --peak-velocity 130 --snr 15 --eddy-order 2 --quiet
cat "$work/case/dicom"/* > /dev/null  # warm the page cache
echo "== cold (no cache)"
/usr/bin/time -f "wall %e s, peak RSS %M KB" "$cli" process "$work/case/dicom" \
  --out "$work/out1" --eddy-order 2 --cache "$work/cache" --quiet
echo "== changed vortex level (correction and segmentation from the cache)"
/usr/bin/time -f "wall %e s, peak RSS %M KB" "$cli" process "$work/case/dicom" \
  --out "$work/out2" --eddy-order 2 --cache "$work/cache" --extent-fraction 0.15 --quiet
