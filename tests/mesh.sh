#!/bin/sh
# mesh.sh: triangle meshes in whole renders (tests/mesh/*.pov), nullray against itself and a
# closed form:
#   - a smooth mesh2 sphere against the analytic sphere, same lights and texture, rendered
#     with --integrator single at 64 samples a pixel: the image means agree within 0.5 % and
#     no 8x8 block differs by more than 0.005 (0.02 % and 0.0009 on 2026-12-23; the mesh is
#     a polyhedron, its silhouette within 1/2000 of the sphere's);
#   - a scattering medium in a closed mesh2 cube against the same medium in a box, 256
#     samples a pixel, different seeds: means within 1 %, per-pixel differences consistent
#     with both images' variance layers (z_rms at most 1.5; 0.12 % and 1.13 on 2026-12-23);
#   - an absorbing medium in a mesh cube seen face on: every pixel exp(-0.7) = 0.496585
#     within 0.1 % (no scattering: no noise);
#   - the Stanford bunny from glmark2-data through OpenMesh: 69666 triangles, closed, its
#     inside a medium that renders (skipped where glmark2-data is not installed).
set -u
. "$top_srcdir/tests/agree.sh"
fail=0
M="$top_srcdir/tests/mesh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-mesh.XXXXXX") && cd "$tmp" || exit 99

for c in 0 1; do
    "$NULLRAY" "$M/sphere.pov" --clock $c --integrator single -W 96 -H 72 -s 64 -q -o sphere$c.exr ||
        { echo "FAIL: sphere.pov (clock $c) does not render"; fail=1; }
    "$NULLRAY" "$M/box_medium.pov" --clock $c -W 96 -H 72 -s 256 --seed $((c + 1)) -q -o box$c.exr ||
        { echo "FAIL: box_medium.pov (clock $c) does not render"; fail=1; }
done
"$NULLRAY" compare sphere1.exr sphere0.exr | awk '{
    for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
    rel = (v["mean_a"] - v["mean_b"]) / v["mean_b"]
    ok = rel <= 0.005 && rel >= -0.005 && v["max_block_abs"] <= 0.005
    printf "sphere: mesh mean %.5f, analytic %.5f (%+.3f%%), block %.5f%s\n", v["mean_a"],
           v["mean_b"], 100 * rel, v["max_block_abs"], ok ? "" : "   FAIL"
    exit ok ? 0 : 1 }' || fail=1
agree "box medium: mesh cube against box" box1.exr box0.exr 0.01 1.5 || fail=1
"$NULLRAY" "$M/absorb.pov" -W 32 -H 32 -s 4 -q -o absorb.exr &&
    "$NULLRAY" compare absorb.exr absorb.exr | awk '{
        for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
        want = exp(-0.7); rel = (v["mean_a"] - want) / want
        ok = rel <= 0.001 && rel >= -0.001
        printf "absorbing mesh cube: mean %.6f, exp(-0.7) %.6f (%+.4f%%)%s\n", v["mean_a"], want,
               100 * rel, ok ? "" : "   FAIL"
        exit ok ? 0 : 1 }' || fail=1

bunny=/usr/share/glmark2/models/bunny.obj
if [ -f "$bunny" ]; then
    cat > bunny.pov <<EOB
#version 3.7;
camera { location <0, 0.3, -4> look_at 0 angle 40 }
light_source { <-3, 5, -4> rgb 1 }
mesh { import "$bunny" inside_vector <0, 0, 1>
  pigment { rgbt 1 } hollow interior { media { scattering { 1, 2 } absorption 0.5 } } }
EOB
    "$NULLRAY" --dump-scene bunny.pov > bunny.dump 2>&1 &&
        grep -q "69666 triangles .* edges open 0 non-manifold 0" bunny.dump ||
        { echo "FAIL: the bunny does not load as 69666 closed triangles:"; head -5 bunny.dump; fail=1; }
    stats=$("$NULLRAY" bunny.pov -W 32 -H 24 -s 4 -q --stats -o bunny.exr) ||
        { echo "FAIL: the bunny medium does not render"; fail=1; }
    case "$stats" in
    *"majorant_violations=0 nan_discarded=0 zero_pdf="*) echo "bunny: loads closed and renders" ;;
    *) echo "FAIL: bunny: $stats"; fail=1 ;;
    esac
else
    echo "skip: the bunny ($bunny: glmark2-data is not installed)"
fi
exit $fail
