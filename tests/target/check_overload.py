"""check_overload.py LOG QEMU_STDERR RESULTS CANGEN - judge the overload part
of the Cortex-M4F image's run behind Linux's slcan (tests/vm/slcan_scenario.sh
player's second part): LOG candump -L of slcan0 (the frames sent, as the
kernel loops them back once its queue took them, and the image's sets),
QEMU_STDERR the image's counters at each C (this part's are the second
report less the first), RESULTS the VM's shell's counters, CANGEN
cangen's output (its count of the queue's refusals). Checks:
 1. more frames were offered than the line carried: the kernel refused
    some (cangen's ENOBUFS count), so frames were dropped and counted on
    the host's side;
 2. every frame slcan0 took reached the image whole: the image decoded as
    many frames as candump saw leave (and slcan0's tx_packets), no line
    malformed, no byte lost, no transmit line dropped;
 3. the inputs starved: before the flood no set carries stale_tas or
    stale_cable (flags 0, 1), during it sets do, from a second after it to
    the inputs' last frame none;
 4. the advisory went on: sets through the flood at 10 Hz within one a
    second, whole, message codes without a gap."""
import re
import struct
import sys

sys.path.insert(0, "tests/vm")
import check_vcan as cv  # noqa: E402

log, qerr, results, cangen = sys.argv[1:5]
ev = cv.parse(log)
sent = [e for e in ev if e[1] not in cv.OUTS]
out = [e for e in ev if e[1] in cv.OUTS]
sets = cv.sets_of(out)
reports = [dict((k, int(v)) for k, v in re.findall(r"(\w+) (\d+)", l))
           for l in open(qerr).read().splitlines() if l.startswith("slcan: lines ")]
res = open(results).read()
errs = []
if len(reports) < 2:
    sys.exit("FAIL: %d counter reports from the image, want 2 (one a C)" % len(reports))
d = dict((k, reports[1][k] - reports[0][k]) for k in reports[1])
enobufs = re.findall(r"Counted (\d+) ENOBUFS", open(cangen).read())
refused = int(enobufs[0]) if enobufs else 0
fails = re.findall(r"OVERLOAD INPUT_FAILS (\d+)", res)
tx = re.findall(r"OVERLOAD TX_PACKETS (\d+)", res)
flood = [e for e in sent if e[1] == 0x555]
if not refused or not flood:
    errs.append("no overload: cangen counted %d refusals, %d flood frames left" % (refused, len(flood)))
if d["frames"] != len(sent) or not tx or int(tx[0]) != len(sent):
    errs.append("the image decoded %d frames, %d left slcan0 (candump), tx_packets %s" % (d["frames"], len(sent), tx))
if d["malformed"] or d["overflows"] or d["rx_overruns"] or d["dropped"]:
    errs.append("the image's counters over the overload: %s" % d)
t0, t1 = (flood[0][0], flood[-1][0]) if flood else (0.0, 0.0)


def stale(s):
    return (struct.unpack(">I", s[3][2][4:8])[0] >> 8) & 0x3


first_in = sent[0][0] if sent else 0.0
before = [s for s in sets if first_in + 1.0 < s[0][0] < t0]
during = [s for s in sets if t0 <= s[0][0] <= t1]
last_in = max(e[0] for e in sent if e[1] != 0x555) if sent else 0.0
after = [s for s in sets if t1 + 1.0 < s[0][0] < last_in]  # then the inputs stop, and go stale as they should
if not before or any(stale(s) for s in before):
    errs.append("before the flood: %d sets, %d stale" % (len(before), sum(1 for s in before if stale(s))))
if not any(stale(s) for s in during):
    errs.append("no set stale during the flood (%d sets)" % len(during))
if not after or any(stale(s) for s in after):
    errs.append("after the flood: %d sets, %d stale" % (len(after), sum(1 for s in after if stale(s))))
span = t1 - t0
if abs(len(during) - 10 * span) > 1 + span:
    errs.append("%d sets in the flood's %.2f s: not 10 Hz" % (len(during), span))
codes = [s[0][2][3] for s in sets]
gaps = sum(1 for a, b in zip(codes, codes[1:]) if (a + 1) % 256 != b)
if gaps or cv.cut_at_ends(out, sets) is None:
    errs.append("%d gaps in the message codes, %d frames in %d sets" % (gaps, len(out), len(sets)))
if errs:
    sys.exit("FAIL: overload: " + "; ".join(errs))
print("overload: cangen offered more than the line carries (the kernel refused %d frames, the inputs' cansend %s "
      "times); %d frames left slcan0 (%d of the flood's id 555 in %.2f s), the image decoded all %d, none malformed, "
      "no byte lost; the inputs starved: %d of the %d sets in the flood stale (flags 0-1), none of %d before, none "
      "of %d a second after; the sets at 10 Hz through it, codes without a gap"
      % (refused, fails[0] if fails else "?", len(sent), len(flood), span, d["frames"],
         sum(1 for s in during if stale(s)), len(during), len(before), len(after)))
