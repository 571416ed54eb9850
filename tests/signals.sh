#!/bin/sh
# signals.sh: SIGINT and SIGTERM sent to a real render (scenes/cloud.nsc, asked for a million
# samples a pixel, so it is still rendering when the signal comes):
#   - SIGINT once passes are done (a --report-every line seen): exit status 130, the image
#     so far written and readable (every pixel finite), stderr says how many samples;
#   - SIGTERM likewise: 143;
#   - SIGINT twice during a long first pass (1600x1200): the second ends the process at once,
#     status 130, "stopped at once" said, and no image file (nor a partial one) left behind;
#   - a full disk, simulated by a file size limit (ulimit -f): SIGXFSZ is ignored, so the write
#     fails with an error instead of killing the process: exit status 1, the reason on stderr,
#     the previous output untouched and no temporary file left.
set -u
fail=0
S="$top_srcdir/scenes/cloud.nsc"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nullray-signals.XXXXXX") && cd "$tmp" || exit 99

# wait_for FILE TEXT: up to 20 s for TEXT to appear in FILE
wait_for() {
    i=0
    while [ $i -lt 200 ]; do
        grep -q "$2" "$1" 2> /dev/null && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}

for sig in INT TERM; do
    want=$([ $sig = INT ] && echo 130 || echo 143)
    "$NULLRAY" "$S" -W 48 -H 36 -s 1000000 -o $sig.exr --report-every 0.2 > $sig.out 2> $sig.log &
    pid=$!
    wait_for $sig.out "spp=" || { echo "FAIL: SIG$sig: the render never reported a pass"; fail=1; }
    kill -$sig $pid
    wait $pid
    st=$?
    if [ $st -ne $want ]; then
        echo "FAIL: SIG$sig: exit status $st, expected $want"; cat $sig.log; fail=1
    elif ! grep -q "after [0-9]* samples per pixel: the image so far is in $sig.exr" $sig.log; then
        echo "FAIL: SIG$sig: stderr does not say what was written:"; cat $sig.log; fail=1
    elif ! "$NULLRAY" compare $sig.exr $sig.exr > /dev/null; then
        echo "FAIL: SIG$sig: the image so far is not a readable, finite EXR"; fail=1
    else
        echo "ok: SIG$sig: status $st, $(grep -o 'after [0-9]* samples per pixel' $sig.log)"
    fi
done

"$NULLRAY" "$S" -W 1600 -H 1200 -s 1000000 -o twice.exr 2> twice.log &
pid=$!
sleep 0.5
kill -INT $pid
wait_for twice.log "interrupted (SIGINT)" || { echo "FAIL: the first SIGINT was not taken"; fail=1; }
kill -INT $pid
wait $pid
st=$?
if [ $st -ne 130 ] || ! grep -q "stopped at once" twice.log || ls twice.exr* > /dev/null 2>&1; then
    echo "FAIL: two SIGINTs: status $st (expected 130), and:"; cat twice.log; ls -la; fail=1
else
    echo "ok: two SIGINTs stop at once, no file left"
fi
# a file size limit of 16 KiB against an EXR of 256 x 256 (about 800 KB)
printf 'an earlier render\n' > full.exr
(
    ulimit -f 16
    "$NULLRAY" "$S" -W 256 -H 256 -s 1 -q -o full.exr 2> full.log
)
st=$?
if [ $st -ne 1 ] || [ "$(cat full.exr)" != "an earlier render" ] || ls .full.exr.* > /dev/null 2>&1 ||
    ! grep -q "cannot write" full.log; then
    echo "FAIL: a write past the file size limit: status $st (expected 1), and:"; cat full.log; ls -la
    fail=1
else
    echo "ok: a write past the file size limit fails cleanly: $(head -c 100 full.log)"
fi
exit $fail
