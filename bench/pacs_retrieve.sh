#!/usr/bin/env bash
# Retrieve throughput from a real PACS on loopback: the demo study (192 x 144 x 26 voxels, 20
# frames, 2080 files) stored into Debian's Orthanc with DCMTK's storescu, then fetched whole by
# C-GET with `flowlens-cli pacs get` and with DCMTK's getscu, alternately, median of N runs each.
# Prints images per second side by side (docs/pacs.md).
# Usage: bash bench/pacs_retrieve.sh [build-dir] [runs]   (default: build, 5)
set -euo pipefail
build="${1:-build}"
runs="${2:-5}"
cli="$build/app/cli/flowlens-cli"
work="$(mktemp -d /tmp/flowlens-pacs-bench.XXXXXX)"
orthanc_pid=""
cleanup() {
  [ -n "$orthanc_pid" ] && kill "$orthanc_pid" 2>/dev/null && wait "$orthanc_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
dicom_port=$(free_port)
http_port=$(free_port)
mkdir -p "$work/storage"
cat > "$work/orthanc.json" <<JSON
{"Name": "bench", "StorageDirectory": "$work/storage", "IndexDirectory": "$work/storage",
 "DicomAet": "ORTHANC", "DicomPort": $dicom_port, "HttpPort": $http_port,
 "RemoteAccessAllowed": false, "AuthenticationEnabled": false, "StorageCompression": false,
 "DicomModalities": {"flowlens": {"AET": "FLOWLENS", "Host": "127.0.0.1", "Port": 104,
                                  "AllowGet": true, "AllowFind": true}},
 "Plugins": []}
JSON
# Nagle's algorithm off for Orthanc and storescu (Debian's DCMTK leaves it on unless told; our
# client turns it off itself, docs/pacs.md).
TCP_NODELAY=1 /usr/sbin/Orthanc --logfile="$work/orthanc.log" "$work/orthanc.json" &
orthanc_pid=$!
for _ in $(seq 100); do
  "$cli" pacs echo --port "$dicom_port" --called-aet ORTHANC >/dev/null 2>&1 && break
  sleep 0.1
done

"$cli" phantom --out "$work/case" --quiet >/dev/null
files=$(find "$work/case/dicom" -type f | wc -l)
TCP_NODELAY=1 storescu -aec ORTHANC -aet STORESCU +sd +r 127.0.0.1 "$dicom_port" "$work/case/dicom"
uid=$("$cli" pacs find --port "$dicom_port" --called-aet ORTHANC --json |
  /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)[0]["study_instance_uid"])')

seconds() { local start end; start=$(date +%s.%N); "$@" >/dev/null 2>&1; end=$(date +%s.%N); awk "BEGIN {print $end - $start}"; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
getscu_run() {
  rm -rf "$work/getscu"; mkdir -p "$work/getscu"
  seconds env "$@" getscu -aet FLOWLENS -aec ORTHANC -S -k QueryRetrieveLevel=STUDY \
    -k StudyInstanceUID="$uid" -od "$work/getscu" 127.0.0.1 "$dicom_port"
  [ "$(find "$work/getscu" -type f | wc -l)" -eq "$files" ] || { echo "getscu: not every file arrived" >&2; exit 1; }
}
ours=(); peer=(); peer_nodelay=()
for run in $(seq "$runs"); do
  rm -rf "$work/got"
  ours+=("$(seconds "$cli" pacs get --port "$dicom_port" --called-aet ORTHANC --study "$uid" --out "$work/got" --quiet)")
  [ "$(find "$work/got" -name 'image_*.dcm' | wc -l)" -eq "$files" ] || { echo "pacs get: not every file arrived" >&2; exit 1; }
  peer_nodelay+=("$(getscu_run TCP_NODELAY=1)")
  [ "$run" -eq 1 ] && peer+=("$(getscu_run TCP_NODELAY=0)")  # slow: once
done
ours_t=$(printf '%s\n' "${ours[@]}" | median)
peer_t=$(printf '%s\n' "${peer_nodelay[@]}" | median)
slow_t=$(printf '%s\n' "${peer[@]}" | median)
echo "C-GET of the demo study ($files files) from Orthanc $(/usr/sbin/Orthanc --version | head -1 | awk '{print $NF}') on loopback, median of $runs runs"
printf "%-28s %10s %14s\n" "tool (DCMTK 3.6.7)" "wall (s)" "images/s"
printf "%-28s %10.2f %14.0f\n" "flowlens-cli pacs get" "$ours_t" "$(awk "BEGIN {print $files / $ours_t}")"
printf "%-28s %10.2f %14.0f\n" "getscu, TCP_NODELAY=1" "$peer_t" "$(awk "BEGIN {print $files / $peer_t}")"
printf "%-28s %10.2f %14.0f  (one run)\n" "getscu as Debian builds it" "$slow_t" "$(awk "BEGIN {print $files / $slow_t}")"
