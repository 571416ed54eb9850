# povray-env.sh, sourced by the shell tests: POV-Ray and its include folder as the C tests see
# them (tests/support.h). POVRAY names the program (default povray on the PATH) and
# NULLRAY_POVRAY_INCLUDE the include folder (nullray reads it too); tests/no-povray.sh hides
# both to check that what needs them skips.
pov_include=${NULLRAY_POVRAY_INCLUDE:-/usr/share/povray-3.7/include}
pov_program=${POVRAY:-povray}

have_povray() { command -v "$pov_program" > /dev/null 2>&1; }

# The tests run POV-Ray as "$povray", this function: the program itself, again (three times
# at most) when it gave up before rendering with "Timed out waiting for worker thread
# startup", its own start-up timeout on a loaded machine (a fresh clone's .ci/run met it),
# which says nothing about the scene. Its output, stdout and stderr together, to stdout.
pov_retry() {
    pov_log=$(mktemp "${TMPDIR:-/tmp}/pov-retry.XXXXXX") || return 99
    for pov_try in 1 2 3; do
        "$pov_program" "$@" > "$pov_log" 2>&1
        pov_status=$?
        [ $pov_status -ne 0 ] && grep -q 'Timed out waiting for worker thread startup' "$pov_log" ||
            break
    done
    cat "$pov_log"
    rm -f "$pov_log"
    return $pov_status
}
povray=pov_retry

# The files a scene #includes (or fonts and pictures its objects name) that would come from POV-Ray's
# include folder when that folder
# is missing (povray-includes not installed), one per line; nothing when the scene can be read.
# A file missing from an installed folder is not listed: that scene fails, as it should.
missing_pov_includes() { # scene
    [ -d "$pov_include" ] && return 0
    # the #include files, and the fonts and pictures objects name (ttf "file", png "file" ...)
    sed -n -e 's/^[[:space:]]*#include[[:space:]]*"\([^"]*\)".*/\1/p' \
        -e 's/.*[^.[:alnum:]_]\(ttf\|png\|pgm\|ppm\)[[:space:]]*"\([^"]*\)".*/\2/p' "$1" | while read -r inc; do
        [ -f "$(dirname "$1")/$inc" ] || echo "$inc"
    done
}
