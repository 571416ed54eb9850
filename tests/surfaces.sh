#!/bin/sh
# surfaces.sh: nullray's surfaces against the real POV-Ray 3.7's, rendered here from the same
# files (tests/surfaces/*.pov, each says what it holds): finishes under POV-Ray's lights,
# reflection, glass, filter and transmit, media inside glass, cameras.
#
# POV-Ray renders each scene at 96x72 to linear half-float EXR with 6x6 samples a pixel
# (+AM1 +R6), nullray with --integrator single (POV-Ray's transport: no light bounces off
# its diffuse surfaces) at 256 samples a pixel.
# A case passes when
#   - the image means agree within 1 % (0.02 % on 2026-12-18: both sides are all but exact),
#   - no 8x8-pixel block mean differs by more than 0.01 in any channel (edges inside a block),
#   - 95 % of the pixels agree within 0.03 in every channel and 99 % within 0.07 (the rest
#     are silhouette and checker edges, where 36 point samples and nullray's integral over
#     the pixel differ; at most 0.025 and 0.051).
# Each case's --to-pov export, rendered by POV-Ray, must give POV-Ray's own picture of the
# case (mean within 0.1 %, no 8x8 block off by more than 0.002: the media inside glass are
# sampled, the rest is exact on 2026-12-23).
# Then POV-Ray's light units: the diffuse plane (0.6 in POV-Ray) must be 4 x as bright with
# --lights physical, nullray's one physical convention (irradiance 4 pi C everywhere).
# Needs povray (skips otherwise).
set -u
. "$top_srcdir/tests/povray-env.sh"
have_povray || { echo "SKIP: povray is not installed"; exit 77; }
S="$top_srcdir/tests/surfaces"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-surfaces.XXXXXX") && cd "$tmp" || exit 99
fail=0
printf '%-14s %9s %9s %8s %9s %8s %8s\n' case pov_mean nr_mean rel_diff block_abs p95_abs p99_abs
for f in "$S"/*.pov; do
    name=$(basename "$f" .pov)
    "$povray" +I"$f" +L"$S" +O"$name-pov.exr" +FE +W96 +H72 +A0.0 +AM1 +R6 -D -V > "$name-pov.log" 2>&1 ||
        { echo "FAIL: $name: POV-Ray:"; tail -5 "$name-pov.log"; fail=1; continue; }
    spp=256
    "$NULLRAY" "$f" --integrator single -W 96 -H 72 -s $spp -q -o "$name-nr.exr" ||
        { echo "FAIL: $name: nullray cannot render it"; fail=1; continue; }
    "$NULLRAY" compare "$name-nr.exr" "$name-pov.exr" | awk -v name="$name" '{
        for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
        rel = (v["mean_a"] - v["mean_b"]) / v["mean_b"]
        ok = rel <= 0.01 && rel >= -0.01 && v["max_block_abs"] <= 0.01 && v["p95_abs"] <= 0.03 &&
             v["p99_abs"] <= 0.07
        printf "%-14s %9.5f %9.5f %+7.3f%% %9.4f %8.4f %8.4f%s\n", name, v["mean_b"], v["mean_a"],
               100 * rel, v["max_block_abs"], v["p95_abs"], v["p99_abs"], ok ? "" : "   FAIL"
        exit ok ? 0 : 1
    }' || fail=1
    "$NULLRAY" --to-pov "$f" -W 96 -H 72 -o "$name-export.pov" 2> "$name-export.log" &&
        "$povray" +I"$name-export.pov" +O"$name-export.exr" +FE +W96 +H72 +A0.0 +AM1 +R6 -D -V \
            > "$name-export-pov.log" 2>&1 ||
        { echo "FAIL: $name: the --to-pov export does not render in POV-Ray"; fail=1; continue; }
    "$NULLRAY" compare "$name-export.exr" "$name-pov.exr" | awk -v name="$name" '{
        for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
        rel = (v["mean_a"] - v["mean_b"]) / v["mean_b"]
        if (rel <= 0.001 && rel >= -0.001 && v["max_block_abs"] <= 0.002) exit 0
        printf "FAIL: %s: its --to-pov export renders differently in POV-Ray (mean %+.3f%%, block %.4f)\n",
               name, 100 * rel, v["max_block_abs"]
        exit 1
    }' || fail=1
done
# the diffuse plane with nullray's physical lights: 4 x POV-Ray's 0.6
"$NULLRAY" "$S/diffuse.pov" --lights physical --integrator single -W 96 -H 72 -s 16 -q -o physical.exr &&
    "$NULLRAY" compare physical.exr diffuse-pov.exr | awk '{
        for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
        r = v["mean_a"] / v["mean_b"]
        printf "--lights physical: the diffuse plane is %.4f x POV-Ray'"'"'s (4 expected)\n", r
        exit (r > 3.99 && r < 4.01) ? 0 : 1
    }' || { echo "FAIL: --lights physical"; fail=1; }
[ $fail -eq 0 ] && { cd / && rm -rf "$tmp"; } || echo "the files are kept in $tmp"
exit $fail
