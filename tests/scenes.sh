#!/bin/sh
# scenes.sh: every shipped example scene passes `nullray --check` with exit status 0 and
# without a single warning, and there are at least five of them.
set -u
n=0
fail=0
for f in "$top_srcdir"/scenes/*.nsc; do
    n=$((n + 1))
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
