#!/bin/sh
# pixel.sh: --pixel-centres (POV-Ray's -A): every camera ray through its pixel's centre.
# A flat white sphere on black makes every pixel 1 or 0 as its centre ray hits or misses, so
# nullray -A must give POV-Ray's -A image exactly (maxabs=0; checked live when povray is
# installed), jittered sampling must not (its edge pixels are fractions), more samples of the
# centres must give the very same image, and a checkpoint of one pixel sampling must not be
# resumed with the other.
set -u
fail=0
. "$top_srcdir/tests/povray-env.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-pixel.XXXXXX") && cd "$tmp" || exit 99
cat > centre.pov <<'POV'
background { rgb 0 }
camera { location <0, 0, -3> look_at 0 right x * 4 / 3 }
sphere { 0, 0.77 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
POV
check() { # NAME CONDITION-ON-compare-OUTPUT A B
    name=$1 cond=$2
    "$NULLRAY" compare "$3" "$4" > cmp.out 2>&1 || { echo "FAIL: $name: compare failed"; cat cmp.out; fail=1; return; }
    if awk -v cond="$cond" '{ for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2] }
        END { if (cond == "exact") exit !(v["maxabs"] == 0); exit !(v["maxabs"] > 0.1) }' cmp.out; then
        echo "ok: $name: $(cat cmp.out)"
    else
        echo "FAIL: $name: $(cat cmp.out)"; fail=1
    fi
}
"$NULLRAY" -q -W 64 -H 48 -s 1 -A centre.pov -o centre1.exr
"$NULLRAY" -q -W 64 -H 48 -s 16 --pixel-centres centre.pov -o centre16.exr
"$NULLRAY" -q -W 64 -H 48 -s 16 centre.pov -o jittered.exr
check "16 samples of the centres are 1 sample" exact centre16.exr centre1.exr
check "jittered samples antialias the edge" differ jittered.exr centre1.exr
if have_povray; then
    "$povray" +W64 +H48 -A -D +FE +Opov.exr centre.pov > /dev/null 2>&1 || { echo "FAIL: povray"; fail=1; }
    check "-A is POV-Ray's -A" exact centre1.exr pov.exr
    check "jittered is not POV-Ray's -A" differ jittered.exr pov.exr
else
    echo "# no povray: -A is not compared with POV-Ray's"
fi
"$NULLRAY" -q -W 64 -H 48 -s 2 --checkpoint 3600 -A centre.pov -o ck.exr
"$NULLRAY" -q -W 64 -H 48 -s 4 --resume ck.exr centre.pov -o out.exr 2> resume.err
if [ $? -eq 2 ] && grep -q "rendered with pixel centre, and this render has pixel jittered" resume.err && [ ! -e out.exr ]; then
    echo "ok: a checkpoint of pixel centres is not resumed jittered"
else
    echo "FAIL: resume across pixel samplings:"; cat resume.err; fail=1
fi
exit $fail
