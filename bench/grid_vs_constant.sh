#!/bin/sh
# grid_vs_constant.sh: what the majorant grid buys on the shipped noise cloud
# (scenes/noise_cloud.nsc, 320x240, 16 spp, 2 threads): density lookups per path, the
# null-collision ratio and the time, with the grid and with one constant majorant.
#
#   bench/grid_vs_constant.sh [NULLRAY]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
nullray=${1:-./nullray}
nullray="$(cd "$(dirname "$nullray")" && pwd)/$(basename "$nullray")"
out=${BENCH_OUT:-bench-out}
mkdir -p "$out"
out=$(cd "$out" && pwd)
printf '%9s %8s %16s %11s\n' majorant time_s lookups_per_path null_ratio
for m in grid constant; do
    (cd "$here/scenes" && $nullray noise_cloud.nsc -s 16 --threads 2 -q --seed 3 --majorant $m \
        -o "$out/noise-$m.exr" --stats) | awk -v m="$m" '{
        for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
        printf "%9s %8.2f %16.3f %11.4f\n", m, v["time_s"], v["lookups_per_path"], v["null_ratio"]
    }'
done
