#!/usr/bin/env bash
# Cohort throughput (issue 16): the same cohort of small aorta phantoms (96 x 72 x 13 voxels,
# 10 frames, two groups of peak velocity) run by `flowlens-cli cohort` with 1 and 2 jobs, next to
# the emitted snakemake workflow with 1 and 2 cores; every run from nothing (no stage cache, a
# new cohort folder). Prints cases per minute. Asserts nothing.
# Usage: bash bench/cohort_throughput.sh [build-dir] [cases (default 12)] [size (default 96x72x13)]
set -euo pipefail
build="${1:-build}"
cases="${2:-12}"
size="${3:-96x72x13}"
cli="$(realpath "$build/app/cli/flowlens-cli")"
work="$(mktemp -d /tmp/flowlens-cohort-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
echo "case_id,path,group" > "$work/manifest.csv"
for i in $(seq 1 "$cases"); do
  speed=$((i % 2 ? 90 : 130))
  "$cli" phantom --out "$work/case$i" --size "$size" --spacing 3.4x3.4x4.4 --frames 10 \
    --peak-velocity "$speed" --seed "$i" --quiet > /dev/null
  echo "case$i,case$i/dicom,v$speed" >> "$work/manifest.csv"
done
cat "$work"/case*/dicom/* > /dev/null  # warm the page cache
rate() {  # cases, seconds -> cases per minute
  awk -v n="$1" -v s="$2" 'BEGIN { printf "%.1f", 60 * n / s }'
}
seconds() {  # runs a command, prints its wall time in seconds
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2>&1 || true
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'
}
echo "$cases cases of $size voxels, 10 frames, on $(nproc) cores"
printf "%-28s %10s %14s\n" "runner" "wall (s)" "cases/minute"
for jobs in 1 2; do
  t=$(seconds "$cli" cohort "$work/manifest.csv" --out "$work/builtin$jobs" --jobs "$jobs" \
    --no-cache --quiet)
  printf "%-28s %10s %14s\n" "flowlens-cli cohort, $jobs job(s)" "$t" "$(rate "$cases" "$t")"
  "$cli" cohort "$work/manifest.csv" --out "$work/snake$jobs" --emit snakemake --no-cache \
    > /dev/null
  t=$(cd "$work/snake$jobs" && seconds snakemake --snakefile Snakefile --cores "$jobs" --quiet)
  printf "%-28s %10s %14s\n" "snakemake, $jobs core(s)" "$t" "$(rate "$cases" "$t")"
  cmp -s "$work/builtin$jobs/cases.csv" "$work/snake$jobs/cases.csv" ||
    echo "  (the two cases.csv differ!)"
done
