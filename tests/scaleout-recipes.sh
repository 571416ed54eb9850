#!/bin/sh
# scaleout-recipes.sh: the recipes of doc/scale-out.md run as written, on this machine.
# Each "# recipe: NAME" block of the document is cut out and run by sh with small settings
# (NODES=: is GNU parallel's local machine, `nullray` on the PATH is the one built here):
#   - parallel: four sample-range pieces run by parallel and merged are the bytes of one
#     render of all the samples;
#   - parallel-frames: three frames, named as POV-Ray names them, each the bytes of that
#     frame rendered alone;
#   - target-error: the loop of merges reaches its target, and its image is the bytes of one
#     render of as many samples;
# and doc/render-piece.sh, the Slurm and Kubernetes array task, run as four array tasks (by
# SLURM_ARRAY_TASK_ID) and merged, and as three frame tasks (by JOB_COMPLETION_INDEX).
# The parallel recipes are skipped (and said so) when GNU parallel is not installed.
set -u
fail=0
doc="$top_srcdir/doc/scale-out.md"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-recipes.XXXXXX") && cd "$tmp" || exit 99
mkdir bin && ln -s "$NULLRAY" bin/nullray
PATH="$tmp/bin:$PATH" && export PATH
cp "$top_srcdir/scenes/cloud.nsc" scene.nsc
cp "$top_srcdir/scenes/common.inc" . 2> /dev/null
R="-q -W 48 -H 36"

# recipe NAME: the shell block of doc/scale-out.md that starts with "# recipe: NAME"
recipe() {
    awk -v name="# recipe: $1" '
        /^```/ { if (inside) exit; start = 1; next }
        start && $0 == name { inside = 1 }
        { start = 0 }
        inside { print }' "$doc" > "recipe-$1.sh"
    [ -s "recipe-$1.sh" ] || { echo "FAIL: no recipe '$1' in doc/scale-out.md"; fail=1; return 1; }
}
same() { # NAME FILE REF
    if cmp -s "$3" "$2"; then
        echo "ok: $1: the same bytes as one render"
    else
        echo "FAIL: $1: $2 differs from $3"; nullray compare "$2" "$3"; fail=1
    fi
}

if command -v parallel > /dev/null 2>&1; then
    # parallel: 16 samples per pixel as four pieces of four
    mkdir p && cd p && cp ../scene.nsc ../common.inc . 2> /dev/null
    recipe parallel &&
        SCENE=scene.nsc W=48 H=36 SPP=16 COUNT=4 NODES=: sh recipe-parallel.sh 2> recipe.err ||
        { echo "FAIL: the parallel recipe:"; cat recipe.err; fail=1; }
    nullray $R -s 16 scene.nsc -o ref.exr
    same "the parallel recipe (4 pieces)" scene.exr ref.exr
    cd ..

    # parallel-frames: three frames of a clock animation
    mkdir f && cd f
    printf 'camera { location <0, 0, -3> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\nsphere { 0, 0.2 + clock pigment { rgb 1 } }\n' > anim.pov
    recipe parallel-frames &&
        SCENE=anim.pov FRAMES=3 SPP=2 NODES=: sh recipe-parallel-frames.sh 2> recipe.err ||
        { echo "FAIL: the parallel-frames recipe:"; cat recipe.err; fail=1; }
    mkdir alone
    for n in 1 2 3; do
        (cd alone && nullray -q -s 2 --final-frame 3 --frame $n ../anim.pov)
        same "the parallel-frames recipe, frame $n" "anim$n.png" "alone/anim$n.png"
    done
    cd ..

    # target-error: rounds of pieces until the merge says the target is reached
    mkdir t && cd t && cp ../scene.nsc ../common.inc . 2> /dev/null
    recipe target-error &&
        SCENE=scene.nsc W=48 H=36 TARGET=0.25 COUNT=4 ROUNDS=6 NODES=: sh recipe-target-error.sh 2> recipe.err ||
        { echo "FAIL: the target-error recipe:"; cat recipe.err; fail=1; }
    nullray merge -q piece-*.exr -o check.exr --target-error 0.25 --stats > t.out
    spp=$(sed -n 's/.* spp=\([0-9]*\) .*/\1/p' t.out)
    if grep -q "reached=yes" t.out; then
        echo "ok: the target-error recipe reached 0.25 at $spp spp: $(cat t.out)"
    else
        echo "FAIL: the target-error recipe did not reach its target:"; cat t.out; fail=1
    fi
    nullray $R -s "${spp:-1}" scene.nsc -o ref.exr
    same "the target-error recipe's image" scene.exr ref.exr
    cd ..
else
    echo "# GNU parallel is not installed (./bootstrap installs it): its recipes are skipped"
fi

# doc/render-piece.sh as a Slurm array of four tasks, then merged
mkdir s && cd s && cp ../scene.nsc ../common.inc . 2> /dev/null
for i in 0 1 2 3; do
    SLURM_ARRAY_TASK_ID=$i SLURM_CPUS_PER_TASK=1 SCENE=scene.nsc WIDTH=48 HEIGHT=36 COUNT=4 \
        sh "$top_srcdir/doc/render-piece.sh" || { echo "FAIL: render-piece.sh, task $i"; fail=1; }
done
nullray merge -q piece-000.exr piece-001.exr piece-002.exr piece-003.exr -o merged.exr
nullray $R -s 16 scene.nsc -o ref.exr
same "render-piece.sh as four Slurm array tasks" merged.exr ref.exr
# and as three frame tasks of a Kubernetes Indexed Job
printf 'camera { location <0, 0, -3> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\nsphere { 0, 0.2 + clock pigment { rgb 1 } }\n' > anim.pov
for i in 0 1 2; do
    JOB_COMPLETION_INDEX=$i MODE=frames SCENE=anim.pov WIDTH=8 HEIGHT=6 SPP=2 FIRST_FRAME=1 LAST_FRAME=3 \
        sh "$top_srcdir/doc/render-piece.sh" || { echo "FAIL: render-piece.sh, frame task $i"; fail=1; }
done
if [ "$(echo anim*.png)" = "anim1.png anim2.png anim3.png" ]; then
    echo "ok: render-piece.sh as three frame tasks wrote anim1.png anim2.png anim3.png"
else
    echo "FAIL: render-piece.sh's frame tasks wrote: $(echo anim*.png)"; fail=1
fi
MODE=nonsense TASK=0 SCENE=anim.pov sh "$top_srcdir/doc/render-piece.sh" 2> mode.err
[ $? -eq 2 ] && grep -q "MODE is samples or frames" mode.err ||
    { echo "FAIL: a bad MODE:"; cat mode.err; fail=1; }
exit $fail
