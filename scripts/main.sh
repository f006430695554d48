#!/usr/bin/env bash
# The main job: installs what is missing, builds, and reproduces the paper's figures (Figures 4,
# 5 and 6, the CC counterparts and the error table) into figures/ (or the folder given as the
# first argument) on the default OpenCL device. Further arguments go to `bccspline figures`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="${1:-$root/figures}"
shift || true
bash "$root/scripts/build.sh"
"$root/build/host/bccspline" figures -o "$out" "$@"
echo "bccspline: the figures are in $out (figure4.png, figure5.png, figure6.png, figure_cc.png, table.md)"
