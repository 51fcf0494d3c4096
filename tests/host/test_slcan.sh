#!/bin/sh
# test_slcan.sh BUILD - the SLCAN adapter's codec (hal/tow_slcan.c) against a
# real peer: python-can's slcan bus (Debian's python3-can over pyserial, its
# own parser and writer) on a pseudo-terminal whose other side is
# tests/host/slcan_node.c. Checked: python-can's set-up lines (C, S6, O, O)
# give the bit rate and one open, the second O and the first C refused as
# the protocol has it; 3,000 frames of every kind reach the node and come
# back from its bus one id higher, exactly, read by python-can; malformed
# and overlong lines get BEL and are counted, never decoded; python-can's
# C at shutdown closes.
B=${1:-build}
t=$(mktemp -d); trap 'kill $pid 2>/dev/null; rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
/usr/bin/python3 -c "import can, serial" 2>/dev/null || fail "python3-can and python3-serial are needed (tools/install_deps.sh)"
"$B/tests/slcan_node" --seconds 120 > "$t/node.out" &
pid=$!
for i in $(seq 50); do [ -s "$t/node.out" ] && break; sleep 0.1; done
pty=$(head -1 "$t/node.out")
[ -c "$pty" ] || fail "no pty from slcan_node"
/usr/bin/python3 tests/host/slcan_peer.py "$pty" "$t/peer.json" || fail "python-can's side failed"
wait $pid
/usr/bin/python3 - "$t/peer.json" "$t/node.out" <<'PY' || exit 1
import json, sys
peer = json.load(open(sys.argv[1]))
node = json.loads(open(sys.argv[2]).read().splitlines()[1])
errs = []
if peer["sent"] != 3000 or peer["echoed"] != 3000:
    errs.append("python-can sent %d frames, got %d back right: %s" % (peer["sent"], peer["echoed"], peer["bad"]))
if node["frames"] != 3000 or node["echoed"] != 3000:
    errs.append("the node decoded %d frames, sent %d" % (node["frames"], node["echoed"]))
if peer["replies"] != ["\a"] * 6:
    errs.append("the malformed lines' replies: %r, want BEL each" % peer["replies"])
if node["malformed"] != 5 or node["overflows"] != 1:
    errs.append("malformed %d (want 5), overflows %d (want 1)" % (node["malformed"], node["overflows"]))
if node["bitrate_bps"] != 500000 or node["bitrates"] != 1 or node["opens"] != 1 or node["refused"] != 2:
    errs.append("set-up: bit rate %d (%d), opens %d, refused %d; want 500000 (1), 1, 2 (C while closed, O twice)"
                % (node["bitrate_bps"], node["bitrates"], node["opens"], node["refused"]))
if node["closes"] != 1 or node["open"] != 0:
    errs.append("python-can's shutdown did not close (closes %d, open %d)" % (node["closes"], node["open"]))
if errs:
    sys.exit("FAIL: " + "; ".join(errs) + "\nnode: %s" % node)
print("python-can's slcan bus: 3,000 frames (11/29-bit, data/remote, DLC 0-8) there and back exactly; "
      "set-up C S6 O O as the protocol answers it; 5 malformed lines and an overlong one BEL and counted; C at shutdown")
PY
