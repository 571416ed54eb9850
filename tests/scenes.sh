#!/bin/sh
# scenes.sh: every shipped example scene passes `nullray --check` with exit status 0 and
# without a single warning, and there are at least five of them. A scene that needs POV-Ray's
# include files is skipped, with a line that says so, where povray-includes is not installed.
set -u
. "$top_srcdir/tests/povray-env.sh"
n=0
fail=0
for f in "$top_srcdir"/scenes/*.nsc; do
    n=$((n + 1))
    missing=$(missing_pov_includes "$f")
    if [ -n "$missing" ]; then
        echo "SKIP: $f needs POV-Ray's $(echo $missing) (povray-includes is not installed)"
        continue
    fi
    if ! err=$("$NULLRAY" --check "$f" 2>&1 >/dev/null); then
        echo "FAIL: $f does not pass --check:"; echo "$err"; fail=1
    elif [ -n "$err" ]; then
        echo "FAIL: $f passes --check but warns:"; echo "$err"; fail=1
    else
        echo "ok: $("$NULLRAY" --check "$f")"
    fi
done
[ "$n" -ge 5 ] || { echo "FAIL: only $n scenes in scenes/"; fail=1; }
exit $fail
