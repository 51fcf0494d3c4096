"""check_slcan.py LOG QEMU_STDERR REPLAY CONFIG REFUSED WHO MALFORMED - judge the
Cortex-M4F image's run behind an SLCAN line (tests/target/test_slcan.sh):
LOG a candump -L log of the line's host (the inputs it sent, the advisory
frames it received), QEMU_STDERR the image's semihosted counters after the
host's C, REFUSED the lines the host's set-up must have had refused, WHO
the host (for the message), MALFORMED the malformed lines it sent. The sets by tests/vm/check_vcan.py's rules:
value for value against towreplay away from the inputs' steps, the rate
within one and the changes of command, message codes without a gap."""
import re, sys
sys.path.insert(0, "tests/vm")
import check_vcan as cv
line, qerr, replay, config, refused, who, malformed = sys.argv[1:8]
ev = cv.parse(line)
inp = [e for e in ev if e[1] in cv.INPUTS]
out = [e for e in ev if e[1] in cv.OUTS]
sets = cv.sets_of(out)
report = [l for l in open(qerr).read().splitlines() if l.startswith("slcan: lines ")][0]  # slcan_app.c's, the first C
cnt = dict((k, int(v)) for k, v in re.findall(r"(\w+) (\d+)", report))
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
if cv.cut_at_ends(out, sets) is None:  # a set cut at the log's ends is the recorder's, not the target's
    errs.append("%d advisory frames are not whole sets (%d)" % (len(out), len(sets)))
if (cnt["frames"] != len(inp) or cnt["malformed"] != int(malformed) or cnt["overflows"] or cnt["rx_overruns"] or cnt["dropped"]
        or cnt["closed"] != len(cv.OUTS) * cnt["failed"]):
    errs.append("the target's counters %s, the host sent %d frames" % (cnt, len(inp)))
if cnt["refused"] != int(refused):  # the host's C while closed (python-can's, slcand -c's), python-can's second O
    errs.append("refused %d lines, want %s" % (cnt["refused"], refused))
if errs:
    sys.exit("FAIL: " + "; ".join(errs))
print("target over SLCAN, %s: %d input frames in, %d sets out at 10 Hz (%.2f s, %d changes of command), codes without a gap; %d sets equal "
      "towreplay's value for value (%d near input steps skipped); the target counted %d lines, %d frames, %d "
      "malformed (as sent), no byte lost, no set dropped; its deepest transmit queue %d bytes"
      % (who, len(inp), len(sets), span, extra, compared, skipped, cnt["lines"], cnt["frames"], cnt["malformed"],
         cnt["max_txq"]))
