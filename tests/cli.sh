#!/bin/sh
# cli.sh: the command line as a user meets it: --help, --version, --check on a file and on
# standard input, exit statuses (0 fine, 1 render failure, 2 bad scene or usage), error
# format on stderr, -L and +L include folders, +W/+H reaching image_width, no output file
# touched when the scene is bad, the animation options, --max-loop-iterations and --strict.
set -u
fail=0
t() { # description, expected status, command...
    desc=$1; want=$2; shift 2
    "$@" > cli.out 2> cli.err
    got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL: $desc: exit $got, expected $want"; cat cli.out cli.err; fail=1
    else
        echo "ok: $desc"
    fi
}
has() { # file, fixed string
    grep -qF -- "$2" "$1" || { echo "FAIL: '$2' not in $1:"; cat "$1"; fail=1; }
}
S="$top_srcdir/scenes"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-cli.XXXXXX") && cd "$tmp" || exit 99

# --time alone renders for that time, past the default 64 spp; with --spp, the first to come
t "--time alone renders for that time" 0 "$NULLRAY" "$S/fog_box.nsc" -W 4 -H 3 --time 1 -q --stats -o time.exr
awk '{ for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2] }
     END { exit !(v["time_s"] >= 1 && v["spp"] > 64) }' cli.out ||
    { echo "FAIL: --time 1 did not render for a second past 64 spp:"; cat cli.out; fail=1; }
t "--time with --spp stops at --spp" 0 "$NULLRAY" "$S/fog_box.nsc" -W 4 -H 3 --time 30 -s 5 -q --stats -o time.exr
has cli.out " spp=5 "
# an output name nullray cannot write is refused before the render, and nothing is written
t "unknown output type is refused before the render" 1 "$NULLRAY" "$S/fog_box.nsc" --time 30 -o out.jpg
has cli.err "nullray: cannot write 'out.jpg': unknown image type (use .exr, .png or .pfm)"
[ -e out.jpg ] && { echo "FAIL: out.jpg was written"; fail=1; }
# so is a folder that takes no files (as root, permissions do not stop a write: a missing
# folder, a file used as a folder, and /proc do), and no probe file is left behind
t "missing output folder is refused before the render" 1 "$NULLRAY" "$S/fog_box.nsc" --time 30 -o no-such-folder/out.exr
has cli.err "nullray: cannot write 'no-such-folder/out.exr': No such file or directory"
printf 'a file\n' > plain
t "a file as the output folder is refused" 1 "$NULLRAY" "$S/fog_box.nsc" --time 30 -o plain/out.exr
has cli.err "nullray: cannot write 'plain/out.exr': Not a directory"
if [ -d /proc/self ]; then
    t "a folder that takes no new files (/proc) is refused" 1 "$NULLRAY" "$S/fog_box.nsc" --time 30 -o /proc/nullray-out.exr
    has cli.err "nullray: cannot write '/proc/nullray-out.exr'"
fi
t "a writable folder is probed and left clean" 0 "$NULLRAY" "$S/fog_box.nsc" -W 4 -H 3 -s 1 -q -o probe.exr
ls -a | grep -q nullray-probe && { echo "FAIL: a probe file was left behind"; fail=1; }
rm -f plain probe.exr
rm -f time.exr

t "--help" 0 "$NULLRAY" --help
has cli.out "--check"
has cli.out "--guiding on|off"
has cli.out "--adaptive on|off"
has cli.out "exit status"
t "--guiding takes on or off" 2 "$NULLRAY" "$S/fog_box.nsc" --guiding maybe -o guiding.exr
has cli.err "--guiding takes on or off, not 'maybe'"
[ -e guiding.exr ] && { echo "FAIL: guiding.exr was written"; fail=1; }
t "--adaptive takes on or off" 2 "$NULLRAY" "$S/fog_box.nsc" --adaptive 2 -o adaptive.exr
has cli.err "--adaptive takes on or off, not '2'"
[ -e adaptive.exr ] && { echo "FAIL: adaptive.exr was written"; fail=1; }
t "--version" 0 "$NULLRAY" --version
has cli.out "nullray 0.1.0"
t "--check a shipped scene" 0 "$NULLRAY" --check "$S/cloud.nsc"
has cli.out "cloud.nsc: 1 object (1 primitive), 1 light"
t "--check -q prints nothing" 0 "$NULLRAY" --check -q "$S/cloud.nsc"
[ -s cli.out ] && { echo "FAIL: -q printed something"; fail=1; }

printf 'sphere { 0, 1 }\nbox { -1, 1 }\n' > good.nsc
t "scene from standard input" 0 sh -c "\"$NULLRAY\" --check - < good.nsc"
has cli.out "2 objects"
printf 'sphere { 0, 1 }\nsphere { 0 }\n' > bad.nsc
t "bad scene from standard input" 2 sh -c "\"$NULLRAY\" --check - < bad.nsc"
has cli.err "<stdin>:2:12: expression expected, found '}'"

t "bad scene gives status 2" 2 "$NULLRAY" --check bad.nsc
has cli.err "bad.nsc:2:12: expression expected, found '}'"
has cli.err "  sphere { 0 }"
has cli.err "             ^"

echo "precious" > out.png
t "bad scene with an output file" 2 "$NULLRAY" bad.nsc -o out.png
[ "$(cat out.png)" = "precious" ] || { echo "FAIL: out.png was touched"; fail=1; }
t "bad scene with +O" 2 "$NULLRAY" bad.nsc +Oout.png
[ "$(cat out.png)" = "precious" ] || { echo "FAIL: out.png was touched"; fail=1; }
ls | grep -v '^\(good.nsc\|bad.nsc\|out.png\|cli.out\|cli.err\)$' && { echo "FAIL: stray files left"; fail=1; }

t "missing scene file" 2 "$NULLRAY" --check no-such-file.nsc
has cli.err "nullray: cannot open 'no-such-file.nsc'"
t "no scene given" 2 "$NULLRAY" --check
has cli.err "no scene file given"
t "unknown option" 2 "$NULLRAY" --frobnicate good.nsc
has cli.err "unknown option '--frobnicate'"
t "bad width" 2 "$NULLRAY" -W 0 good.nsc
t "two scene files" 2 "$NULLRAY" --check good.nsc bad.nsc
t "render a tiny image with --stats" 0 "$NULLRAY" good.nsc -o tiny.exr -W 8 -H 6 -s 2 --stats
has cli.out "spp=2 paths=96 "
has cli.out "majorant_violations=0 nan_discarded=0"
t "compare an image with itself" 0 "$NULLRAY" compare tiny.exr tiny.exr
has cli.out "rmse=0 relmse=0"
t "compare writes a false-colour error image" 0 "$NULLRAY" compare tiny.exr tiny.exr --error-image diff.png
[ -s diff.png ] || { echo "FAIL: diff.png not written"; fail=1; }
t "compare rejects an unknown option" 2 "$NULLRAY" compare tiny.exr tiny.exr --bogus
t "a reference for --reference" 0 "$NULLRAY" -q "$S/fog_box.nsc" -W 16 -H 12 -s 64 -o ref.exr
t "--reference with --report-every and --report-file" 0 "$NULLRAY" -q "$S/fog_box.nsc" \
    -W 16 -H 12 -s 8 --seed 3 -o run.exr --reference ref.exr --report-every 0.000001 --report-file run.tsv
[ "$(grep -c '^t_s=.* spp=.* rmse=.* relmse=.* lookups=.* rel_stderr=' cli.out)" -eq 8 ] ||
    { echo "FAIL: expected a report line per pass"; cat cli.out; fail=1; }
[ "$(wc -l < run.tsv)" -eq 9 ] && head -1 run.tsv | grep -q "^t_s	spp	rmse	relmse	lookups" &&
    tail -1 run.tsv | cut -f2 | grep -qx 8 || { echo "FAIL: run.tsv"; cat run.tsv; fail=1; }
t "--reference of another size" 2 "$NULLRAY" -q "$S/fog_box.nsc" -W 8 -H 6 -s 1 -o x.exr --reference ref.exr
has cli.err "the reference is 16x12 but the render is 8x6"
[ -e x.exr ] && { echo "FAIL: x.exr written after a bad reference"; fail=1; }
t "--target-error stops when reached" 0 "$NULLRAY" "$S/fog_box.nsc" -W 16 -H 12 -o t.exr --target-error 0.2 --stats
has cli.err "target error 0.2 reached"
t "--target-error needs a number" 2 "$NULLRAY" good.nsc --target-error lots
rm -f diff.png ref.exr run.exr run.tsv t.exr
t "the default output is the scene's name with .png" 0 "$NULLRAY" good.nsc -W 4 -H 4 -s 1 -q
[ -s good.png ] || { echo "FAIL: good.png not written"; fail=1; }
rm -f tiny.exr good.png
t "unknown integrator" 2 "$NULLRAY" good.nsc --integrator fancy
has cli.err "--integrator takes mis, uni, nee, single or dirmis, not 'fancy'"
t "compare needs two images" 2 "$NULLRAY" compare only-one.exr
t "compare of a missing file" 2 "$NULLRAY" compare missing-a.exr missing-b.exr
mkdir -p blocked.png
t "a failed write is status 1" 1 "$NULLRAY" good.nsc -o blocked.png -W 4 -H 4 -s 1 -q
[ -d blocked.png ] || { echo "FAIL: blocked.png was replaced"; fail=1; }
rmdir blocked.png

mkdir -p lib
printf '#declare LibRadius = 2;\n' > lib/mylib.inc
printf '#include "mylib.inc"\nsphere { 0, LibRadius }\n' > uses_lib.nsc
t "include not found without -L" 2 "$NULLRAY" --check uses_lib.nsc
has cli.err "uses_lib.nsc:1:10: cannot find include file 'mylib.inc'"
t "include found with -L" 0 "$NULLRAY" --check -L lib uses_lib.nsc
t "include found with +L" 0 "$NULLRAY" --check +Llib uses_lib.nsc

printf 'camera { right x * image_width / image_height }\n' > aspect.nsc
t "+W and +H reach image_width" 0 "$NULLRAY" --dump-scene +W640 +H320 aspect.nsc
has cli.out "right <2, 0, 0>"
t "-W and -H reach image_width" 0 "$NULLRAY" --dump-scene -W 300 --height 300 aspect.nsc
has cli.out "right <1, 0, 0>"

t "warnings go to stderr, scene still checks" 0 "$NULLRAY" --check "$S/fog_box.nsc"
printf 'sphere { 0, 1 scale 0 }\n' > warn.nsc
t "a warning does not fail the check" 0 "$NULLRAY" --check warn.nsc
has cli.err "warn.nsc:1:21: warning: scale x by 0 changed to 1"
t "-q silences warnings" 0 "$NULLRAY" --check -q warn.nsc
[ -s cli.err ] && { echo "FAIL: -q left a warning"; fail=1; }

# POV-Ray's animation values and the parse's own limits
printf '#if (clock != 0.5 | !clock_on) #error "clock" #end\n' > clock.pov
t "+K sets the clock" 0 "$NULLRAY" --check +K0.5 clock.pov
t "--clock sets the clock" 0 "$NULLRAY" --check --clock 0.5 clock.pov
t "no clock: clock is 0, the scene's #error says so" 2 "$NULLRAY" --check clock.pov
has cli.err "clock.pov:1:32: #error: clock"
printf '#if (frame_number != 3 | clock != 1) #error "frame" #end\n' > frame.pov
t "frame 3 of 1..5 with the clock from 0 to 2" 0 "$NULLRAY" --check +KFI1 +KFF5 +KI0 +KF2 --frame 3 frame.pov
t "the same with the long options" 0 "$NULLRAY" --check --initial-frame 1 --final-frame 5 --initial-clock 0 --final-clock 2 --frame 3 frame.pov
t "a frame outside the animation" 2 "$NULLRAY" --check +KFI1 +KFF5 --frame 7 frame.pov
has cli.err "nullray: --frame lies outside the animation's frames"
printf '#declare I = 0;\n#while (I < 100) #declare I = I + 1; #end\n' > loop.pov
t "a loop within the iteration limit" 0 "$NULLRAY" --check --max-loop-iterations 100 loop.pov
t "a loop past the iteration limit" 2 "$NULLRAY" --check --max-loop-iterations 99 loop.pov
has cli.err "loop.pov:2:1: this '#while' loop has run past the limit of 99 loop iterations"
printf 'sphere { 0, 1 finish { subsurface { translucency 1 } } }\n' > subsurface.pov
t "a feature nullray does not render is a warning" 0 "$NULLRAY" --check subsurface.pov
has cli.err "subsurface.pov:1:24: warning: 'subsurface' in a finish is not rendered by nullray: ignored"
t "--strict makes it an error" 2 "$NULLRAY" --check --strict subsurface.pov
has cli.err "subsurface.pov:1:24: 'subsurface' in a finish is not rendered by nullray: ignored (--strict)"

t "no samples is refused, with the range" 2 "$NULLRAY" -s 0 "$S/cloud.nsc" -o none.exr
has cli.err "nullray: -s needs a whole number from 1 to 1000000"
t "a million and one samples likewise" 2 "$NULLRAY" -s 1000001 "$S/cloud.nsc" -o none.exr
has cli.err "nullray: -s needs a whole number from 1 to 1000000"
t "an image past the pixel limit is refused before the parse" 2 "$NULLRAY" -W 65536 -H 65536 "$S/cloud.nsc" -o big.exr
has cli.err "nullray: an image of 65536 x 65536 pixels is larger than nullray renders (268435456 pixels at most)"
[ -e big.exr ] && { echo "FAIL: big.exr was written"; fail=1; }

cd / && rm -rf "$tmp"
exit $fail
