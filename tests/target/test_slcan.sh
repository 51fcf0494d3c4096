#!/bin/sh
# test_slcan.sh BUILD - the Cortex-M4F image behind an SLCAN line
# (hal/cortex_m/slcan_app.c: tow_app on the daemon's loop, SLCAN on the
# CMSDK UART0) in qemu-system-arm -M mps2-an386, its UART0 on a
# pseudo-terminal; the host python-can's slcan bus (tests/target/slcan_host.py)
# playing the vcan scenario's inputs (tests/vm/main.scn, 34 s) in real time.
# Checked as the daemon on vcan is (tests/vm/check_vcan.py's rule): every
# advisory set the target sent equals towreplay's for the inputs in effect,
# value for value, away from the inputs' steps; the sets at the configured
# 10 Hz; message codes without a gap; the target's counters (semihosting)
# after the host's C: every line taken, none refused but python-can's C
# before its S6 and its second O, no byte lost, no set dropped once the host
# opened the channel (the sets before it fail whole, as the daemon's with
# its link down).
B=${1:-build}
t=$(mktemp -d); q=
trap '[ -n "$q" ] && kill $q 2>/dev/null; rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
make -s "$B/target/slcan.elf" || fail "the image did not build"
sh tests/vm/vm_data.sh "$B" || exit 1
qemu-system-arm -M mps2-an386 -display none -monitor none -semihosting -kernel "$B/target/slcan.elf" -serial pty \
    > "$t/q.out" 2> "$t/q.err" &
q=$!
for i in $(seq 50); do grep -q "waiting for the host" "$t/q.err" 2>/dev/null && break; sleep 0.1; done
pty=$(grep -o "/dev/pts/[0-9]*" "$t/q.out" "$t/q.err" | head -1 | cut -d: -f2)
[ -c "$pty" ] || { cat "$t/q.out" "$t/q.err"; fail "no pty from QEMU"; }
/usr/bin/python3 tests/target/slcan_host.py "$pty" "$B/vm/main.log" "$t/line.log" || fail "the host side failed"
for i in $(seq 30); do grep -q "^slcan: lines" "$t/q.err" && break; sleep 0.1; done
kill $q; q=
grep "^slcan: lines" "$t/q.err" || { cat "$t/q.err"; fail "no counters from the target after the host's C"; }
/usr/bin/python3 - "$t/line.log" "$t/q.err" "$B/bin/towreplay" "$B/vm/test.ini" <<'PY'
import re, sys
sys.path.insert(0, "tests/vm")
import check_vcan as cv
line, qerr, replay, config = sys.argv[1:5]
ev = cv.parse(line)
inp = [e for e in ev if " slcan0 " in e[3]]
out = [e for e in ev if " target " in e[3]]
sets = cv.sets_of(out)
cnt = dict((k, int(v)) for k, v in re.findall(r"(\w+) (\d+)", open(qerr).read().split("slcan: lines", 1)[1].splitlines()[0]))
cnt["lines"] = int(re.search(r"slcan: lines (\d+)", open(qerr).read()).group(1))
errs = []
tas = [e for e in inp if e[1] == 0x13C]
cmp_sets = [s for s in sets if inp[0][0] < s[0][0] < tas[-1][0] + 0.05]  # while the airspeed flows (then INVALID)
compared, mism, skipped = cv.against_replay(cmp_sets, [e for e in inp if e[0] <= tas[-1][0]], replay, config, "target")
if compared < 150 or mism:
    errs.append("sets against towreplay: %d compared, %d mismatched" % (compared, mism))
span = sets[-1][0][0] - sets[0][0][0]
cmd = [s[3][2][7] for s in sets]  # the command, the status word's low byte
extra = sum(1 for a, b in zip(cmd, cmd[1:]) if a != b)  # a changed command is sent at once, off the schedule
if abs(len(sets) - (10 * span + 1)) > 1 + extra:  # check_vcan.py's rule for the daemon
    errs.append("%d sets over %.2f s with %d changes of command: not 10 Hz" % (len(sets), span, extra))
codes = [s[0][2][3] for s in sets]
gaps = sum(1 for a, b in zip(codes, codes[1:]) if (a + 1) % 256 != b)
if gaps:
    errs.append("%d gaps in the message codes" % gaps)
if len(out) != 7 * len(sets):
    errs.append("%d advisory frames are not whole sets (%d)" % (len(out), len(sets)))
if (cnt["frames"] != len(inp) or cnt["malformed"] or cnt["overflows"] or cnt["rx_overruns"] or cnt["dropped"]
        or cnt["closed"] != 7 * cnt["failed"]):
    errs.append("the target's counters %s, the host sent %d frames" % (cnt, len(inp)))
if cnt["refused"] != 2:  # python-can's C before its S6, and its second O
    errs.append("refused %d lines, want 2 (python-can's C before S6 and its second O)" % cnt["refused"])
if errs:
    sys.exit("FAIL: " + "; ".join(errs))
print("target over SLCAN: %d input frames in, %d sets out at 10 Hz (%.2f s, %d changes of command), codes without a gap; %d sets equal "
      "towreplay's value for value (%d near input steps skipped); the target counted %d lines, %d frames, none "
      "malformed, no byte lost, no set dropped; its deepest transmit queue %d bytes"
      % (len(inp), len(sets), span, extra, compared, skipped, cnt["lines"], cnt["frames"], cnt["max_txq"]))
PY
