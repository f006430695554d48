#!/usr/bin/env bash
# Installs the Debian 12 packages bccspline needs to build and test, and only
# those that are missing: a no-op (no apt call at all) when everything is there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  pocl-opencl-icd ocl-icd-opencl-dev opencl-c-headers opencl-clhpp-headers
  libclfft-dev
  libopenimageio-dev fonts-dejavu-core
  catch2
  libnifti2-dev libteem-dev zlib1g-dev mricron-data
  clang libclang-rt-14-dev
  nlohmann-json3-dev
  libfftw3-dev
  gnuplot-nox
  python3-venv python3-dev ninja-build
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

echo "bccspline: installing missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
