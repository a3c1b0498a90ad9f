#!/usr/bin/env bash
# Builds the libFuzzer targets in build-fuzz/ and runs each for a bounded time; fails on a finding.
# Usage: bash fuzz/run.sh [-j N] [seconds per target (600)] [target: dicom|vtp|parameters]
#   -j N or FUZZ_JOBS=N: run N targets at once (default 1, one after the other).
#   FUZZ_BUILD_JOBS=N: parallel compile jobs for the build (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."

jobs="${FUZZ_JOBS:-1}"
while getopts "j:" opt; do
  case "$opt" in
    j) jobs="$OPTARG" ;;
    *) echo "usage: bash fuzz/run.sh [-j N] [seconds] [dicom|vtp|parameters]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
seconds="${1:-600}"
only="${2:-}"
only="${only#fuzz_}"
only="${only%_file}"
[[ "$seconds" =~ ^[0-9]+$ && "$jobs" =~ ^[1-9][0-9]*$ ]] || {
  echo "run.sh: seconds and -j need whole numbers" >&2
  exit 2
}

build=build-fuzz
names=(dicom vtp parameters)
declare -A target=([dicom]=fuzz_dicom_file [vtp]=fuzz_vtp_file [parameters]=fuzz_parameters)
declare -A dict=([dicom]=fuzz/dicom.dict)
if [[ -n "$only" ]]; then
  [[ -n "${target[$only]:-}" ]] || { echo "run.sh: unknown target '$only'" >&2; exit 2; }
  names=("$only")
fi

# One run at a time per build folder: two would share logs, corpora and the build.
mkdir -p "$build"
exec 9>"$build/.run.lock"
flock -n 9 || { echo "run.sh: another fuzz/run.sh is using $build/" >&2; exit 1; }

nice -n 10 cmake -S . -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLOWLENS_BUILD_FUZZ=ON \
  -DFLOWLENS_BUILD_TESTS=OFF -DFLOWLENS_BUILD_BENCH=OFF >/dev/null
build_targets=()
for n in "${names[@]}"; do build_targets+=("${target[$n]}"); done
nice -n 10 cmake --build "$build" --parallel "${FUZZ_BUILD_JOBS:-1}" --target "${build_targets[@]}"

# Sanitizer reports must stop the run and name the source line; libFuzzer handles leaks itself.
# allocator_may_return_null: an impossible allocation fails as with glibc (VTK then throws).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:symbolize=1:allocator_may_return_null=1}"
if [[ -z "${ASAN_SYMBOLIZER_PATH:-}" && -x /usr/lib/llvm-14/bin/llvm-symbolizer ]]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
if [[ -f .ci/lsan.supp && -z "${LSAN_OPTIONS:-}" ]]; then
  export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
fi

stamp="$build/logs/.started"
mkdir -p "$build/logs"
touch "$stamp"

# Runs one target on its working corpus (seeded from fuzz/corpus/, which is never written).
fuzz_one() {
  local n="$1"
  local corpus="$build/corpus/$n" artifacts="$build/artifacts/$n" log="$build/logs/$n.log"
  mkdir -p "$corpus" "$artifacts"
  cp -n fuzz/corpus/"$n"/* "$corpus"/ 2>/dev/null || true
  # A single huge allocation (a lying array in a .vtp) fails with bad_alloc as in production
  # (allocator_may_return_null below): only resident memory counts as an out-of-memory finding.
  local args=("$corpus" -max_total_time="$seconds" -rss_limit_mb=4096 -malloc_limit_mb=65536 -timeout=10
              -print_final_stats=1 -artifact_prefix="$artifacts/")
  [[ -n "${dict[$n]:-}" ]] && args+=(-dict="${dict[$n]}")
  echo "run.sh: fuzzing ${target[$n]} for ${seconds} s (log: $log)"
  local rc=0
  nice -n 10 "$build/fuzz/${target[$n]}" "${args[@]}" >"$log" 2>&1 || rc=$?
  echo "$rc" >"$build/logs/$n.rc"
}

running=0
for n in "${names[@]}"; do
  if ((jobs > 1)); then
    fuzz_one "$n" &
    running=$((running + 1))
    if ((running >= jobs)); then
      wait -n || true
      running=$((running - 1))
    fi
  else
    fuzz_one "$n"
  fi
done
wait

status=0
echo
printf '%-12s %10s %10s %12s  %s\n' target exec/s corpus new-units findings
for n in "${names[@]}"; do
  log="$build/logs/$n.log"
  rc="$(cat "$build/logs/$n.rc")"
  eps="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  added="$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -1)"
  files="$(find "$build/corpus/$n" -type f | wc -l)"
  mapfile -t found < <(find "$build/artifacts/$n" -type f -newer "$stamp" \
    \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | sort)
  if ((${#found[@]} > 0)); then
    summary="${found[*]}"
    status=1
  elif [[ "$rc" != 0 ]]; then
    summary="libFuzzer exited with $rc and left no artifact: see $log"
    status=1
  else
    summary=none
  fi
  printf '%-12s %10s %10s %12s  %s\n' "${target[$n]}" "${eps:-?}" "$files" "${added:-?}" "$summary"
done

# For each finding: the sanitizer's or libFuzzer's headline and the top frames of its stack.
noise='__sanitizer|__asan|__ubsan|fuzzer::|in (malloc|calloc|realloc|operator new|main|_start) '
noise+='|nptl/|signal/|stdlib/|csu/|__cxa_|in __gnu_cxx::|std::terminate|libstdc\+\+|libc\.so'
for n in "${names[@]}"; do
  log="$build/logs/$n.log"
  headline='^==[0-9]+==ERROR|runtime error:|deadly signal|ERROR: libFuzzer'
  if grep -qE "$headline|^SUMMARY:" "$log"; then
    echo
    echo "== ${target[$n]} ($log)"
    grep -m1 -E "$headline" "$log" || true
    # The first stack only, without the sanitizer, libFuzzer, libc and unwinding frames.
    awk '/^ +#[0-9]+ /{s=1; print; next} s{exit}' "$log" |
      grep -vE "$noise" | head -8 | cut -c1-240 || true
    grep -m1 '^SUMMARY:' "$log" || true
    echo "reproduce: $build/fuzz/${target[$n]} <artifact>"
  fi
done
exit "$status"
