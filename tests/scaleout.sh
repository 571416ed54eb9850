#!/bin/sh
# scaleout.sh: one render split into pieces (--samples, --region, POV-Ray's +SC +EC +SR +ER)
# and joined by `nullray merge`, on real renders of scenes/cloud.nsc (96 x 72, 16 spp).
# Merged pieces must be the very bytes of one render of all the samples with the same seed
# (ref.exr), whatever the split, the thread counts and the order of the pieces:
#   - four sample ranges; four regions; a mix (two regions of two ranges each); a merge of
#     merges; the PNG of a merge against the PNG of the render;
#   - a merge that keeps its sums against a render that keeps its own (--checkpoint), and
#     that merge resumed to more samples against a render of them all;
# the crop options against POV-Ray's own crop of a plain scene (when povray is installed);
# and pieces of other settings or scenes, overlapping sample ranges, overlapping or uncovering
# regions and regions of different samples are refused with exit status 2, naming what is
# wrong, and no output written.
set -u
fail=0
S="$top_srcdir/scenes/cloud.nsc"
. "$top_srcdir/tests/povray-env.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-scaleout.XXXXXX") && cd "$tmp" || exit 99
R="-q -W 96 -H 72"

# same NAME FILE [REF]: FILE must equal REF (ref.exr) byte for byte
same() {
    if cmp -s "${3:-ref.exr}" "$2"; then
        echo "ok: $1: the same bytes as one render"
    else
        echo "FAIL: $1: $2 differs from ${3:-ref.exr}"; "$NULLRAY" compare "$2" "${3:-ref.exr}"; fail=1
    fi
}
merge() { "$NULLRAY" merge -q "$@" || { echo "FAIL: nullray merge $*"; fail=1; }; }

"$NULLRAY" $R -s 16 "$S" -o ref.exr || { echo "FAIL: the reference render"; exit 1; }

# 1. four sample ranges, on 1, 2, 1 and 2 threads, merged in another order
"$NULLRAY" $R --threads 1 --samples 0:4 "$S" -o s0.exr
"$NULLRAY" $R --threads 2 --samples 4:3 "$S" -o s1.exr
"$NULLRAY" $R --threads 1 --samples 7:6 "$S" -o s2.exr
"$NULLRAY" $R --threads 2 --samples 13:3 "$S" -o s3.exr
merge s2.exr s0.exr s3.exr s1.exr -o samples.exr
same "four sample ranges merged" samples.exr

# 2. four regions (one of them by POV-Ray's crop options, which must mean the same pixels)
"$NULLRAY" $R -s 16 --region 0,0,40,30 "$S" -o r0.exr
"$NULLRAY" $R -s 16 +SC41 +EC96 +SR1 +ER30 "$S" -o r1.exr
"$NULLRAY" $R -s 16 --region 40,0,96,30 "$S" -o r1b.exr
same "+SC41 +EC96 +SR1 +ER30 is --region 40,0,96,30" r1.exr r1b.exr
"$NULLRAY" $R -s 16 +SR0.4166666666666667 +ER0.75 "$S" -o r2.exr  # rows 30 to 53 (0-based)
"$NULLRAY" $R -s 16 --region 0,30,96,54 "$S" -o r2b.exr
same "+SR0.41666 +ER0.75 (fractions) is --region 0,30,96,54" r2.exr r2b.exr
"$NULLRAY" $R -s 16 --region 0,54,96,72 "$S" -o r3.exr
merge r3.exr r1.exr r0.exr r2.exr -o regions.exr
same "four regions merged" regions.exr
"$NULLRAY" $R -s 16 "$S" -o ref.png
merge r0.exr r1.exr r2.exr r3.exr -o regions.png
same "four regions merged, as PNG" regions.png ref.png

# 3. a mix: the top and bottom halves, each in two sample ranges
"$NULLRAY" $R --samples 0:9 --region 0,0,96,36 "$S" -o m0.exr
"$NULLRAY" $R --samples 9:7 --region 0,0,96,36 "$S" -o m1.exr
"$NULLRAY" $R --samples 0:5 --region 0,36,96,72 "$S" -o m2.exr
"$NULLRAY" $R --samples 5:11 --region 0,36,96,72 "$S" -o m3.exr
merge m0.exr m1.exr m2.exr m3.exr -o mix.exr
same "two regions of two sample ranges each" mix.exr
# and a merge of merges: each half's ranges first (keeping the sums), then the halves
merge m0.exr m1.exr --keep-sums -o top.exr
merge m3.exr m2.exr --keep-sums -o bottom.exr
merge bottom.exr top.exr -o halves.exr
same "the merged halves merged" halves.exr

# 4. kept sums: the merge of sample ranges is the checkpoint of one render, and goes on like it
"$NULLRAY" $R -s 16 --checkpoint 3600 "$S" -o ref-sums.exr
merge s0.exr s1.exr s2.exr s3.exr --keep-sums -o kept.exr
same "a merge keeping its sums, against a render keeping its own" kept.exr ref-sums.exr
"$NULLRAY" $R -s 24 --checkpoint 3600 "$S" -o ref24.exr
"$NULLRAY" $R -s 24 --resume kept.exr "$S" -o kept24.exr
same "the merge resumed to 24 samples" kept24.exr ref24.exr

# 5. a gap between the sample ranges: merged with a warning, 10 samples per pixel
"$NULLRAY" merge s0.exr s2.exr -o gap.exr --stats > gap.out 2> gap.err
grep -q "spp=10 samples=0:4,7:6 " gap.out && grep -q "warning: the samples 0:4,7:6 are not one run" gap.err ||
    { echo "FAIL: a merge with a gap:"; cat gap.out gap.err; fail=1; }

# 6. --target-error: measured on the merge, with the samples still missing
"$NULLRAY" merge s0.exr s1.exr s2.exr s3.exr -o t.exr --target-error 0.01 --stats > t.out 2> /dev/null
awk '{ for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2] }
     END { want = 16 * (v["rel_stderr"] / 0.01) ^ 2 - 16 # within the rounding of rel_stderr
           exit !(v["reached"] == "no" && v["more_spp"] > want - 1 && v["more_spp"] < want + 2) }' t.out ||
    { echo "FAIL: --target-error on a merge:"; cat t.out; fail=1; }

# 7. refusals
refused() { # NAME TEXT PIECES...: exit 2, TEXT on stderr, out.exr not written
    name=$1 text=$2
    shift 2
    rm -f out.exr
    "$NULLRAY" merge "$@" -o out.exr 2> refused.log
    st=$?
    if [ $st -ne 2 ] || ! grep -qF -- "$text" refused.log || [ -e out.exr ]; then
        echo "FAIL: $name: status $st (expected 2), and:"; cat refused.log; fail=1
    else
        echo "ok: $name refused: $(cat refused.log)"
    fi
}
"$NULLRAY" $R --seed 3 --samples 4:3 "$S" -o seed3.exr
refused "another seed" "'seed3.exr' was rendered with seed 3, and 's0.exr' with seed 0" s0.exr seed3.exr
"$NULLRAY" -q -W 64 -H 72 --samples 4:3 "$S" -o narrow.exr
refused "another size" "'narrow.exr' was rendered with size 64x72, and 's0.exr' with size 96x72" s0.exr narrow.exr
sed 's/^camera/\/\/ an edit\ncamera/' "$S" > edited.nsc
cp "$top_srcdir/scenes/common.inc" . 2> /dev/null
"$NULLRAY" $R --samples 4:3 edited.nsc -o edited.exr
refused "another scene" "are renders of different scenes" s0.exr edited.exr
"$NULLRAY" $R --samples 2:4 "$S" -o s24.exr
refused "overlapping sample ranges" "both hold the samples 2:2" s0.exr s24.exr
"$NULLRAY" $R -s 16 --region 0,0,50,40 "$S" -o big.exr
refused "overlapping regions" "overlaps the region 0,0,40,30 of 'r0.exr'" r0.exr big.exr
refused "regions of different samples" "every pixel of an image holds the same samples" m0.exr m2.exr
refused "a region missing" "leave 2304 pixels of their bounding box 0,0,96,72 uncovered" r0.exr r1.exr r3.exr
# three regions that tile a smaller rectangle are a crop of their own
merge r0.exr r1.exr r2.exr -o top54.exr --keep-sums
"$NULLRAY" $R -s 16 --region 0,0,96,54 "$S" -o top54-ref.exr
same "three regions tiling the crop 0,0,96,54" top54.exr top54-ref.exr
"$NULLRAY" $R -s 16 "$S" -o plain.exr
refused "a plain image" "'plain.exr' is not a piece" plain.exr s0.exr
refused "the same piece twice" "both hold the samples 0:4" s0.exr s0.exr
head -c 100000 s1.exr > cut.exr
refused "a truncated piece" "cannot read 'cut.exr'" s0.exr cut.exr
refused "a missing piece" "cannot open 'gone.exr'" s0.exr gone.exr

# 8. the crop options as POV-Ray reads them, against POV-Ray's own crop: a white background,
#    so every pixel rendered is 1 and every other 0 in both images
if have_povray; then
    printf 'background { rgb 1 }\ncamera { location <0, 0, -3> look_at 0 }\n' > white.pov
    for crop in "+SC5 +EC30 +SR10 +ER20" "+SC0.25 +EC0.5 +SR0.1 +ER1.0" "+SC1 +EC64 +SR0.5 +ER48"; do
        # shellcheck disable=SC2086 # the crop is several options
        "$povray" +W64 +H48 $crop -D +FE +Opov.exr white.pov > /dev/null 2>&1 ||
            { echo "FAIL: povray $crop"; fail=1; continue; }
        "$NULLRAY" -q -W 64 -H 48 -s 1 $crop white.pov -o nr.pfm
        if "$NULLRAY" compare nr.pfm pov.exr > crop.out 2>&1 && grep -q "maxabs=0 " crop.out; then
            echo "ok: $crop renders POV-Ray's pixels"
        else
            echo "FAIL: $crop: not POV-Ray's pixels:"; cat crop.out; fail=1
        fi
    done
else
    echo "# no povray: the crop is not compared with POV-Ray's"
fi

# 9. animations: every frame (or POV-Ray's subset +SF +EF) to its own file, numbered as
#    POV-Ray numbers them (the same names as povray gives, when it is installed); a frame run
#    as a job of its own (--frame) is the same file as that frame of the whole run
printf 'camera { location <0, 0, -3> look_at 0 }
light_source { <0, 5, -5> rgb 1 }
sphere { 0, 0.2 + clock pigment { rgb 1 } }
' > anim.pov
mkdir -p nr pov all
for opts in "+KFI1 +KFF12 +SF3 +EF4" "+KFI1 +KFF3" "+KFI0 +KFF9 +SF0.5 +EF0.6" "+KFI1 +KFF120 +SF5 +EF6"; do
    rm -f nr/* pov/*
    # shellcheck disable=SC2086 # several options
    (cd nr && "$NULLRAY" -q -W 8 -H 6 -s 2 $opts ../anim.pov -o frame.png) ||
        { echo "FAIL: nullray $opts"; fail=1; }
    if have_povray; then
        (cd pov && "$povray" +W8 +H6 $opts -D +Oframe.png ../anim.pov > /dev/null 2>&1)
        want=$(cd pov && ls)
    else
        # the names povray 3.7.0.10 gave for the same options on this machine
        want=$(case $opts in *KFF120*) echo "frame005.png frame006.png" ;; *KFF12*) echo "frame03.png frame04.png" ;;
               *KFF3) echo "frame1.png frame2.png frame3.png" ;; *) echo "frame5.png frame6.png" ;; esac)
    fi
    got=$(cd nr && ls)
    if [ "$(echo $got)" = "$(echo $want)" ]; then
        echo "ok: $opts writes $(echo $got)"
    else
        echo "FAIL: $opts writes '$(echo $got)', POV-Ray's names are '$(echo $want)'"; fail=1
    fi
done
(cd all && "$NULLRAY" -q -W 8 -H 6 -s 2 +KFI1 +KFF3 ../anim.pov -o f.exr)
"$NULLRAY" -q -W 8 -H 6 -s 2 +KFI1 +KFF3 --frame 2 anim.pov -o f.exr
same "--frame 2 as a job of its own" f2.exr all/f2.exr
# a frame's checkpoint goes on in its own file, whose name holds the frame number already
"$NULLRAY" -q -W 8 -H 6 -s 1 --checkpoint 3600 +KFI1 +KFF3 --frame 2 anim.pov -o ck.exr
"$NULLRAY" -q -W 8 -H 6 -s 2 --checkpoint 3600 +KFI1 +KFF3 --frame 2 --resume ck2.exr anim.pov
"$NULLRAY" -q -W 8 -H 6 -s 2 --checkpoint 3600 +KFI1 +KFF3 --frame 2 anim.pov -o whole.exr
same "frame 2 resumed in place" ck2.exr whole2.exr
[ -e ck22.exr ] && { echo "FAIL: the resumed frame went to ck22.exr"; fail=1; }

# 10. bad crops and ranges are usage errors, before the parse
bad() { # NAME TEXT ARGS...
    name=$1 text=$2
    shift 2
    "$NULLRAY" "$@" -o out.exr 2> bad.log
    st=$?
    if [ $st -ne 2 ] || ! grep -qF -- "$text" bad.log || [ -e out.exr ]; then
        echo "FAIL: $name: status $st (expected 2), and:"; cat bad.log; fail=1
    else
        echo "ok: $name: $(head -1 bad.log)"
    fi
}
bad "a region outside the image" "reaches outside the 96 x 72 image" $R --region 0,0,97,10 "$S"
bad "an empty region" "--region needs x0,y0,x1,y1" $R --region 5,5,5,9 "$S"
bad "a crop ending before it starts" "not inside a 96 x 72 image" $R +SC50 +EC40 "$S"
bad "a range past the last sample" "--samples needs FIRST:COUNT" $R --samples 1048570:7 "$S"
bad "--samples with --spp" "give --spp or --samples, not both" $R --samples 0:4 -s 4 "$S"
bad "--region with +SC" "give --region or POV-Ray's" $R --region 0,0,4,4 +SC2 "$S"
exit $fail
