#!/usr/bin/env bash
# t24-paraview: ParaView 5.11's readers on the demo result (decks/demo.ini run
# by ppcz-run): tests/driver/paraview_check.py, run by pvpython headless,
# compares every bulk and cohesive cell's corners with /mesh, the frames'
# times and blocks, warps by U and renders a PNG.  The XDMF is opened by a
# path relative to the results' folder, by one through another folder and by
# an absolute one.  Without pvpython the test is skipped with a message (its
# summary counts nothing as passed); without a display it renders under
# xvfb-run, and without that it checks all but the picture.
# The make rule installs a copy into $(BUILD)/tests/driver/ with the folders filled in.
set -u
build=${1:-@BUILD@}
srcdir=${2:-@SRCDIR@}
check=$srcdir/tests/driver/paraview_check.py
if ! command -v pvpython >/dev/null; then
    echo "SKIP t24-paraview: pvpython not found (ParaView is not installed; scripts/install-deps installs it)"
    echo "0 passed, 0 failed"
    exit 0
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/t24-paraview.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/demo"
passed=0; failed=0
if "$build/bin/ppcz-prep" "$srcdir/decks/demo.ini" -o "$work/demo/demo.inp" >"$work/prep.log" 2>&1 &&
   "$build/bin/ppcz-run" "$work/demo/demo.inp" -o "$work/demo/demo.h5" >"$work/run.log" 2>&1; then
    passed=$((passed + 1)); echo "ok   the demo result: ppcz-prep decks/demo.ini, ppcz-run"
else
    failed=$((failed + 1)); echo "FAIL the demo result:"; tail -n 5 "$work/prep.log" "$work/run.log"
    echo "$passed passed, $failed failed"; exit 1
fi
pv=(pvpython --force-offscreen-rendering)
png=$work/demo.png
if [ -z "${DISPLAY:-}" ]; then
    if command -v xvfb-run >/dev/null; then
        # -a takes the first free display from -n on; a start of its own
        # keeps two runs at once (two builds' checks) off the same display
        pv=(xvfb-run -a -n $((100 + $$ % 800)) "${pv[@]}")
    else
        echo "SKIP t24-paraview: the picture (no DISPLAY and no xvfb-run; scripts/install-deps installs xvfb)"
        png=-
    fi
fi
# label, folder to run in, XDMF path as given there, picture or -
run_check() {
    local out rc line
    out=$(cd "$2" && "${pv[@]}" "$check" "$work/demo/demo.h5" "$3" "$4" 2>&1); rc=$?
    # Xvfb not serving under a heavy load is the harness's failure, not
    # ParaView's or ours: twice more, each on a display of its own, after a pause
    local tries=1
    while [ $rc != 0 ] && [ $tries -lt 3 ] && [ "${pv[0]}" = xvfb-run ] &&
          printf '%s\n' "$out" | grep -q "bad X server connection"; do
        echo "     [$1] the X server did not answer (Xvfb under load): once more"
        tries=$((tries + 1))
        pv[3]=$((${pv[3]} + 1))
        sleep 2
        out=$(cd "$2" && "${pv[@]}" "$check" "$work/demo/demo.h5" "$3" "$4" 2>&1); rc=$?
    done
    printf "%s\n" "$out" | grep -E "^(ok|FAIL) " | sed -E "s#^(ok  |FAIL) #\1 [$1] #"
    line=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    if [ -z "$line" ] || [ $rc != 0 ]; then
        [ -z "$line" ] && printf '%s\n' "$out" | grep -v '^ *[0-9]* *0x' | tail -n 15
        failed=$((failed + 1)); echo "FAIL [$1] pvpython exit $rc"
    fi
    [ -n "$line" ] && { passed=$((passed + ${line%% passed*})); f=${line#*, }; failed=$((failed + ${f%% failed*})); }
}
run_check "./demo.xdmf" "$work/demo" ./demo.xdmf "$png"
run_check "demo/demo.xdmf" "$work" demo/demo.xdmf -
run_check "absolute" / "$work/demo/demo.xdmf" -
[ "$png" != - ] && [ -s "$png" ] && echo "     picture: $(stat -c %s "$png") bytes"
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
