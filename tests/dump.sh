#!/bin/sh
# dump.sh: golden tests. `nullray --dump-scene` of every file in tests/golden/*.nsc (and of
# every shipped scene) must match its .dump file byte for byte: the scene in memory, with
# POV-Ray's camera rules, defaults, transforms and compiled density programs, is what was
# checked by hand when the golden file was written; tests/golden/checks.txt lists the values
# that matter with how each was derived, and they must stand in the files. Regenerate after an intended change with
#   for f in tests/golden/*.nsc scenes/*.nsc; do ... done   (see the loop below) and review.
# A scene that needs POV-Ray's include files is skipped where povray-includes is not installed.
set -u
. "$top_srcdir/tests/povray-env.sh"
fail=0
n=0
check() { # scene golden
    n=$((n + 1))
    missing=$(missing_pov_includes "$1")
    if [ -n "$missing" ]; then
        echo "SKIP: $1 needs POV-Ray's $(echo $missing) (povray-includes is not installed)"
        return
    fi
    if ! out=$(cd "$(dirname "$1")" && "$NULLRAY" --dump-scene -W 320 -H 240 "$(basename "$1")" 2>&1); then
        echo "FAIL: $1 does not parse:"; echo "$out"; fail=1; return
    fi
    if [ ! -f "$2" ]; then
        echo "FAIL: no golden file $2"; fail=1; return
    fi
    if ! printf '%s\n' "$out" | diff -u "$2" - > dump.diff; then
        echo "FAIL: $1 differs from $2:"; cat dump.diff; fail=1
    fi
    rm -f dump.diff
}
for f in "$top_srcdir"/scenes/*.nsc; do
    check "$f" "$top_srcdir/tests/golden/$(basename "$f" .nsc).dump"
done
for f in "$top_srcdir"/tests/golden/*.nsc; do
    check "$f" "${f%.nsc}.dump"
done
# the values checked by hand (tests/golden/checks.txt) are in their golden files
golden=
while IFS= read -r line; do
    case $line in
    "#"* | "") ;;
    "  "*)
        want=$(printf '%s\n' "${line%%##*}" | sed 's/^ *//; s/ *$//')
        grep -qF -- "$want" "$top_srcdir/tests/golden/$golden" ||
            { echo "FAIL: $golden lacks the hand-checked '$want'"; fail=1; } ;;
    *) golden=$line ;;
    esac
done < "$top_srcdir/tests/golden/checks.txt"
[ "$n" -ge 6 ] || { echo "FAIL: only $n golden scenes"; fail=1; }
[ $fail -eq 0 ] && echo "$n scene dumps match their golden files"
exit $fail
