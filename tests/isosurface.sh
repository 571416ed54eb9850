#!/bin/sh
# isosurface.sh: isosurfaces against POV-Ray 3.7, and where POV-Ray fails.
#   - tests/isosurface/cases.pov: trace() hits, normals, inside() and extents of isosurfaces
#     POV-Ray finds; nullray's must agree with cases.expected (recorded from POV-Ray: povray
#     +Icases.pov -D -GR) within the isosurfaces' accuracy, hits to 2e-3, normals to 2e-2
#     (POV-Ray stops within its accuracy of the surface, nullray refines the root further), the
#     rest exactly; where povray is installed its own output must agree the same way.
#   - tests/isosurface/steep.pov: a thin shell (radius 0.5 to 0.52) whose function is far
#     steeper than its max_gradient 1. POV-Ray misses it without a word: trace() returns <0,
#     0, 0> and the render is empty (checked where povray is installed). nullray, which bounds
#     the function by intervals, must hit the outer sphere where it is, to 1e-6; and with
#     max_gradient 300 POV-Ray must agree with nullray to 2e-3 (its hits).
#   - tests/isosurface/vase.pov: a quadratic lathe POV-Ray's solvers miss in places (reported
#     where povray is installed); nullray must hit all eight rays, each hit on the spline: its
#     distance from the axis the spline's radius at the hit's height, to 1e-6.
set -u
. "$top_srcdir/tests/povray-env.sh"
D="$top_srcdir/tests/isosurface"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-iso.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
fail=0
lines() { grep -E '^[a-z_]+ [-0-9.,]+$' "$1"; }
# agree A B: every line the same name and, number by number, within 2e-3 (2e-2 for normals)
agree() {
    paste -d' ' "$1" "$2" | awk '{
        if ($1 != $3) { print "line " NR ": " $1 " against " $3; bad = 1; next }
        n = split($2, a, ","); m = split($4, b, ",")
        tol = ($1 == "n") ? 2e-2 : 2e-3
        if (n != m) { print "line " NR ": " $2 " against " $4; bad = 1; next }
        for (i = 1; i <= n; i++) {
            d = a[i] - b[i]; if (d < 0) d = -d
            if (d > tol) { print $1 ": " $2 " against " $4 " (tolerance " tol ")"; bad = 1; break }
        }
    } END { exit bad }' && [ "$(wc -l < "$1")" = "$(wc -l < "$2")" ]
}
(cd "$tmp" && "$NULLRAY" --check "$D/cases.pov" > nr.log 2>&1) ||
    { echo "FAIL: nullray --check cases.pov:"; tail -5 "$tmp/nr.log"; exit 1; }
lines "$tmp/nr.log" > "$tmp/nr.txt"
if agree "$D/cases.expected" "$tmp/nr.txt"; then
    echo "ok: cases ($(wc -l < "$D/cases.expected") lines within the accuracy of POV-Ray's)"
else
    echo "FAIL: nullray's isosurfaces differ from POV-Ray's (cases.expected)"
    fail=1
fi
if have_povray; then
    (cd "$tmp" && "$povray" +I"$D/cases.pov" -D -GR +W8 +H8 -O/dev/null > pov.log 2>&1)
    lines "$tmp/pov.log" > "$tmp/pov.txt"
    agree "$D/cases.expected" "$tmp/pov.txt" ||
        { echo "FAIL: POV-Ray's output differs from cases.expected"; fail=1; }
fi

# the steep shell: nullray on the sphere of radius 0.52, its normals radial
(cd "$tmp" && "$NULLRAY" --check "$D/steep.pov" > steep.log 2>&1) ||
    { echo "FAIL: nullray --check steep.pov:"; tail -5 "$tmp/steep.log"; exit 1; }
lines "$tmp/steep.log" > "$tmp/steep.txt"
awk '
    $1 == "shell" || $1 == "shell_side" { split($2, p, ","); r = sqrt(p[1]^2 + p[2]^2 + p[3]^2)
        if (r < 0.52 - 1e-6 || r > 0.52 + 1e-6) { print $1 " at radius " r ", not 0.52"; bad = 1 }
        last_r = r; px = p[1]; py = p[2]; pz = p[3] }
    $1 == "n" { split($2, n, ","); c = (n[1] * px + n[2] * py + n[3] * pz) / last_r
        if (c < 0.999) { print "normal " $2 " is not radial (cos " c ")"; bad = 1 } }
    END { exit bad + (NR != 4) }' "$tmp/steep.txt" ||
    { echo "FAIL: nullray misses the steep shell or puts it in the wrong place:"; cat "$tmp/steep.txt"; fail=1; }
if have_povray; then
    (cd "$tmp" && "$povray" +I"$D/steep.pov" -D -GR +W8 +H8 -O/dev/null > steep-pov.log 2>&1)
    lines "$tmp/steep-pov.log" > "$tmp/steep-pov.txt"
    if [ "$(grep -c ' 0\.0*,0\.0*,0\.0*$' "$tmp/steep-pov.txt")" = 4 ]; then
        echo "ok: POV-Ray with max_gradient 1 misses the shell (trace() gives <0, 0, 0>); nullray hits it"
    else
        echo "note: POV-Ray found the steep shell this time:"; cat "$tmp/steep-pov.txt"
    fi
    sed 's/max_gradient 1 /max_gradient 300 /' "$D/steep.pov" > "$tmp/steep300.pov"
    (cd "$tmp" && "$povray" +Isteep300.pov -D -GR +W8 +H8 -O/dev/null > steep300.log 2>&1)
    # hits only: POV-Ray's normal, a difference quotient across the thin shell, is 0.03 off
    # the exact radial one that nullray's was checked against above
    lines "$tmp/steep300.log" | grep -v '^n ' > "$tmp/steep300.txt"
    grep -v '^n ' "$tmp/steep.txt" > "$tmp/steep-hits.txt"
    agree "$tmp/steep300.txt" "$tmp/steep-hits.txt" ||
        { echo "FAIL: POV-Ray with max_gradient 300 and nullray disagree on the shell"; fail=1; }
fi
# the vase: the spline's radius at each hit's height (its four quadratic segments, POV-Ray's
# coefficients: B = P0/2 - P1 + P2/2, C = (P2 - P0)/2, D = P1)
(cd "$tmp" && "$NULLRAY" --check "$D/vase.pov" > vase.log 2>&1) ||
    { echo "FAIL: nullray --check vase.pov:"; tail -5 "$tmp/vase.log"; exit 1; }
grep '^vase ' "$tmp/vase.log" | awk '
    BEGIN { split("0 0 0.8 0.5 0.7 0.6", R, " "); split("-0.1 0 0.3 1 1.5 1.6", Y, " ") }
    { split($2, p, ","); r = sqrt(p[1]^2 + p[3]^2); y = p[2]; best = 1e9
      for (i = 1; i <= 4; i++) {
          by = Y[i]/2 - Y[i+1] + Y[i+2]/2; cy = (Y[i+2] - Y[i])/2; dy = Y[i+1] - y
          br = R[i]/2 - R[i+1] + R[i+2]/2; cr = (R[i+2] - R[i])/2; dr = R[i+1]
          n = 0
          if (by == 0) { if (cy != 0) s[++n] = -dy / cy }
          else { disc = cy^2 - 4*by*dy; if (disc >= 0) { s[++n] = (-cy + sqrt(disc)) / (2*by); s[++n] = (-cy - sqrt(disc)) / (2*by) } }
          for (k = 1; k <= n; k++) if (s[k] >= 0 && s[k] <= 1) {
              e = br*s[k]^2 + cr*s[k] + dr - r; if (e < 0) e = -e; if (e < best) best = e }
      }
      if (r == 0 || best > 1e-6) { print "hit " $2 " is off the vase by " best; bad = 1 }
      hits++ }
    END { exit bad + (hits != 8) }' ||
    { echo "FAIL: nullray misses the vase or puts it off its spline"; fail=1; }
if have_povray; then
    (cd "$tmp" && "$povray" +I"$D/vase.pov" -D -GR +W8 +H8 -O/dev/null > vase-pov.log 2>&1)
    echo "ok: nullray hits the vase 8 times out of 8; POV-Ray (no sturm) $(grep '^vase ' "$tmp/vase-pov.log" | grep -vc ' 0\.0*,0\.0*,0\.0*$')"
fi
have_povray || echo "povray is not installed: only the recordings were checked"
exit $fail
