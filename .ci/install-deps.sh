#!/usr/bin/env bash
# Installs every Debian 12 package that FlowLens' build, tests and benchmarks need.
# Idempotent: apt-get skips what is already installed. Run as root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git clang-format
  # libraries the modules link
  libdcmtk-dev libcharls-dev libopenjp2-7-dev zlib1g-dev libeigen3-dev libglm-dev libfftw3-dev
  nlohmann-json3-dev libvtk9-dev libinsighttoolkit5-dev libgdcm-tools libboost-dev libcli11-dev
  # rendering and the workstation (later stages)
  libegl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev libgl-dev qt6-base-dev libqt6opengl6-dev qt6-charts-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  dcmtk dcm2niix dicom3tools python3-pydicom python3-numpy python3-skimage python3-scipy python3-vtk9
  snakemake chromium poppler-utils
  # a real PACS for the PACS client's tests (started on loopback by the tests)
  orthanc orthanc-dicomweb curl
  xvfb xauth time
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run as root" >&2
  exit 1
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
