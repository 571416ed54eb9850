#!/bin/sh
# render.sh: every shipped scene renders at a small size with no sample discarded as NaN/Inf,
# no majorant exceeded and no collision loop capped, into a file whose every pixel is finite
# (compare refuses NaN and infinities); the same seed gives byte-identical EXR files with 1
# and 2 threads; PNG and PFM outputs are written too.
# A scene that needs POV-Ray's include files is skipped where povray-includes is not installed.
set -u
. "$top_srcdir/tests/povray-env.sh"
fail=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-render.XXXXXX") && cd "$tmp" || exit 99
for f in "$top_srcdir"/scenes/*.nsc; do
    name=$(basename "$f" .nsc)
    missing=$(missing_pov_includes "$f")
    if [ -n "$missing" ]; then
        echo "SKIP: $name needs POV-Ray's $(echo $missing) (povray-includes is not installed)"
        continue
    fi
    if ! stats=$(cd "$top_srcdir/scenes" && "$NULLRAY" "$name.nsc" -W 32 -H 24 -s 2 -q --stats -o "$OLDPWD/$name.exr"); then
        echo "FAIL: $name does not render"; fail=1; continue
    fi
    case "$stats" in
    *"majorant_violations=0 nan_discarded=0 zero_pdf="*"null_loop_capped=0"*) ;;
    *) echo "FAIL: $name: $stats"; fail=1 ;;
    esac
    "$NULLRAY" compare "$name.exr" "$name.exr" > /dev/null || { echo "FAIL: $name.exr is not finite"; fail=1; }
    echo "ok: $name"
done
S="$top_srcdir/scenes/smoke_union.nsc"
"$NULLRAY" "$S" -W 40 -H 30 -s 3 -q --seed 5 --threads 1 -o t1.exr &&
    "$NULLRAY" "$S" -W 40 -H 30 -s 3 -q --seed 5 --threads 2 -o t2.exr &&
    cmp t1.exr t2.exr || { echo "FAIL: --threads 1 and 2 differ"; fail=1; }
"$NULLRAY" "$S" -W 40 -H 30 -s 3 -q --seed 6 --threads 2 -o t3.exr
cmp -s t1.exr t3.exr && { echo "FAIL: another seed gave the same image"; fail=1; }
"$NULLRAY" "$S" -W 40 -H 30 -s 1 -q -o t.png && [ -s t.png ] || { echo "FAIL: no PNG"; fail=1; }
"$NULLRAY" "$S" -W 40 -H 30 -s 1 -q -o t.pfm && [ -s t.pfm ] || { echo "FAIL: no PFM"; fail=1; }
"$NULLRAY" compare t.pfm t1.exr > /dev/null || { echo "FAIL: PFM and EXR do not compare"; fail=1; }
cd / && rm -rf "$tmp"
exit $fail
