#!/bin/sh
# povray.sh: nullray against the real POV-Ray 3.7, on small media scenes (tests/povray/*.nsc).
#
# Each scene is exported with --to-pov (POV-Ray's converged media sampling: method 2, jitter 0,
# 100 intervals of 8 samples; its default method 3 is biased by 8-16 %), rendered by POV-Ray to
# linear half-float EXR, and by nullray with --integrator single (the transport POV-Ray
# computes) at 64x64. A case passes when the image means agree within its tolerance and the
# per-pixel differences are noise: z_rms (the rms of the difference over nullray's standard
# error, widened by POV-Ray's half-float and quadrature precision) at most 2.5. Tolerances:
# 1 % where both sides are nearly exact (absorption, emission: also checked against the closed
# form), 2 % for single scattering, where POV-Ray's quadrature of 800 points per ray and
# nullray's noise both enter. Prints the summary (case, times, difference, tolerance, and what
# full multiple scattering adds: on the mean, and at most over 8x8-pixel blocks) and exits 77 (skip) when povray is not installed.
# nullray averages each pixel's area, POV-Ray with -A samples its centre; where nullray's answer
# is in closed form (no noise left but the pixel's), that difference at a silhouette is larger
# than the noise, so those cases (marked :aa) have POV-Ray supersample every pixel on a 3x3 grid.
set -u
. "$top_srcdir/tests/povray-env.sh"
have_povray || { echo "$pov_program is not installed: skipped"; exit 77; }
S="$top_srcdir/tests/povray"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-povray.XXXXXX") && cd "$tmp" || exit 99
fail=0
# NR_SEED moves nullray's seeds as it does the C tests' (tests/stats.h); POVRAY_CACHE=DIR keeps
# POV-Ray's images there (they do not depend on the seed), for a sweep over seeds
sweep=${NR_SEED:-0}
cache=${POVRAY_CACHE:-}
now() { date +%s.%N; }
printf '%-20s %7s %7s %9s %5s %6s %9s %8s\n' case pov_s nr_s rel_diff tol z_rms ms_adds ms_max
for spec in absorption:0.01:aa emission:0.01:aa emission_absorption:0.01:aa scatter_point:0.02 \
            scatter_fade:0.02 hg_forward:0.02 hg_backward:0.02 spotlight:0.02 spherical:0.02 \
            gradient_map:0.02 function:0.02 pattern_density:0.01:aa density_map_densities:0.01:aa surface:0.02 extinction_half:0.02 extinction_zero:0.02; do
    name=${spec%%:*} tol=${spec#*:} aa=-A
    case $tol in *:aa) tol=${tol%:aa} aa="+A0.0 +AM1 +R3" ;; esac
    "$NULLRAY" --to-pov "$S/$name.nsc" -W 64 -H 64 -q -o "$name.pov" || { echo "FAIL: $name: --to-pov"; fail=1; continue; }
    t0=$(now)
    if [ -n "$cache" ] && [ -f "$cache/$name-pov.exr" ]; then
        cp "$cache/$name-pov.exr" .
    else
        "$povray" +I"$name.pov" +O"$name-pov.exr" +FE +W64 +H64 $aa -D -V > "$name-pov.log" 2>&1 ||
            { echo "FAIL: $name: POV-Ray:"; tail -5 "$name-pov.log"; fail=1; continue; }
        [ -z "$cache" ] || { mkdir -p "$cache" && cp "$name-pov.exr" "$cache/"; }
    fi
    t1=$(now)
    "$NULLRAY" "$S/$name.nsc" --integrator single -W 64 -H 64 -s 256 --seed $((1 + sweep * 1000003)) -q -o "$name-nr.exr" || { fail=1; continue; }
    t2=$(now)
    "$NULLRAY" "$S/$name.nsc" --integrator mis -W 64 -H 64 -s 64 --seed $((2 + sweep * 1000003)) -q -o "$name-ms.exr" || { fail=1; continue; }
    single=$("$NULLRAY" compare "$name-nr.exr" "$name-pov.exr") || { fail=1; continue; }
    multi=$("$NULLRAY" compare "$name-ms.exr" "$name-pov.exr") || { fail=1; continue; }
    echo "$single" "$t0 $t1 $t2" | awk -v name="$name" -v tol="$tol" -v multi="$multi" '{
        for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
        t0 = $(NF - 2); t1 = $(NF - 1); t2 = $NF
        rel = (v["mean_a"] - v["mean_b"]) / v["mean_b"]
        n = split(multi, m, " "); for (i = 1; i <= n; i++) if (split(m[i], kv, "=") == 2) w[kv[1]] = kv[2]
        ms = (w["mean_a"] - w["mean_b"]) / w["mean_b"]; msmax = w["max_block_rel"]
        ok = (rel <= tol && rel >= -tol && v["z_rms"] <= 2.5)
        printf "%-20s %7.2f %7.2f %+8.2f%% %4.0f%% %6.2f %+8.1f%% %7.1f%%%s\n", name, t1 - t0, t2 - t1, 100 * rel, 100 * tol, v["z_rms"], 100 * ms, 100 * msmax, ok ? "" : "   FAIL"
        exit ok ? 0 : 1
    }' || fail=1
done
# the closed form of the absorption case: a 1 degree camera sees the slab of depth 2 head on
want=$(awk 'BEGIN { printf "%.6f", (exp(-0.4) + exp(-1) + exp(-2)) / 3 }')
got=$("$NULLRAY" compare absorption-pov.exr absorption-pov.exr | sed 's/.*mean_a=\([^ ]*\).*/\1/')
awk -v g="$got" -v w="$want" 'BEGIN { r = (g - w) / w; printf "absorption closed form %.5f, POV-Ray %.5f (%+.2f%%)\n", w, g, 100 * r; exit (r < 0.01 && r > -0.01) ? 0 : 1 }' || fail=1
# every shipped scene's export is accepted by POV-Ray (a tiny render: parsing is the point)
for f in "$top_srcdir"/scenes/*.nsc; do
    name=$(basename "$f" .nsc)
    [ -z "$(missing_pov_includes "$f")" ] || { echo "SKIP: $name needs povray-includes"; continue; }
    (cd "$top_srcdir/scenes" && "$NULLRAY" --to-pov "$name.nsc" -W 8 -H 6 -q) > "scene-$name.pov" 2> /dev/null
    sed -i 's/intervals [0-9]* samples [0-9]*, [0-9]*/intervals 1 samples 1, 1/' "scene-$name.pov"
    if "$povray" +I"scene-$name.pov" +O"scene-$name.png" +W8 +H6 -A -D -V > "scene-$name.log" 2>&1; then
        echo "ok: POV-Ray accepts the export of $name"
    else
        echo "FAIL: POV-Ray rejects the export of $name:"; grep -i error "scene-$name.log" | head -3; fail=1
    fi
done
[ $fail -eq 0 ] && { cd / && rm -rf "$tmp"; } || echo "the files are kept in $tmp"
exit $fail
