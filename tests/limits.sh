#!/bin/sh
# limits.sh: resource limits met by a real render, each with its message:
#   - majorant grids: 350 heterogeneous media (tests/limits/puffs.pov) would need 525 MiB of
#     grids at 32 cells along their longest axis; they get 31, within the 512 MiB all grids
#     share, with a warning that says so, and the image renders (finite, not black);
#   - without grids (--majorant constant) the same scene says nothing of the kind.
# The parser's limits (include depth, macro recursion, loop iterations, nesting, function
# size, array and string sizes, file sizes) are cases of tests/bad_input.txt; the image's
# pixel limit is in tests/cli.sh.
set -u
fail=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-limits.XXXXXX") && cd "$tmp" || exit 99
P="$top_srcdir/tests/limits/puffs.pov"

"$NULLRAY" -W 32 -H 24 -s 2 "$P" -o puffs.exr 2> grid.log
st=$?
want="350 media with majorant grids: their grids have 31 cells along the longest axis instead of 32, to stay within 512 MiB"
if [ $st -ne 0 ] || ! grep -q "$want" grid.log; then
    echo "FAIL: majorant grids past their memory: status $st, and:"; cat grid.log; fail=1
else
    echo "ok: $(grep -o 'warning: .*' grid.log)"
fi
stats=$("$NULLRAY" compare puffs.exr puffs.exr) || { echo "FAIL: puffs.exr is not a finite image"; fail=1; }
case $stats in
*"mean_a=0 "*) echo "FAIL: the puffs rendered black: $stats"; fail=1 ;;
esac
"$NULLRAY" -W 32 -H 24 -s 1 --majorant constant "$P" -o constant.exr 2> constant.log
if [ $? -ne 0 ] || grep -q "majorant grids" constant.log; then
    echo "FAIL: --majorant constant:"; cat constant.log; fail=1
else
    echo "ok: no grids, no warning"
fi
cd / && rm -rf "$tmp"
exit $fail
