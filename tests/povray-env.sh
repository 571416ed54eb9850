# povray-env.sh, sourced by the shell tests: POV-Ray and its include folder as the C tests see
# them (tests/support.h). POVRAY names the program (default povray on the PATH) and
# NULLRAY_POVRAY_INCLUDE the include folder (nullray reads it too); tests/no-povray.sh hides
# both to check that what needs them skips.
pov_include=${NULLRAY_POVRAY_INCLUDE:-/usr/share/povray-3.7/include}
povray=${POVRAY:-povray}

have_povray() { command -v "$povray" > /dev/null 2>&1; }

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
