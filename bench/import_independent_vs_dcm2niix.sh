#!/usr/bin/env bash
# Import benchmark on studies FlowLens did not write: the independent pydicom writer
# (tests/integration/vendor_studies/make_vendor_study.py: file names without meaning, in random
# order) at the demo size, 192 x 144 x 26 voxels x 20 frames, for each vendor style and a JPEG-LS
# copy of the Siemens one. flowlens-cli import and dcm2niix read the same files, median of N runs,
# once with the machine quiet and once with one core kept busy by another process.
# Usage: bash bench/import_independent_vs_dcm2niix.sh [build-dir] [runs (5)] [style ...]
#   styles: siemens-inplane ge-scale philips-vector enhanced-standard siemens-xa-enhanced
#           siemens-inplane+jpeg-ls (default: all six)
set -euo pipefail
build="${1:-build}"
runs="${2:-5}"
shift $(($# < 2 ? $# : 2))
styles=("$@")
[ ${#styles[@]} -gt 0 ] || styles=(siemens-inplane ge-scale philips-vector enhanced-standard
                                    siemens-xa-enhanced siemens-inplane+jpeg-ls)
here="$(cd "$(dirname "$0")" && pwd)"
writer="$here/../tests/integration/vendor_studies/make_vendor_study.py"
cli="$build/app/cli/flowlens-cli"
work="$(mktemp -d /tmp/flowlens-bench-independent.XXXXXX)"
busy=""
trap '[ -n "$busy" ] && kill "$busy" 2>/dev/null; rm -rf "$work"' EXIT
source "$here/import_timing.sh"

size=192x144x26
frames=20
decoded_mb=$(awk "BEGIN {printf \"%.1f\", 192*144*26*$frames*4*4/1e6}")  # 4 float32 volumes/frame
mb() { [ "$1" = n/a ] && echo n/a || awk "BEGIN {printf \"%.0f\", $1/1024}"; }
ratio() { [ "$2" = n/a ] && echo n/a || awk "BEGIN {printf \"%.2f\", $1/$2}"; }

echo "import of independent-writer studies ($size voxels x $frames frames, decoded float32" \
  "$decoded_mb MB), median of $runs runs; ratio = flowlens / dcm2niix wall time"
printf "%-24s %6s | %7s %7s %5s | %7s %7s %5s | %8s %6s %8s\n" "style" "files" "ours" "dcm2niix" \
  "ratio" "ours" "dcm2niix" "ratio" "ours MB" "/dec" "peer MB"
printf "%-24s %6s | %21s | %21s |\n" "" "" "quiet (s)" "one core busy (s)"
for style in "${styles[@]}"; do
  base="${style%+jpeg-ls}"
  study="$work/$base"
  if [ ! -d "$study/dicom" ]; then
    /usr/bin/python3 "$writer" --style "$base" --out "$study" --size "$size" --frames "$frames" \
      --spacing 1.7x1.7x2.2 >/dev/null
  fi
  dicom="$study/dicom"
  if [ "$style" != "$base" ]; then  # JPEG-LS lossless, as some archives store
    dicom="$study/dicom-jpeg-ls"
    mkdir -p "$dicom"
    for f in "$study/dicom"/*; do dcmcjpls "$f" "$dicom/$(basename "$f")"; done
  fi
  files=$(find "$dicom" -type f | wc -l)
  read -r qt qm pt pm < <(compare_import_tools "$cli" "$dicom" "$runs" "$work")
  (while :; do :; done) &
  busy=$!
  read -r bt bm bpt bpm < <(compare_import_tools "$cli" "$dicom" "$runs" "$work")
  kill "$busy"; busy=""
  printf "%-24s %6s | %7s %7s %5s | %7s %7s %5s | %8s %6s %8s\n" "$style" "$files" "$qt" "$pt" \
    "$(ratio "$qt" "$pt")" "$bt" "$bpt" "$(ratio "$bt" "$bpt")" "$(mb "$qm")" \
    "$(awk "BEGIN {printf \"%.2f\", $qm/1024*1.048576/$decoded_mb}")" "$(mb "$pm")"
  rm -rf "$study/dicom-jpeg-ls"
done
