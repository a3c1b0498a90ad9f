#!/usr/bin/env bash
# How `flowlens-cli process` scales: the demo-size phantom (192 x 144 x 26 x 20, 2080 files) and
# a large one (256 x 208 x 60 x 25, 6000 files), each processed without the cache. Prints the
# wall time of each stage, the peak RSS and both against the voxel-frames and decoded data
# (4 float32 arrays per voxel and frame). The large study needs about 3 GB of disk and memory.
# Usage: bash bench/process_scale.sh [build-dir]
set -euo pipefail
build="${1:-build}"
cli="$build/app/cli/flowlens-cli"
work="$(mktemp -d /tmp/flowlens-scale-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT

run() {  # name size frames spacing
  local name="$1" size="$2" frames="$3" spacing="$4"
  "$cli" phantom --out "$work/$name" --size "$size" --frames "$frames" --spacing "$spacing" \
    --venc 100 --peak-velocity 130 --snr 15 --eddy-order 2 --quiet >/dev/null
  cat "$work/$name/dicom"/* >/dev/null  # warm the page cache
  /usr/bin/time -f "%e %M" -o "$work/$name.time" "$cli" process "$work/$name/dicom" \
    --out "$work/$name.out" --eddy-order 2 --no-cache >"$work/$name.log" 2>&1
  read -r wall kb <"$work/$name.time"
  local voxels
  voxels=$(echo "$size" | tr 'x' '*' | bc)
  local vf=$((voxels * frames))
  local decoded_mb
  decoded_mb=$(awk "BEGIN{printf \"%.0f\", $vf*16/1e6}")
  local stages
  stages=$(grep -E "^(correction|segmentation|analysis): (computed|from cache), " "$work/$name.log" |
    sed -E 's/: (computed|from cache), / /; s/ s$//' | awk '{printf "%s %.1f s  ", $1, $2}')
  printf "%-6s %-12s %6s frames %7.1f M voxel-frames  wall %6.1f s  peak %6.0f MB (%.2f x decoded %s MB)  %s\n" \
    "$name" "$size" "$frames" "$(awk "BEGIN{print $vf/1e6}")" "$wall" "$(awk "BEGIN{print $kb/1024}")" \
    "$(awk "BEGIN{print $kb*1024/1e6/$decoded_mb}")" "$decoded_mb" "$stages"
}

run demo 192x144x26 20 1.7x1.7x2.2
run large 256x208x60 25 1.5x1.5x1.8
