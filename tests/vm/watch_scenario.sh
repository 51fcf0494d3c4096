#!/bin/sh
# watch_scenario.sh OUTDIR - in the test VM (tow.mode=watch;
# tests/vm/test_watch.sh): towadvd with the damping watch on vcan0
# (/data/watch.ini), towsim's low-damping flight (/data/watch.log: the
# body IMU at 50 Hz, tension, length and air data) played onto vcan0 by
# canplayer in real time, candump's log of everything into OUTDIR/all.log,
# towadvd's stderr into OUTDIR/towadvd.log, what only the shell sees into
# OUTDIR/results.txt.
OUT=$1
res() { echo "$*" >> "$OUT/results.txt"; }
: > "$OUT/results.txt"
ip link add dev vcan0 type vcan && ip link set vcan0 up || res "VCAN FAIL"
( cd "$OUT" && candump -L vcan0 > all.log 2> candump.err ) &
rec=$!
towadvd --iface vcan0 --config /data/watch.ini 2> "$OUT/towadvd.log" &
adv=$!
sleep 1
canplayer -I /data/watch.log vcan0=can0 || res "CANPLAYER FAIL"
sleep 1
kill $adv; wait $adv; res "TOWADVD EXIT $?"
kill $rec
res "DONE"
