#!/bin/sh
# no-povray.sh: the suite on a machine without POV-Ray. With POVRAY and NULLRAY_POVRAY_INCLUDE
# pointing at nothing (tests/povray-env.sh, tests/support.h), every test that needs povray or
# povray-includes must skip, as automake's TAP driver counts it (not FAIL), and the rest of its
# program or script must still pass:
#   - the C tests that need them, through tests/tap-run and build-aux/tap-driver.sh as make
#     check runs them: each result SKIP, none FAIL;
#   - scenes.sh, render.sh and dump.sh pass and say they skipped the scene that includes
#     colors.inc; povray.sh, includes.sh, surfaces.sh and roundtrip.sh exit 77 (skip);
#     language.sh passes on its recordings and says it skipped the scenes that include
#     POV-Ray's files.
set -u
POVRAY=/nonexistent/povray
NULLRAY_POVRAY_INCLUDE=/nonexistent/include
export POVRAY NULLRAY_POVRAY_INCLUDE
fail=0
dir=$(mktemp -d "${TMPDIR:-/tmp}/no-povray.XXXXXX") || exit 99
cd "$dir" || exit 99

for spec in test_parse:standard_colors_inc_loads test_render:df3_absorption_matches_integrated_optical_depth \
            test_image:reads_an_exr_that_povray_wrote; do
    prog=${spec%%:*} name=${spec#*:}
    NR_TEST_FILTER=$name AM_TAP_AWK=${AWK:-awk} "${SHELL:-/bin/sh}" "$top_srcdir/build-aux/tap-driver.sh" \
        --test-name "$prog" --log-file "$prog.log" --trs-file "$prog.trs" --ignore-exit -- \
        "${SHELL:-/bin/sh}" "$top_srcdir/tests/tap-run" "$top_builddir/tests/$prog" > /dev/null
    results=$(sed -n 's/^:test-result: //p' "$prog.trs" | sort | uniq -c | tr -s ' ')
    case $results in
    " 1 SKIP") echo "ok: $prog $name skips" ;;
    *) echo "FAIL: $prog $name without POV-Ray: $results"; cat "$prog.log"; fail=1 ;;
    esac
done

for t in scenes render dump; do
    mkdir "$t" && out=$(cd "$t" && "${SHELL:-/bin/sh}" "$top_srcdir/tests/$t.sh" 2>&1)
    st=$?
    if [ $st -ne 0 ]; then
        echo "FAIL: $t.sh without POV-Ray exits $st:"; echo "$out"; fail=1
    elif ! echo "$out" | grep -q "^SKIP: .*spotlight_haze.* needs POV-Ray's colors.inc"; then
        echo "FAIL: $t.sh did not say it skipped spotlight_haze:"; echo "$out"; fail=1
    else
        echo "ok: $t.sh passes and skips spotlight_haze"
    fi
done
for t in povray includes surfaces roundtrip; do
    mkdir "$t" && (cd "$t" && "${SHELL:-/bin/sh}" "$top_srcdir/tests/$t.sh" > /dev/null 2>&1)
    st=$?
    [ $st -eq 77 ] && echo "ok: $t.sh skips" || { echo "FAIL: $t.sh without POV-Ray exits $st, not 77"; fail=1; }
done
mkdir language && out=$(cd language && "${SHELL:-/bin/sh}" "$top_srcdir/tests/language.sh" 2>&1)
st=$?
if [ $st -ne 0 ]; then
    echo "FAIL: language.sh without POV-Ray exits $st:"; echo "$out"; fail=1
elif ! echo "$out" | grep -q "^SKIP: internal needs POV-Ray's functions.inc"; then
    echo "FAIL: language.sh did not say it skipped internal:"; echo "$out"; fail=1
else
    echo "ok: language.sh checks the recordings and skips what needs the includes"
fi

cd / && [ $fail -eq 0 ] && rm -rf "$dir"
exit $fail
