#!/usr/bin/env bash
# Frequency responses of the filters (docs/frequency-response.md):
#   OUT/frequency-response.png        |H| along [100], [110], [111] out to three times the pass
#                                     band's edge, for bcc1, bcc3, box-linear, box-cubic, cc1, cc3
#                                     (linear scale above, logarithmic below; the edge marked)
#   OUT/frequency-response-plane.png  |H| on the plane ω_z = 0 for bcc1, bcc3, box-cubic, the
#                                     pass band outlined
#   OUT/frequency-response.json       `bccspline spectrum --table --json` (S, P and the ML rms),
#                                     unless --no-table
# All of it from `bccspline spectrum` (--profile, --plane, --table) and gnuplot.
#
# usage: scripts/frequency_response.sh [--no-table] [BUILD_DIR [OUT_DIR]]
#   BUILD_DIR defaults to build, OUT_DIR to docs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
table=1
if [ "${1:-}" = "--no-table" ]; then table=0; shift; fi
build=${1:-$root/build}
out=${2:-$root/docs}
cli=$build/host/bccspline
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

filters=(bcc1 bcc3 box-linear box-cubic cc1 cc3)
directions=(100 110 111)
for f in "${filters[@]}"; do
  for d in "${directions[@]}"; do
    "$cli" spectrum --filter "$f" --profile "$d" --extent 3 --samples 1201 >"$work/$f-$d.dat"
  done
done
planes=(bcc1 bcc3 box-cubic)
for f in "${planes[@]}"; do
  "$cli" spectrum --filter "$f" --plane --extent 3 --samples 361 >"$work/$f-plane.dat"
done
if [ "$table" -eq 1 ]; then
  echo "measuring the table (about 20 s)" >&2
  "$cli" spectrum --table --json --quiet >"$out/frequency-response.json"
fi

gnuplot <<GNUPLOT
set terminal pngcairo size 1500,900 font "DejaVu Sans,10"
set output "$out/frequency-response.png"
set multiplot layout 2,3 title "|H(ω)| = |d·φ̂(ω)| along three directions, |ω| in units of the pass band's edge (BCC: rhombic dodecahedron, CC: cube)"
set grid
set xrange [0:3]
set xtics 0.5
set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 1.5 lc "black" back
filters = "bcc1 bcc3 box-linear box-cubic cc1 cc3"
colours = "#1f5fbf #1f5fbf #c0392b #c0392b #2e8b3a #2e8b3a"
do for [row=0:1] {
  do for [d=1:3] {
    dir = word("100 110 111", d)
    set title sprintf("[%s]   %s", dir, (d == 1 ? "edge 2π (BCC), π (CC)" : d == 2 ? "edge √2·π (BCC and CC)" : "edge √3·π (BCC and CC)"))
    set xlabel "|ω| / edge"
    if (row == 0) { unset logscale y; set yrange [0:1.05]; set ylabel "|H|"; set format y "%.1f"; set key top right font ",9" }
    if (row == 1) { set logscale y; set yrange [1e-6:1.5]; set ylabel "|H| (log)"; set format y "10^{%L}"; set key bottom left font ",9" }
    plot for [f=1:6] sprintf("$work/%s-%s.dat", word(filters, f), dir) using 1:(abs(\$3)) with lines lw 2 \
         lc rgb word(colours, f) dt 1 + (f + 1) % 2 title word(filters, f)
  }
}
unset multiplot

set terminal pngcairo size 1500,520 font "DejaVu Sans,10"
set output "$out/frequency-response-plane.png"
unset arrow 1
unset grid
set multiplot layout 1,3 title "|H| on ω_z = 0 (log scale), ω in units of the [100] edge 2π; white: the pass band's section |ω_x| + |ω_y| ≤ 2π"
unset logscale y
set size ratio -1
set xrange [-3:3]
set yrange [-3:3]
set xtics 1
set ytics 1
set format y "%g"
set logscale cb
set cbrange [1e-6:1]
set format cb "10^{%L}"
set palette defined (0 "#000004", 1 "#3b0f70", 2 "#8c2981", 3 "#de4968", 4 "#fe9f6d", 5 "#fcfdbf")
set xlabel "ω_x / 2π"
set ylabel "ω_y / 2π"
set object 1 polygon from 1,0 to 0,1 to -1,0 to 0,-1 to 1,0 front fillstyle empty border lc rgb "white" lw 2
names = "bcc1 bcc3 box-cubic"
do for [f=1:3] {
  set title word(names, f)
  plot sprintf("$work/%s-plane.dat", word(names, f)) using 1:2:(abs(\$3) < 1e-6 ? 1e-6 : abs(\$3)) with image notitle
}
unset multiplot
GNUPLOT
echo "wrote $out/frequency-response.png, $out/frequency-response-plane.png" >&2
