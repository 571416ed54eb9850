#!/bin/sh
# vdb.sh: OpenVDB densities (nullray's `density_file vdb`), made by `nullray bake-vdb` from a
# procedural density (tests/vdb/cloud.pov) and read back:
#   - the baked grid (voxels of 0.02 over the box of side 2) against the function itself,
#     256 samples a pixel, different seeds: image means within 1 %, per-pixel differences
#     consistent with both images' variance layers (z_rms at most 1.5; +0.12 % and 1.07 on
#     2026-12-23: trilinear voxels of a smooth function are within noise);
#   - the grid is sparse: its memory is less than half of a dense float copy of its box;
#   - a grid name the file does not have, a truncated file and a file that is not a VDB are
#     refused with exit status 2 and say why; bake-vdb refuses a scene without a medium;
#   - the bunny's fog volume: a constant medium in the glmark2 bunny baked (the mesh's inside
#     voxelised), read back in a box, against the medium in the mesh itself: means within
#     2 % (voxels of 0.02 against a bunny 2 wide: its surface is blurred by half a voxel;
#     skipped without glmark2-data).
set -u
. "$top_srcdir/tests/agree.sh"
fail=0
V="$top_srcdir/tests/vdb"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-vdb.XXXXXX") && cd "$tmp" || exit 99

"$NULLRAY" bake-vdb "$V/cloud.pov" cloud.vdb --voxel 0.02 2> bake.log ||
    { echo "FAIL: bake-vdb:"; cat bake.log; exit 1; }
[ -f cloud.vdb.partial ] && { echo "FAIL: bake-vdb left its partial file"; fail=1; }
for c in 0 1; do
    "$NULLRAY" "$V/cloud.pov" -L . --clock $c -W 96 -H 72 -s 256 --seed $((c + 1)) -q -o cloud$c.exr ||
        { echo "FAIL: cloud.pov (clock $c) does not render"; fail=1; }
done
agree "baked VDB against the function" cloud1.exr cloud0.exr 0.01 1.5 || fail=1
"$NULLRAY" --dump-scene "$V/cloud.pov" -L . --clock 1 | awk '/vdb grid/ {
    for (i = 1; i <= NF; i++) if ($i == "bytes") bytes = $(i + 1)
    dense = 100 * 100 * 100 * 4
    ok = bytes > 0 && bytes < dense / 2
    printf "VDB memory: %d bytes, a dense float grid %d%s\n", bytes, dense, ok ? "" : "   FAIL"
    found = 1; exit ok ? 0 : 1 }
    END { if (!found) { print "FAIL: no vdb grid in the dump"; exit 1 } }' || fail=1

# tiles: a constant cube, its inner 8^3 blocks pruned by OpenVDB into tiles, its surface in
# leaf bricks: both kinds in the directory, and the same picture as the function (within 1 %)
"$NULLRAY" bake-vdb "$V/tiles.pov" tiles.vdb --voxel 0.01 2> bake.log ||
    { echo "FAIL: bake-vdb tiles:"; cat bake.log; fail=1; }
"$NULLRAY" --dump-scene "$V/tiles.pov" -L . --clock 1 | awk '/vdb grid/ {
    for (i = 1; i <= NF; i++) { if ($i == "bricks") b = $(i + 1); if ($i == "constants") c = $(i + 1) }
    ok = b > 0 && c >= 2
    printf "tiles: %d leaf bricks, %d constants (background and tiles)%s\n", b, c, ok ? "" : "   FAIL"
    exit ok ? 0 : 1 }' || fail=1
for c in 0 1; do
    "$NULLRAY" "$V/tiles.pov" -L . --clock $c -W 64 -H 64 -s 64 -q -o tiles$c.exr ||
        { echo "FAIL: tiles.pov (clock $c) does not render"; fail=1; }
done
agree "tiles against the function" tiles1.exr tiles0.exr 0.01 || fail=1

# refused inputs: exit 2 and the reason
refused() { # name, density text, expected part of the message
    printf 'box { -1, 1 hollow interior { media { scattering { 1, 1 } density { %s } } } }\n' "$2" > bad.pov
    "$NULLRAY" --check bad.pov > out.log 2>&1
    st=$?
    if [ $st -ne 2 ] || ! grep -q "$3" out.log; then
        echo "FAIL: $1: exit $st, expected 2 and '$3':"; cat out.log; fail=1
    else
        echo "ok: $1 refused"
    fi
}
refused "a grid the file does not have" 'density_file vdb "cloud.vdb" grid "smoke"' \
    "it has no grid named 'smoke' (its grids: density)"
head -c 3000 cloud.vdb > cut.vdb
refused "a truncated VDB" 'density_file vdb "cut.vdb"' "OpenVDB cannot read it"
echo "not a vdb" > text.vdb
refused "a file that is not a VDB" 'density_file vdb "text.vdb"' "not a VDB file"
refused "a missing VDB" 'density_file vdb "none.vdb"' "cannot find the VDB file 'none.vdb'"
echo 'sphere { 0, 1 pigment { rgb 1 } }' > plain.pov
"$NULLRAY" bake-vdb plain.pov plain.vdb 2> plain.log
st=$?
if [ $st -ne 2 ] || [ -f plain.vdb ] || ! grep -q "no medium" plain.log; then
    echo "FAIL: bake-vdb of a scene without media: exit $st"; cat plain.log; fail=1
fi
bunny=/usr/share/glmark2/models/bunny.obj
if [ -f "$bunny" ]; then
    for c in 0 1; do
        cat > bunny$c.pov <<EOB
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0.3, -4> look_at 0 angle 40 }
light_source { <-3, 5, -4> rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
#declare Med = interior { media { scattering { 1, 1.5 } absorption 0.5
  $([ $c = 1 ] && echo 'density { density_file vdb "bunny-fog.vdb" }') } }
$([ $c = 0 ] && echo "mesh { import \"$bunny\" inside_vector z" || echo 'box { <-1.05, -1.05, -0.85>, <1.05, 1.05, 0.85>')
  pigment { rgbt 1 } hollow interior { Med } }
EOB
    done
    "$NULLRAY" bake-vdb bunny0.pov bunny-fog.vdb --voxel 0.02 2> bake.log ||
        { echo "FAIL: bake-vdb of the bunny:"; cat bake.log; fail=1; }
    for c in 0 1; do
        "$NULLRAY" bunny$c.pov -W 80 -H 60 -s 64 --seed $((c + 3)) -q -o bunny$c.exr ||
            { echo "FAIL: bunny$c.pov does not render"; fail=1; }
    done
    agree "the bunny's fog volume against the mesh medium" bunny1.exr bunny0.exr 0.02 || fail=1
else
    echo "skip: the bunny's fog volume ($bunny: glmark2-data is not installed)"
fi
exit $fail
