#!/usr/bin/env bash
# Checks that an installed libbccspline can be used from outside its source tree. Called by the
# tests in CMakeLists.txt next to this file, and usable by hand:
#
#   run_consumer.sh install   <build-dir> <prefix> [<config>]
#       Installs the build tree <build-dir> into <prefix>, replacing whatever was there.
#   run_consumer.sh cmake     <prefix> <consumer-src> <work-dir> <version> [<config>]
#       Configures and builds <consumer-src> with find_package(bccspline <version>) against
#       <prefix>, checks that the package came from there, then runs the consumer.
#   run_consumer.sh pkgconfig <prefix> <libdir> <consumer-src> <work-dir> <version>
#       Compiles <consumer-src>/main.cpp with the flags of <prefix>/<libdir>/pkgconfig/
#       bccspline.pc (--static when only libbccspline.a is installed), then runs it.
#
#   run_consumer.sh examples  <prefix> <examples-src> <work-dir> [<config>]
#       Builds the C++ examples (examples/cpp) against <prefix> and runs each of them.
#
# The consumer must print "bccspline <version>" first. Environment: CMAKE, CXX and PKG_CONFIG
# name the tools (default cmake, c++, pkg-config); CMAKE_GENERATOR is honoured by cmake itself.
set -euo pipefail

cmake_bin=${CMAKE:-cmake}
cxx=${CXX:-c++}
pkg_config=${PKG_CONFIG:-pkg-config}

usage() {
  sed -n '2,17p' "$0" >&2
  exit 2
}

# Runs the consumer binary $1 and checks the version line it prints against $2.
run_and_check() {
  local exe=$1 version=$2 output
  output=$("$exe")
  printf '%s\n' "$output"
  if [[ $(head -n 1 <<<"$output") != "bccspline $version" ]]; then
    echo "consumer reported '$(head -n 1 <<<"$output")', expected 'bccspline $version'" >&2
    exit 1
  fi
}

mode=${1:-}
[[ $# -ge 1 ]] && shift
case $mode in
  install)
    [[ $# -ge 2 && $# -le 3 ]] || usage
    build=$1 prefix=$2 config=${3:-}
    rm -rf "$prefix"
    "$cmake_bin" --install "$build" --prefix "$prefix" ${config:+--config "$config"}
    ;;

  cmake)
    [[ $# -ge 4 && $# -le 5 ]] || usage
    prefix=$1 src=$2 work=$3 version=$4 config=${5:-}
    rm -rf "$work"
    # CMAKE_FIND_USE_PACKAGE_REGISTRY=OFF: a package registered elsewhere on this machine
    # must not stand in for the one under test.
    "$cmake_bin" -S "$src" -B "$work" \
      -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
      -DBCCSPLINE_REQUIRED_VERSION="$version" \
      ${config:+-DCMAKE_BUILD_TYPE="$config"}
    # find_package() also searches the system prefixes; make sure it took the tested prefix.
    found=$(sed -n 's/^bccspline_DIR:[A-Z]*=//p' "$work/CMakeCache.txt")
    case $(realpath -m "$found") in
      "$(realpath -m "$prefix")"/*) ;;
      *) echo "bccspline was found in '$found', not under '$prefix'" >&2; exit 1 ;;
    esac
    "$cmake_bin" --build "$work" ${config:+--config "$config"}
    exe=$(find "$work" -type f -name bccspline_consumer -perm -u+x | head -n 1)
    [[ -n $exe ]] || { echo "no bccspline_consumer built in $work" >&2; exit 1; }
    run_and_check "$exe" "$version"
    ;;

  pkgconfig)
    [[ $# -eq 5 ]] || usage
    prefix=$1 libdir=$2 src=$3 work=$4 version=$5
    if [[ $libdir = /* ]]; then full_libdir=$libdir; else full_libdir=$prefix/$libdir; fi
    export PKG_CONFIG_PATH="$full_libdir/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
    static=()
    if [[ ! -e $full_libdir/libbccspline.so && -e $full_libdir/libbccspline.a ]]; then
      static=(--static)
    fi
    # Word splitting of the flags is intended, as in any Makefile using pkg-config.
    cflags=$("$pkg_config" --cflags bccspline)
    libs=$("$pkg_config" --libs "${static[@]}" bccspline)
    echo "pkg-config${static:+ ${static[*]}}: $cflags $libs"
    rm -rf "$work"
    mkdir -p "$work"
    # shellcheck disable=SC2086
    "$cxx" -std=c++17 $cflags "$src/main.cpp" -o "$work/bccspline_consumer" $libs
    export LD_LIBRARY_PATH="$full_libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    run_and_check "$work/bccspline_consumer" "$version"
    ;;

  examples)
    [[ $# -ge 3 && $# -le 4 ]] || usage
    prefix=$1 src=$2 work=$3 config=${4:-}
    rm -rf "$work"
    "$cmake_bin" -S "$src" -B "$work" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
      ${config:+-DCMAKE_BUILD_TYPE="$config"}
    "$cmake_bin" --build "$work" ${config:+--config "$config"}
    find_example() { find "$work" -type f -name "$1" -perm -u+x | head -n 1; }
    for example in reconstruct resample_cc_to_bcc; do
      exe=$(find_example $example)
      [[ -n $exe ]] || { echo "example $example was not built" >&2; exit 1; }
      "$exe" || { echo "example $example failed" >&2; exit 1; }
    done
    exe=$(find_example render_isosurface)
    [[ -n $exe ]] || { echo "example render_isosurface was not built" >&2; exit 1; }
    "$exe" "$work/isosurface.png" || { echo "example render_isosurface failed" >&2; exit 1; }
    [[ $(head -c 8 "$work/isosurface.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
      { echo "render_isosurface wrote no PNG" >&2; exit 1; }
    ;;

  *)
    usage
    ;;
esac
