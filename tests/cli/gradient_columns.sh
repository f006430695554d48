#!/usr/bin/env bash
# reconstruct --gradient: ∇f̃ (analytic) is the linear signal's gradient by both methods, and
# agrees between them on Marschner–Lobb; --gradient central is the difference quotient of the
# value column at the shifted points, (f̃(x + S·e) − f̃(x − S·e)) / 2S.
# usage: gradient_columns.sh BCCSPLINE
set -u
cli=$1
fail() { echo "FAIL: $*"; exit 1; }
points="0.1,0.2,0.3 -0.35,0.05,0.42 0.61,-0.27,-0.13"
for method in table exact; do
  # The linear signal is 0.5 + 0.2x − 0.3y + 0.4z.
  out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc3 --method $method --gradient analytic $points) ||
    fail "analytic by $method failed"
  awk 'NF != 7 || ($5 - 0.2)^2 + ($6 + 0.3)^2 + ($7 - 0.4)^2 > 1e-8 { bad = 1 } END { exit bad }' <<<"$out" ||
    fail "the linear signal's gradient by $method:
$out"
done
table=$("$cli" reconstruct --signal ml --resolution 32 --filter box-cubic --method table --gradient analytic $points) ||
  fail "ml by table failed"
exact=$("$cli" reconstruct --signal ml --resolution 32 --filter box-cubic --method exact --gradient analytic $points) ||
  fail "ml by exact failed"
paste -d' ' <(echo "$table") <(echo "$exact") |
  awk '{ d = ($5 - $12)^2 + ($6 - $13)^2 + ($7 - $14)^2; n = $12^2 + $13^2 + $14^2; if (d > 1e-6 * n) bad = 1 }
       END { exit bad }' || fail "box-cubic's ∇f̃ by table and exact differ:
$table
$exact"
# Central differences with S = 0.05 against the values at x ± S·e_d.
s=0.05
out=$("$cli" reconstruct --signal ml --resolution 16 --filter bcc3 --method table --table-size 64 --gradient central --offset $s $points) ||
  fail "central failed"
shifted=$(for p in $points; do
  IFS=, read -r x y z <<<"$p"
  awk -v x="$x" -v y="$y" -v z="$z" -v s=$s 'BEGIN {
    printf "%.9g,%s,%s %.9g,%s,%s %s,%.9g,%s %s,%.9g,%s %s,%s,%.9g %s,%s,%.9g\n",
      x + s, y, z, x - s, y, z, x, y + s, z, x, y - s, z, x, y, z + s, x, y, z - s }'
done)
i=0
while read -r line; do
  i=$((i + 1))
  row=$(sed -n "${i}p" <<<"$out")
  values=$("$cli" reconstruct --signal ml --resolution 16 --filter bcc3 --method table --table-size 64 $line | awk '{ print $4 }' | tr '\n' ' ')
  awk -v s=$s -v row="$row" -v v="$values" 'BEGIN {
    split(row, r, " "); split(v, w, " ");
    for (d = 0; d < 3; ++d) {
      q = (w[2 * d + 1] - w[2 * d + 2]) / (2 * s);
      if ((r[5 + d] - q)^2 > 1e-8) { print "axis " d ": " r[5 + d] " against " q; exit 1 }
    } }' || fail "central differences at point $i:
$row"
done <<<"$shifted"
echo "ok: gradient columns"
