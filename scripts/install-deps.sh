#!/usr/bin/env bash
# Installs the Debian 12 packages bccspline needs to build and test, and only
# those that are missing: a no-op (no apt call at all) when everything is there.
#   --with-vtk  also VTK's Python bindings and a virtual X server (python3-vtk9, xvfb), with
#               which bccspline-bench measures VTK as a peer of the ray caster (peer/* rows,
#               docs/benchmarks.md); without them those rows are left out.
set -euo pipefail

with_vtk=0
for arg in "$@"; do
  case "$arg" in
    --with-vtk) with_vtk=1 ;;
    *) echo "install-deps.sh: unknown option '$arg' (expected --with-vtk)" >&2; exit 2 ;;
  esac
done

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
if [ "$with_vtk" -eq 1 ]; then packages+=(python3-vtk9 xvfb xauth); fi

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
