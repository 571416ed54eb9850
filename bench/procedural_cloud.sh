#!/bin/sh
# procedural_cloud.sh: speed against error on the heterogeneous benchmark (a procedural
# density evaluated by nullray itself), with the majorant grid and with one constant
# majorant. Prints passes, paths/s, density lookups per path, relative RMSE against a long
# reference (corrected for the reference's own noise) and relRMSE^2 x time.
# The peer: pbrt-v4 rendering the same density from a voxel grid, 0.79M paths/s with
# relative RMSE 2.7/sqrt(spp) at 128x128, i.e. relRMSE^2 x time = 2.7^2 x 16384 / 0.79e6
# = 0.151. Quoted from issue 4 (heterogeneous media), whose author measured it on this machine
# kind; not measured here (pbrt-v4 is not installed) and no pbrt-v4 image is compared: see
# bench/homogeneous_cloud.sh for where the images are checked.
#
#   bench/procedural_cloud.sh [NULLRAY] [REFERENCE_SPP]     (default ./nullray, 4096)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nullray=${1:-./nullray}
ref_spp=${2:-4096}
out=${BENCH_OUT:-bench-out}
mkdir -p "$out"
scene="$here/procedural_cloud.nsc"
common="-W 128 -H 128 --threads 2 -q"
if [ ! -f "$out/proc-ref-$ref_spp.exr" ]; then
    echo "reference: $ref_spp spp (once; kept in $out/)"
    $nullray "$scene" $common -s "$ref_spp" --seed 999 -o "$out/proc-ref-$ref_spp.exr" --stats
fi
printf '%9s %8s %7s %12s %9s %10s %12s %9s\n' majorant time_s spp paths_per_s lookups rel_rmse rel_rmse2_t vs_pbrt
for m in grid constant; do
    for t in 2 4.5; do
        stats=$($nullray "$scene" $common -s 1000000 --time "$t" --seed 7 --majorant $m -o "$out/proc-$m-$t.exr" --stats)
        cmp=$($nullray compare "$out/proc-$m-$t.exr" "$out/proc-ref-$ref_spp.exr")
        echo "$stats $cmp" | awk -v ref="$ref_spp" -v m="$m" '{
            for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
            rel = v["rmse"] / v["mean_b"]
            rel = sqrt(rel * rel / (1 + v["spp"] / ref))
            eff = rel * rel * v["time_s"]
            printf "%9s %8.2f %7d %12.0f %9.2f %10.4f %12.4f %8.1fx\n", m, v["time_s"], v["spp"], v["samples_per_s"], v["lookups_per_path"], rel, eff, 0.151 / eff
        }'
    done
done
