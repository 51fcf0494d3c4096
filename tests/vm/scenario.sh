#!/bin/sh
# scenario.sh IFACE OUTDIR BINDIR DATADIR [DAEMON_IFACE] - the vcan integration
# scenario, the same inside the test VM and on a host with vcan; with
# DAEMON_IFACE (a second controller on the same bus: the Kvaser PCI VM)
# towadvd, towview and the link's outage are there, every other node on IFACE. Writes into OUTDIR:
# all.log (candump -l of everything on IFACE: inputs, advisories, markers),
# towadvd.log (its stderr), results.txt (what only the shell can see).
# Markers are frames of id 7E0.. sent with cansend, so the checker sees in
# the one log when each phase began.
IF=$1; OUT=$2; BIN=$3; DATA=$4; D=${5:-$1}
mark() { cansend "$IF" "$1#00"; }
# curl where there is one, else busybox's wget (the arm64 VM has no curl)
if command -v curl > /dev/null 2>&1; then
    fetch() { curl -s "$1"; }
    stream() { curl -s -N --max-time "$2" "$1"; }
else
    fetch() { wget -q -O - "$1"; }
    stream() { timeout "$2" wget -q -O - "$1"; }
fi
res() { echo "$*" >> "$OUT/results.txt"; }
: > "$OUT/results.txt"

# cansend / candump interoperate with a documented id
candump -L -n 1 "$IF,13C:7FF" > "$OUT/interop.txt" &
cp=$!; sleep 0.3
cansend "$IF" 13C#0A02000042200000
wait $cp
if grep -q "^([0-9]*\.[0-9]*) $IF 13C#0A02000042200000$" "$OUT/interop.txt"; then res "INTEROP OK"; else res "INTEROP FAIL $(cat "$OUT/interop.txt")"; fi

# the recorder hears our ids only (kernel filters), so a flood of other ids
# cannot overflow its queue: outputs C8-CF, markers 7E0-7EF, the inputs
REC="$IF,0C8:7F8,0D0:7FE,7E0:7F0,13C:7FF,144:7FF,146:7FF,42E:7FF,708:7FC"
( cd "$OUT" && candump -L -s 0 "$REC" > all.log 2> candump.err ) &
cdpid=$!
sleep 0.3
"$BIN/towadvd" --iface "$D" --config "$DATA/test.ini" 2> "$OUT/towadvd.log" &
dpid=$!
sleep 0.5
# the display on the same bus, read with curl (or wget); killed and restarted mid-flight
view() { "$BIN/towview" --iface "$D" --http 127.0.0.1:8080 --config "$DATA/test.ini" --share "$DATA/web" \
    --chartjs "$DATA/chart.min.js" 2>> "$OUT/towview.log" & echo $! > "$OUT/towview.pid"; }
view
(
    sleep 4
    stream http://127.0.0.1:8080/events 5 > "$OUT/events.txt"
    for i in 1 2 3 4 5 6; do fetch http://127.0.0.1:8080/api/state >> "$OUT/state.txt"; echo >> "$OUT/state.txt"; sleep 0.5; done
    mark 7EA
    kill -9 "$(cat "$OUT/towview.pid")"
    sleep 3
    view
    sleep 1
    mark 7EB
    fetch http://127.0.0.1:8080/api/state > "$OUT/state_after.txt"; echo >> "$OUT/state_after.txt"
) &
mark 7E5                               # main replay starts
canplayer -I "$DATA/main.log" "$IF=can0"
mark 7E6                               # main replay done
sleep 0.5

# the interface goes down and comes back
mark 7E0
ip link set "$D" down
sleep 1
ip link set "$D" up
# candump of this can-utils exits on ENETDOWN: start it again before the marker
if ! kill -0 $cdpid 2>/dev/null; then
    res "candump exited on link down (restarted)"
    ( cd "$OUT" && candump -L -s 0 "$REC" >> all.log 2>> candump.err ) &
    cdpid=$!
    sleep 0.3
fi
mark 7E1
sleep 1.5

# a flood of unrelated frames: the advisory rate must hold
mark 7E2
cangen "$IF" -I 555 -L 8 -D i -g 0 -i -n 200000 2>/dev/null
mark 7E3
res "FLOOD 200000 frames of id 555"
sleep 0.5

# malformed frames: wrong DLC, wrong data type, NaN, repeated message code, service code
mark 7E4
cansend "$IF" 13C#0A020000
cansend "$IF" 13C#0A04000100000028
cansend "$IF" 13C#0A0200107FC00000
cansend "$IF" 708#0A02002042F00000
cansend "$IF" 708#0A02002042F00000
cansend "$IF" 13C#0A02052142200000
sleep 0.6
mark 7E7

# the cable parts (tension 2 % of the body's weight at 3 s of this log)
mark 7E8
canplayer -I "$DATA/parted.log" "$IF=can0"
sleep 0.3
mark 7E9

# a second node (11) sending airspeed beside node 10: a conflict, which the
# daemon logs once however many frames come (checked in towadvd.log)
for c in 30 31 32 33 34; do
    cansend "$IF" "13C#0A0200${c}42700000"
    cansend "$IF" "13C#0B0200${c}420C0000"
    sleep 0.05
done
sleep 0.3

kill "$(cat "$OUT/towview.pid")" 2>/dev/null
if kill -0 $dpid 2>/dev/null; then res "DAEMON ALIVE"; else res "DAEMON DEAD"; fi
kill -USR1 $dpid; sleep 0.2
kill -TERM $dpid
wait $dpid
res "DAEMON EXIT $?"
sleep 0.3
# a daemon whose wire table has one bit flipped (node-ID 0x51): INVALID sets
# with flag 20 throughout, and the failure logged once
"$BIN/towadvd_flip" --iface "$D" --config "$DATA/test.ini" --node-id 0x51 2> "$OUT/towadvd_flip.log" &
fpid=$!
for c in 40 41 42 43 44 45 46 47 48 49; do
    cansend "$IF" "13C#0A0200${c}42700000"; cansend "$IF" "708#0A0200${c}42A00000"; sleep 0.15
done
kill -TERM $fpid; wait $fpid
res "FLIP EXIT $?"
sleep 0.3
kill $cdpid 2>/dev/null; wait $cdpid 2>/dev/null

# ---- systemd's side of towadvd, stood in for, on a bus of its own ----
# (vcan1): READY and watchdog pings to a notify socket, SIGHUP with a good
# config (rate 10 -> 20 Hz) and with a bad one, SIGSTOP stopping the pings
H=${IF}h
ip link add dev "$H" type vcan && ip link set "$H" up
"$BIN/notify_listen" /tmp/notify > "$OUT/notify.txt" &
nlp=$!
cp "$DATA/test.ini" /tmp/hup.ini
( cd "$OUT" && candump -L -s 0 "$H,0C8:7F8,0D0:7FE,7E0:7F0" > hup.log 2> /dev/null ) &
hcd=$!
sleep 0.3
NOTIFY_SOCKET=/tmp/notify WATCHDOG_USEC=1000000 "$BIN/towadvd" --iface "$H" --config /tmp/hup.ini \
    2> "$OUT/towadvd_hup.log" &
hp=$!
canplayer -I "$DATA/main.log" "$H=can0" &
hpl=$!
sleep 3
sed 's/^rate_hz = .*/rate_hz = 20/' "$DATA/test.ini" > /tmp/hup.ini
cansend "$H" 7E8#00; kill -HUP $hp
sleep 3
sed 's/^margin = .*/margin = banana/' "$DATA/test.ini" > /tmp/hup.ini
cansend "$H" 7E9#00; kill -HUP $hp
sleep 3
# the mark once the stop has landed (state T): a ping sent before it is
# then received before the mark, whatever the emulated machine's delays
kill -STOP $hp
i=0
while [ $i -lt 200 ] && ! grep -q '^[0-9]* ([^)]*) T' /proc/$hp/stat; do sleep 0.01; i=$((i + 1)); done
"$BIN/notify_listen" --send /tmp/notify "MARK STOP"
sleep 2.5
"$BIN/notify_listen" --send /tmp/notify "MARK CONT"; kill -CONT $hp
sleep 1.5
kill -TERM $hp; wait $hp
res "HUP EXIT $?"
kill $hpl 2>/dev/null; sleep 0.3
kill $hcd $nlp 2>/dev/null
res "DONE"
