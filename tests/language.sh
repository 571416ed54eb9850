#!/bin/sh
# language.sh: POV-Ray's scene language, nullray against POV-Ray 3.7 (tests/language/README).
# For each tests/language/NAME.pov: nullray --check prints the #debug text between "@@begin"
# and "@@end", which must equal NAME.expected (recorded from POV-Ray); where povray is
# installed POV-Ray's own text must equal it too. --record rewrites the .expected files from
# POV-Ray's output. Lines "// povray: OPTIONS" and "// nullray: OPTIONS" in a scene give each
# program its options (the same animation frame, say).
set -u
. "$top_srcdir/tests/povray-env.sh"
L="$top_srcdir/tests/language"
record=0
[ "${1:-}" = "--record" ] && record=1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-language.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
between() { sed -n '/^@@begin$/,/^@@end$/p' "$1" | sed '1d;$d'; }
fail=0 n=0
for scene in "$L"/*.pov; do
    name=$(basename "$scene" .pov)
    n=$((n + 1))
    missing=$(missing_pov_includes "$scene")
    if [ -n "$missing" ]; then
        echo "SKIP: $name needs POV-Ray's $(echo $missing) (povray-includes is not installed)"
        continue
    fi
    # each side runs in a fresh copy of the folder: scenes write data files beside themselves
    rm -rf "$tmp/pov" "$tmp/nr" && mkdir "$tmp/pov" "$tmp/nr" || exit 99
    cp "$L"/*.pov "$L"/*.inc "$tmp/pov" && cp "$L"/*.pov "$L"/*.inc "$tmp/nr" || exit 99
    # a scene may ask for options: "// povray: ..." and "// nullray: ..." lines
    pov_opts=$(sed -n 's|^// povray: ||p' "$scene")
    nr_opts=$(sed -n 's|^// nullray: ||p' "$scene")
    if have_povray; then
        (cd "$tmp/pov" && "$povray" +I"$name.pov" -D -F +W8 +H8 -O/dev/null +GD $pov_opts > "../$name.pov.log" 2>&1)
        # POV-Ray prints its status banners on the same stream, at times in the middle of the
        # #debug text (under load): they are not the scene's output
        between "$tmp/$name.pov.log" | grep -v '^==== \[[A-Za-z .]*\] ====*$' > "$tmp/$name.pov.txt"
        if [ $record = 1 ]; then
            cp "$tmp/$name.pov.txt" "$L/$name.expected"
            echo "recorded $name.expected"
            continue
        fi
        if ! cmp -s "$tmp/$name.pov.txt" "$L/$name.expected"; then
            echo "FAIL: $name: POV-Ray's output differs from $name.expected:"
            diff "$L/$name.expected" "$tmp/$name.pov.txt" | head -20
            fail=1
        fi
    fi
    (cd "$tmp/nr" && "$NULLRAY" --check $nr_opts "$name.pov" > "../$name.nr.log" 2>&1) ||
        { echo "FAIL: $name: nullray --check failed:"; tail -5 "$tmp/$name.nr.log"; fail=1; continue; }
    between "$tmp/$name.nr.log" > "$tmp/$name.nr.txt"
    if ! cmp -s "$tmp/$name.nr.txt" "$L/$name.expected"; then
        echo "FAIL: $name: nullray's output differs from POV-Ray's ($name.expected):"
        diff "$L/$name.expected" "$tmp/$name.nr.txt" | head -20
        fail=1
    else
        echo "ok: $name ($(wc -l < "$L/$name.expected") lines)"
    fi
done
[ $record = 1 ] && exit 0
have_povray || echo "povray is not installed: the recordings were not checked against it"
[ $n -gt 0 ] || { echo "no scenes in $L"; exit 1; }
exit $fail
