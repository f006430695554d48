#!/usr/bin/env bash
# Convergence of plain and prefiltered reconstruction on the smooth signal `gauss`:
# bcc1, bcc2, bcc3, box-linear, box-cubic at BCC N³×2, N = 16, 24, 32, 48, and cc1, cc3 at CC M³
# with M = round(2^{1/3} N) (equal sample count), for --prefilter none, quasi and interp.
# Writes OUT/convergence-<prefilter>.json (the CLI's JSON output, kept as the source of the plot)
# and OUT/convergence.png (rms error against samples, log–log, one panel per prefilter).
#
# usage: scripts/convergence.sh [--plot-only] [BUILD_DIR [OUT_DIR]] [-- extra error options]
#   BUILD_DIR defaults to build, OUT_DIR to docs; extra options go to every `bccspline error`
#   call, e.g. -- --precise --points 20000.
#   --plot-only redraws the PNG from the JSON files already in OUT_DIR.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
plot_only=0
if [ "${1:-}" = "--plot-only" ]; then plot_only=1; shift; fi
build=${1:-$root/build}
out=${2:-$root/docs}
shift $(( $# >= 2 ? 2 : $# ))
if [ "${1:-}" = "--" ]; then shift; fi
extra=("$@")

filters=bcc1,bcc2,bcc3,box-linear,box-cubic,cc1,cc3
prefilters=(none quasi interp)
mkdir -p "$out"
if [ "$plot_only" -eq 0 ]; then
  for p in "${prefilters[@]}"; do
    echo "measuring --prefilter $p" >&2
    "$build/host/bccspline" error --signal gauss --filter "$filters" --resolution 16,24,32,48 \
      --prefilter "$p" --json --quiet "${extra[@]}" >"$out/convergence-$p.json"
  done
fi

# The JSON arrays have one key per line ("key": value,); awk turns each into gnuplot blocks,
# one per filter (separated by two blank lines, addressed with `index`), columns samples, rms.
data=$(mktemp)
trap 'rm -f "$data"' EXIT
for p in "${prefilters[@]}"; do
  awk -v prefilter="$p" '
    /"filter":/  { gsub(/[",]/, "", $2); filter = $2 }
    /"samples":/ { gsub(/,/, "", $2); samples = $2 }
    /"rms":/     { gsub(/,/, "", $2); rms = $2
                   if (filter != last) { if (last != "") printf "\n\n"; printf "# %s %s\n", prefilter, filter; last = filter }
                   printf "%s %s\n", samples, rms }
    END { printf "\n\n" }' "$out/convergence-$p.json"
done >"$data"

gnuplot <<GNUPLOT
set terminal pngcairo size 1500,520 font "DejaVu Sans,10"
set output "$out/convergence.png"
set logscale xy
set xrange [5000:300000]
set format y "10^{%L}"
set xlabel "samples in [-1, 1]^3"
set ylabel "rms error"
set grid
set key bottom left font ",9"
set yrange [1e-8:1e-2]
set multiplot layout 1,3 title "gauss: rms error of f̃ against sample count (BCC N^3x2, N = 16, 24, 32, 48; CC M^3 at equal count)"
names = "bcc1 bcc2 bcc3 box-linear box-cubic cc1 cc3"
do for [panel=0:2] {
  set title (panel == 0 ? "--prefilter none" : panel == 1 ? "--prefilter quasi" : "--prefilter interp")
  plot for [f=0:6] "$data" index (panel * 7 + f) using 1:2 with linespoints lw 2 pt (f + 4) title word(names, f + 1), \
       [8000:222000] 4e-3 * (x / 8192.0) ** (-2.0 / 3) with lines dt 2 lc "gray" title "h^2", \
       [8000:222000] 2e-4 * (x / 8192.0) ** (-4.0 / 3) with lines dt 3 lc "gray" title "h^4"
}
unset multiplot
GNUPLOT
echo "wrote $out/convergence.png" >&2
