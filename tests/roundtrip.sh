#!/bin/sh
# roundtrip.sh: --to-pov round trip through POV-Ray, and nullray's silhouettes against POV-Ray's,
# for each scene of tests/roundtrip (objects.pov: every object kind; the others each one of
# POV-Ray's cameras: orthographic, fisheye, ultra_wide_angle, panoramic, spherical and the four
# cylinders), flat white emission on black, no light, so the picture is geometry alone.
#   - POV-Ray renders the scene and nullray's --to-pov export of it (192x128, no anti-aliasing):
#     the two pictures must agree but for at most 0.2 % of the pixels (numbers written with 17
#     digits; what differs is rounding on silhouette edges).
#   - nullray renders the scene (16 spp): thresholded at half, its picture must agree with
#     POV-Ray's but for at most 1 % of the pixels (nullray averages each pixel's area, POV-Ray
#     takes one ray through its centre: edge pixels differ; a missing or misplaced object
#     would cost a percent or more by itself; 0.3 % differ on 2026-12-18).
# Needs povray (skips otherwise).
set -u
. "$top_srcdir/tests/povray-env.sh"
have_povray || { echo "SKIP: povray is not installed"; exit 77; }
D="$top_srcdir/tests/roundtrip"
missing=$(for f in "$D"/*.pov; do missing_pov_includes "$f"; done)
[ -z "$missing" ] || { echo "SKIP: needs POV-Ray's $(echo $missing)"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-roundtrip.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
W=192 H=128
total=$((W * H))
fail=0
# the PPMs' pixel bytes after their headers (P6, POV-Ray's # comment lines, size, 255)
body() { n=$(sed -n '/^255$/{=;q}' "$1"); tail -c +$(($(head -n "$n" "$1" | wc -c) + 1)) "$1"; }
for scene in "$D"/*.pov; do
    name=$(basename "$scene" .pov)
    cp "$scene" "$tmp/scene.pov" || exit 99
    (cd "$tmp" && "$NULLRAY" --to-pov scene.pov -W $W -H $H -o export.pov) > "$tmp/export.log" 2>&1 ||
        { echo "FAIL: $name: --to-pov failed:"; cat "$tmp/export.log"; fail=1; continue; }
    for f in scene export; do
        (cd "$tmp" && "$povray" +I$f.pov +O$f.ppm +FP +W$W +H$H -A -D -V -GA > $f.log 2>&1) ||
            { echo "FAIL: $name: POV-Ray cannot render $f.pov:"; tail -5 "$tmp/$f.log"; exit 1; }
    done
    body "$tmp/scene.ppm" > "$tmp/a.raw" && body "$tmp/export.ppm" > "$tmp/b.raw"
    diff_px=$(cmp -l "$tmp/a.raw" "$tmp/b.raw" 2>/dev/null | awk '{ print int(($1 - 1) / 3) }' | uniq | wc -l)
    if [ "$diff_px" -gt $((total / 500)) ]; then
        echo "FAIL: $name: POV-Ray's pictures of the scene and of its export differ in $diff_px of $total pixels"
        fail=1
    else
        echo "ok: $name: POV-Ray renders the export as the scene ($diff_px of $total pixels differ)"
    fi
    (cd "$tmp" && "$NULLRAY" scene.pov -W $W -H $H -s 16 -q -o nullray.pfm) > "$tmp/nr.log" 2>&1 ||
        { echo "FAIL: $name: nullray cannot render the scene:"; tail -5 "$tmp/nr.log"; fail=1; continue; }
    # the PFM's floats (rows from the bottom) against the PPM's bytes (rows from the top)
    tail -c +$(($(head -3 "$tmp/nullray.pfm" | wc -c) + 1)) "$tmp/nullray.pfm" |
        od -A n -v -t f4 | tr -s ' ' '\n' | grep . > "$tmp/nr.txt"
    od -A n -v -t u1 "$tmp/a.raw" | tr -s ' ' '\n' | grep . > "$tmp/pov.txt"
    mismatch=$(awk -v W=$W -v H=$H 'NR == FNR { nr[NR - 1] = $1; next }
        { pov[FNR - 1] = $1 }
        END {
            bad = 0
            for (y = 0; y < H; y++) for (x = 0; x < W; x++) {
                a = pov[(y * W + x) * 3] > 127; b = nr[((H - 1 - y) * W + x) * 3] > 0.5
                if (a != b) bad++
            }
            print bad
        }' "$tmp/nr.txt" "$tmp/pov.txt")
    if [ "$mismatch" -gt $((total / 100)) ]; then
        echo "FAIL: $name: nullray's silhouettes differ from POV-Ray's in $mismatch of $total pixels"
        fail=1
    else
        echo "ok: $name: nullray's silhouettes match POV-Ray's but for $mismatch of $total pixels (edges)"
    fi
done
exit $fail
