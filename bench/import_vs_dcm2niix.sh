#!/usr/bin/env bash
# Import benchmark: a 192 x 144 x 26 voxel, 20-frame phantom study (4 x 520 = 2080 files) read by
# flowlens-cli import and by dcm2niix on the same files, warm page cache, median of N runs.
# Prints wall time and peak memory side by side, and our peak memory against the decoded data.
# Usage: bash bench/import_vs_dcm2niix.sh [build-dir] [style|all] [runs]   (default: all, 5)
set -euo pipefail
build="${1:-build}"
style="${2:-all}"
runs="${3:-5}"
if [ "$style" = all ]; then
  for s in siemens ge philips enhanced; do bash "$0" "$build" "$s" "$runs"; echo; done
  exit 0
fi
cli="$build/app/cli/flowlens-cli"
work="$(mktemp -d /tmp/flowlens-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT

"$cli" phantom --out "$work/case" --style "$style" --quiet >/dev/null
dicom="$work/case/dicom"
files=$(find "$dicom" -type f | wc -l)
source "$(dirname "$0")/import_timing.sh"
read -r ours_t ours_m peer_t peer_m < <(compare_import_tools "$cli" "$dicom" "$runs" "$work")

# Decoded data: 4 float32 volumes (magnitude, 3 velocity components) per frame.
decoded_mb=$(awk 'BEGIN {printf "%.1f", 192*144*26*20*4*4/1e6}')
echo "import benchmark: $style style, $files files, 192x144x26 voxels x 20 frames, median of $runs runs"
printf "%-34s %10s %14s\n" "tool" "wall (s)" "peak RSS (MB)"
printf "%-34s %10s %14.1f\n" "flowlens-cli import (.vti output)" "$ours_t" "$(awk "BEGIN{print $ours_m/1024}")"
printf "%-34s %10s %14.1f\n" "dcm2niix (NIfTI output)" "$peer_t" "$(awk "BEGIN{print $peer_m/1024}")"
printf "decoded data (float32): %s MB; flowlens peak / decoded = %s (goal <= 1.5)\n" "$decoded_mb" \
  "$(awk "BEGIN{printf \"%.2f\", $ours_m/1024*1.048576/$decoded_mb}")"
echo "stages of one in-memory import (bench/import_stages):"
"$build/bench/import_stages" "$dicom" "$work/stages"
