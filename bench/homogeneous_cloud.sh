#!/bin/sh
# homogeneous_cloud.sh: speed against error on the render-core benchmark scene.
#
# Renders a long reference once, then equal-time renders at 1, 2 and 4.5 seconds, and prints
# for each: passes, paths/s, relative RMSE (RMSE / mean of the reference), and the efficiency
# figure relRMSE^2 x time (lower is better). The peer it is measured against: pbrt-v4's
# volumetric path integrator, 0.8M paths/s and relative RMSE 0.16 after 4.5 s on this scene
# and machine kind, i.e. 0.16^2 x 4.5 = 0.115. That figure is quoted, not measured here: it is
# the one issue 3 (the render core) gave, measured by its author on this 2-core machine kind;
# pbrt-v4 is not installed (Debian does not package it), and this script compares no pbrt-v4
# image: vs_pbrt is 0.115 over nullray's own figure. Whether nullray's images are right is
# checked elsewhere: single scattering against the real POV-Ray (tests/povray.sh), multiple
# scattering against closed forms, white furnaces and the estimators' agreement
# (tests/test_render.c, tests/hard/test_hard.c).
#
#   bench/homogeneous_cloud.sh [NULLRAY] [REFERENCE_SPP]     (default ./nullray, 8192)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nullray=${1:-./nullray}
ref_spp=${2:-8192}
out=${BENCH_OUT:-bench-out}
mkdir -p "$out"
scene="$here/homogeneous_cloud.nsc"
common="-W 128 -H 128 --threads 2 -q"
if [ ! -f "$out/cloud-ref-$ref_spp.exr" ]; then
    echo "reference: $ref_spp spp (once; kept in $out/)"
    $nullray "$scene" $common -s "$ref_spp" --seed 999 -o "$out/cloud-ref-$ref_spp.exr" --stats
fi
# The reference is itself noisy: with the same estimator its squared error is the test's times
# spp_test/spp_ref, so the error of the test alone is measured^2 / (1 + spp_test/spp_ref).
echo "vs_pbrt: pbrt-v4's relRMSE^2 x time on this scene, 0.115 as quoted by issue 3 (not measured"
echo "here, no pbrt-v4 image compared), over nullray's"
printf '%8s %7s %12s %10s %12s %10s\n' time_s spp paths_per_s rel_rmse rel_rmse2_t vs_pbrt
for t in 1 2 4.5; do
    stats=$($nullray "$scene" $common -s 1000000 --time "$t" --seed 7 -o "$out/cloud-$t.exr" --stats)
    cmp=$($nullray compare "$out/cloud-$t.exr" "$out/cloud-ref-$ref_spp.exr")
    echo "$stats $cmp" | awk -v ref="$ref_spp" '{
        for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
        rel = v["rmse"] / v["mean_b"]
        rel = sqrt(rel * rel / (1 + v["spp"] / ref))
        eff = rel * rel * v["time_s"]
        printf "%8.2f %7d %12.0f %10.4f %12.4f %9.1fx\n", v["time_s"], v["spp"], v["samples_per_s"], rel, eff, 0.1152 / eff
    }'
done
