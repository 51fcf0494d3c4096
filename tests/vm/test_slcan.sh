#!/bin/sh
# test_slcan.sh BUILD - the SLCAN adapter's codec (hal/tow_slcan.c) behind
# Linux's own SLCAN host: Debian's kernel in QEMU (the vcan VM's, booted
# with tow.mode=slcan) attaches its second serial port with can-utils'
# slcand as slcan0, whose other end is tests/host/slcan_node on this
# machine (QEMU's chardev socket). Checked: slcand's set-up reaches the
# codec (500 kbit/s, opened); every frame cansend and cangen put on slcan0
# (11- and 29-bit, data and remote, DLC 0-8, 307 in all) decoded exactly as
# sent, and every answer of the node's bus (the frame, its id one higher)
# on slcan0 exactly; no line malformed, only slcand's first C refused (the
# adapter is closed then, as the protocol has it); slcan0's own counters.
set -u
B=${1:-build}
V=$B/vm
sh tests/vm/vm_data.sh "$B" && sh tests/vm/build_initramfs.sh "$B" amd64 > /dev/null || exit 1
t=$(mktemp -d); node=
trap '[ -n "$node" ] && kill $node 2>/dev/null; rm -rf "$t"' EXIT
O=$V/slcan-out; rm -rf "$O"; mkdir -p "$O"
"$B/tests/slcan_node" --seconds 400 --listen "$t/sl.sock" --record "$O/node.txt" > "$O/node.out" 2> "$O/node.err" &
node=$!
for i in $(seq 50); do [ -S "$t/sl.sock" ] && break; sleep 0.1; done
[ -S "$t/sl.sock" ] || { cat "$O/node.err"; echo "FAIL: slcan_node did not listen"; exit 1; }
start=$(date +%s)
echo "booting $(cat "$V/kernel.txt") in QEMU with the adapter on its second serial port"
timeout 400 qemu-system-x86_64 -m 512 -smp 1 -display none -no-reboot -monitor none \
    -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" -serial stdio \
    -chardev socket,id=sl,path="$t/sl.sock" -serial chardev:sl \
    -append "console=ttyS0 quiet panic=-1 loglevel=3 tow.mode=slcan" > "$V/slcan-console.log" 2>&1
echo "VM ran $(( $(date +%s) - start )) s"
wait $node; node=
sh tests/vm/vm_files.sh "$V/slcan-console.log" "$O"
[ -s "$O/results.txt" ] || { echo "FAIL: no results from the VM:"; tail -30 "$V/slcan-console.log"; exit 1; }
/usr/bin/python3 - "$O" <<'PY'
import collections, json, re, sys
o = sys.argv[1]
res = open(o + "/results.txt").read().split("\n")
node = json.loads(open(o + "/node.out").read().splitlines()[-1])
dec = open(o + "/node.txt").read().split()
log = [l.split()[2] for l in open(o + "/slcan.log") if l.strip()]
def up(f):  # the node's answer: the id one higher (the kind's last id wraps)
    i, d = f.split("#", 1)
    n = (int(i, 16) + 1) % (1 << (29 if len(i) == 8 else 11))
    return ("%08X" if len(i) == 8 else "%03X") % n + "#" + d
def norm(f):  # candump's remote frame: "ID#R" then its length, none for 0
    i, d = f.split("#", 1)
    return i.upper() + "#" + ("R0" if d.upper() == "R" else d.upper())
log = [norm(f) for f in log]
errs = []
for want in ("SLCAN0 UP", "DONE"):
    if want not in res:
        errs.append("the VM says %s" % res)
if any(r.startswith(("CANSEND FAIL", "CANGEN FAIL", "SLCAND FAIL")) for r in res):
    errs.append("the VM: %s" % [r for r in res if "FAIL" in r])
if len(dec) != 307:
    errs.append("the node decoded %d frames, the VM sent 307" % len(dec))
# slcan0's log holds what was sent (its local echo) and the node's answers: together exactly dec and up(dec)
want = collections.Counter(dec) + collections.Counter(up(f) for f in dec)
got = collections.Counter(log)
if got != want:
    errs.append("slcan0's frames are not the sent ones and their answers: missing %s, extra %s"
                % (list((want - got).elements())[:5], list((got - want).elements())[:5]))
fixed = ["123#1122334455667788", "000#", "7FF#FF", "1ABCDEF0#0102030405060708", "00000001#", "123#R0", "1FFFFFFF#R5"]
if dec[:7] != fixed:
    errs.append("the node decoded %s first, cansend sent %s" % (dec[:7], fixed))
if node["bitrate_bps"] != 500000 or node["opens"] < 1 or node["frames"] != 307 or node["echoed"] != 307:
    errs.append("the node: %s" % node)
if node["malformed"] or node["overflows"] or node["refused"] != 1:
    errs.append("the node refused lines the kernel sent (want one: slcand -c's C before its O): %s" % node)
stat = {r.split()[1]: int(r.split()[2]) for r in res if r.startswith("STAT ")}
if stat.get("tx_packets") != 307 or stat.get("rx_packets") != 307 or any(
        stat.get(k) for k in ("tx_errors", "rx_errors", "rx_dropped", "rx_over_errors")):
    errs.append("slcan0's counters: %s; want 307 sent, 307 received, no errors" % stat)
if errs:
    sys.exit("FAIL: " + "; ".join(errs))
print("Linux's slcan (slcand -o -c -s6) to hal/tow_slcan.c: %d lines, 500 kbit/s, opened %d (slcand's C before it "
      "refused, as closed); 307 frames (11/29-bit, data and remote, DLC 0-8) decoded exactly, their 307 answers on "
      "slcan0 exactly; slcan0 counted 307 out, 307 in, no errors" % (node["lines"], node["opens"]))
PY
