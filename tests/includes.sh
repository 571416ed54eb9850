#!/bin/sh
# includes.sh: every include file of POV-Ray's include folder (Debian's povray-includes)
# parses when a scene includes it, after colors.inc and shapes.inc as scenes that use the
# libraries do (skies.inc, stones.inc and shapes2.inc name their colours and shapes without
# including them). Where povray is installed, POV-Ray must accept each of those scenes too, so
# the test cannot ask more than POV-Ray does. Skipped when the include folder is missing.
set -u
. "$top_srcdir/tests/povray-env.sh"
[ -d "$pov_include" ] || { echo "no POV-Ray include folder ($pov_include): skipped"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-includes.XXXXXX") && cd "$tmp" || exit 99
trap 'rm -rf "$tmp"' EXIT
fail=0 n=0
for inc in "$pov_include"/*.inc; do
    name=$(basename "$inc")
    n=$((n + 1))
    printf '#version 3.7;\n#include "colors.inc"\n#include "shapes.inc"\n#include "%s"\n' "$name" > scene.pov
    if have_povray && ! "$povray" +Iscene.pov -D -F +W4 +H4 -O/dev/null > pov.log 2>&1; then
        echo "FAIL: POV-Ray does not accept a scene that includes $name:"
        grep -i error pov.log | head -3
        fail=1
        continue
    fi
    if "$NULLRAY" -q --check scene.pov > /dev/null 2> nr.err; then
        echo "ok: $name"
    else
        echo "FAIL: $name:"
        head -6 nr.err
        fail=1
    fi
done
[ "$n" -ge 30 ] || { echo "only $n include files in $pov_include"; exit 1; }
have_povray || echo "povray is not installed: POV-Ray's acceptance was not checked"
exit $fail
