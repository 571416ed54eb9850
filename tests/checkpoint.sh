#!/bin/sh
# checkpoint.sh: --checkpoint and --resume on real renders of scenes/cloud.nsc (96 x 72).
# A resumed render must write the very bytes of the uninterrupted render with the same seed
# and settings (ref.exr: 40 samples per pixel, --checkpoint so that it carries its sums too):
#   - a render of 13 samples resumed to 40, on another thread count;
#   - a render stopped by SIGINT after some passes (its image carries the sums), resumed;
#   - a periodic checkpoint copied while the render runs, the render then killed (SIGKILL,
#     as a crash or a lost machine), the copy resumed;
# and a checkpoint of other settings or another scene (an edited scene file, or an edited mesh
# file it imports), or a plain image, is refused with exit status 2, naming what differs, and
# no output written.
set -u
fail=0
S="$top_srcdir/scenes/cloud.nsc"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-checkpoint.XXXXXX") && cd "$tmp" || exit 99
R="-W 96 -H 72 --threads 1"

# wait_for FILE [TEXT]: up to 20 s for FILE to exist (and hold TEXT)
wait_for() {
    i=0
    while [ $i -lt 200 ]; do
        if [ -f "$1" ] && { [ $# -lt 2 ] || grep -q "$2" "$1"; }; then return 0; fi
        sleep 0.05
        i=$((i + 1))
    done
    return 1
}

# same NAME FILE: FILE must equal ref.exr byte for byte
same() {
    if cmp -s ref.exr "$2"; then
        echo "ok: $1: the same bytes as the uninterrupted render"
    else
        echo "FAIL: $1: $2 differs from ref.exr"; "$NULLRAY" compare "$2" ref.exr; fail=1
    fi
}

# resumed_from LOG: the samples per pixel the resume started from
resumed_from() { sed -n "s/.*from \([0-9]*\) samples per pixel.*/\1/p" "$1"; }

"$NULLRAY" -q $R -s 40 --checkpoint 3600 "$S" -o ref.exr || { echo "FAIL: reference"; exit 1; }

# 1. split by --spp
"$NULLRAY" -q $R -s 13 --checkpoint 3600 "$S" -o part.exr &&
    "$NULLRAY" -W 96 -H 72 --threads 2 -s 40 --resume part.exr "$S" -o resumed.exr 2> r1.log
[ "$(resumed_from r1.log)" = 13 ] || { echo "FAIL: resume did not say it starts at 13:"; cat r1.log; fail=1; }
same "13 samples resumed to 40 (2 threads)" resumed.exr

# 2. SIGINT after a few passes: the interrupted image carries the sums
"$NULLRAY" $R -s 40 "$S" -o int.exr --report-every 0.05 > int.out 2> int.log &
pid=$!
wait_for int.out "spp=" || { echo "FAIL: the render never reported a pass"; fail=1; }
kill -INT $pid
wait $pid
st=$?
"$NULLRAY" $R -s 40 --resume int.exr "$S" 2> r2.log
done_at=$(resumed_from r2.log)
if [ $st -ne 130 ] || [ -z "$done_at" ] || [ "$done_at" -ge 40 ]; then
    echo "FAIL: SIGINT: status $st (expected 130), resumed from '$done_at' (expected under 40)"
    cat int.log r2.log; fail=1
fi
same "interrupted at $done_at spp, resumed in place" int.exr

# 3. a periodic checkpoint, copied while the render runs; the render then killed
"$NULLRAY" -q $R -s 100000 --checkpoint 0.2 "$S" -o run.exr &
pid=$!
wait_for run.exr && sleep 0.1 && cp run.exr snap.exr
kill -KILL $pid
wait $pid 2> /dev/null
"$NULLRAY" $R -s 40 --resume snap.exr "$S" -o snap40.exr 2> r3.log
at=$(resumed_from r3.log)
if [ -z "$at" ] || [ "$at" -ge 40 ]; then
    echo "FAIL: the periodic checkpoint held '$at' samples per pixel (expected under 40)"
    cat r3.log; fail=1
else
    same "a checkpoint at $at spp, after a SIGKILL, resumed" snap40.exr
fi

# 4. refusals
refused() { # NAME TEXT ARGS...: exit 2, TEXT on stderr, no output (out.exr, or x.png) written
    name=$1 text=$2
    shift 2
    rm -f out.exr x.png
    "$NULLRAY" -q -o out.exr "$@" 2> refused.log
    st=$?
    if [ $st -ne 2 ] || ! grep -q "$text" refused.log || [ -e out.exr ] || [ -e x.png ]; then
        echo "FAIL: $name: status $st (expected 2), and:"; cat refused.log; fail=1
    else
        echo "ok: $name refused: $(cat refused.log)"
    fi
}
refused "another seed" "rendered with seed 0, and this render has seed 7" \
    $R -s 40 --seed 7 --resume part.exr "$S"
refused "another size" "rendered with size 96x72, and this render has size 64x72" \
    -W 64 -H 72 -s 40 --resume part.exr "$S"
refused "another integrator" "integrator mis, and this render has integrator nee" \
    $R -s 40 --integrator nee --resume part.exr "$S"
refused "guiding off" "guiding on, and this render has guiding off" \
    $R -s 40 --guiding off --resume part.exr "$S"
refused "adaptive off" "adaptive on, and this render has adaptive off" \
    $R -s 40 --adaptive off --resume part.exr "$S"
sed 's/^camera/\/\/ an edit\ncamera/' "$S" > edited.nsc
cp "$top_srcdir/scenes/common.inc" . 2> /dev/null
refused "an edited scene" "a render of another scene" $R -s 40 --resume part.exr edited.nsc
# a file the scene hands to a library (here OpenMesh) counts as the scene too
printf 'v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n' > tri.obj
printf 'camera { location <0, 0, -4> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\nmesh { import "tri.obj" pigment { rgb 1 } }\n' > mesh.pov
"$NULLRAY" -q -W 16 -H 12 -s 2 --checkpoint 3600 mesh.pov -o mesh.exr
"$NULLRAY" -q -W 16 -H 12 -s 4 --resume mesh.exr mesh.pov -o mesh4.exr ||
    { echo "FAIL: the mesh scene's checkpoint was not resumed"; fail=1; }
sed 's/^v 0 1 0/v 0 1.5 0/' tri.obj > moved.obj && mv moved.obj tri.obj
refused "an edited mesh file" "a render of another scene" -W 16 -H 12 -s 4 --resume mesh.exr mesh.pov
"$NULLRAY" -q $R -s 4 "$S" -o plain.exr
refused "a plain image" "is not a checkpoint" $R -s 40 --resume plain.exr "$S"
refused "a PNG checkpoint" "needs an .exr output" $R -s 4 --checkpoint 1 "$S" -o x.png
exit $fail
