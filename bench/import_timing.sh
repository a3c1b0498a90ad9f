# Shared by the import benchmarks (source it): one flowlens-cli import and one dcm2niix run on the
# same folder, repeated, as median wall time and median peak RSS.
# compare_import_tools CLI DICOM_DIR RUNS WORK: prints "ours_s ours_kb peer_s peer_kb", the peer's
# as "n/a n/a" when dcm2niix writes no image (Debian's cannot decode JPEG-LS, for one).

import_run_once() {  # prints "seconds kilobytes" of one run of the command
  /usr/bin/time -f "%e %M" -o "$IMPORT_WORK/time" "$@" >/dev/null 2>&1 || true
  tail -n 1 "$IMPORT_WORK/time"  # after "Command exited with non-zero status N", if any
}

import_median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

compare_import_tools() {
  local cli="$1" dicom="$2" runs="$3"
  IMPORT_WORK="$4"
  cat "$dicom"/* >/dev/null  # warm the page cache for both tools alike
  local tool t m
  for tool in flowlens dcm2niix; do
    : >"$IMPORT_WORK/$tool.t"; : >"$IMPORT_WORK/$tool.m"
    for _ in $(seq "$runs"); do
      rm -rf "$IMPORT_WORK/out"; mkdir -p "$IMPORT_WORK/out"
      if [ "$tool" = flowlens ]; then
        read -r t m < <(import_run_once "$cli" import "$dicom" --out "$IMPORT_WORK/out/study" --quiet)
      else
        read -r t m < <(import_run_once dcm2niix -z n -b n -o "$IMPORT_WORK/out" "$dicom")
      fi
      echo "$t" >>"$IMPORT_WORK/$tool.t"; echo "$m" >>"$IMPORT_WORK/$tool.m"
    done
  done
  local peer="$(import_median <"$IMPORT_WORK/dcm2niix.t") $(import_median <"$IMPORT_WORK/dcm2niix.m")"
  ls "$IMPORT_WORK/out"/*.nii >/dev/null 2>&1 || peer="n/a n/a"
  echo "$(import_median <"$IMPORT_WORK/flowlens.t") $(import_median <"$IMPORT_WORK/flowlens.m") $peer"
}
