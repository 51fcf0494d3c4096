#!/bin/sh
# bench_slcan.sh BUILD - Thumb-2 instructions per received frame and per
# advisory set on the Cortex-M4F, counted by the emulator: the bench image
# (hal/cortex_m/slcan_bench.c: the vcan scenario's first 600 input frames,
# each SLCAN line taken byte by byte then tow_app_rx; each 100 ms a set,
# tow_app_tick and its lines encoded) under qemu-system-arm -singlestep -d
# exec,nochain (one trace line per instruction executed), the lines between
# the marker functions counted (tests/target/trace_count.py). Prints the
# counts and what they are at 168 MHz and 1-2 cycles an instruction.
set -eu
B=${1:-build}
sh tests/vm/vm_data.sh "$B"
make -s "$B/target/slcan_bench.elf"
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
qemu-system-arm -M mps2-an386 -display none -monitor none -semihosting -singlestep -d exec,nochain -D "$t/trace" \
    -kernel "$B/target/slcan_bench.elf" > "$t/out" 2>&1
grep -q "slcan bench: frames 600 sets" "$t/out" || { cat "$t/out"; echo "FAIL: the bench image"; exit 1; }
fits=$(sed -n 's/^watch bench: samples 6000 fits \([0-9]*\)$/\1/p' "$t/out")
[ "${fits:-0}" -ge 9 ] || { cat "$t/out"; echo "FAIL: the watch bench made no fit set"; exit 1; }
/usr/bin/python3 tests/target/trace_count.py "$t/trace" mark_rx_begin:mark_rx_end mark_set_begin:mark_set_end \
    mark_watch_begin:mark_watch_end --json > "$t/counts.json"
/usr/bin/python3 - "$t/counts.json" "$fits" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
rx, st, wa = c["mark_rx_begin"], c["mark_set_begin"], c["mark_watch_begin"]
if rx["times"] != 600 or st["times"] < 80 or wa["times"] != 6000:
    sys.exit("FAIL: %d frames, %d sets and %d watch samples counted" % (rx["times"], st["times"], wa["times"]))
us = lambda n: "%.1f-%.1f us" % (n / 168.0, 2 * n / 168.0)
print("Thumb-2 instructions (qemu-system-arm -singlestep -d exec), the vcan scenario's first 600 frames:")
print("  per received frame (its 22-byte SLCAN line and tow_app_rx): median %d (%d-%d), %s at 168 MHz"
      % (rx["median"], rx["min"], rx["max"], us(rx["median"])))
print("  per advisory set (tow_app_tick and its 10 lines encoded): median %d (%d-%d, %d sets), %s at 168 MHz"
      % (st["median"], st["min"], st["max"], st["times"], us(st["median"])))
print("  the damping watch per IMU sample (6000 samples, %s fits): median %d, mean %.0f, the most (a fit) %d; "
      "%s at 168 MHz (median), %s (the most)"
      % (sys.argv[2], wa["median"], wa.get("mean", float("nan")), wa["max"], us(wa["median"]), us(wa["max"])))
PY
