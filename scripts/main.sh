#!/usr/bin/env bash
# The main job: installs what is missing, builds, and prints the filter report
# (every filter: support, neighbours, table bytes and time, integral, partition of unity,
# table accuracy) on the default OpenCL device.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
"$root/build/host/bccspline" filters "$@"
