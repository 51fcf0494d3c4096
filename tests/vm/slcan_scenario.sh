#!/bin/sh
# slcan_scenario.sh TTY OUTDIR [MODE] - in the test VM: the SLCAN adapter on
# TTY (QEMU's second serial port, its other end outside the VM) attached by
# can-utils' slcand as slcan0 at 500 kbit/s (slcand -o -c -s6: Linux's slcan
# line discipline and driver are the host of the adapter). MODE echo (the
# default; tests/vm/test_slcan.sh, the adapter tests/host/slcan_node): frames
# of every kind sent with cansend and bursts with cangen, candump's log of
# slcan0 (what was sent, and what the adapter's bus answered) into
# OUTDIR/slcan.log. MODE player (tests/target/test_slcan.sh, the adapter
# the Cortex-M4F image): the vcan scenario's inputs (/data/main.log) played
# onto slcan0 by canplayer, candump's log into OUTDIR/slcan.log, then
# slcand stopped and a C written on TTY; then the overload (below).
# results.txt what only the shell sees (slcan0's counters).
TTY=$1; OUT=$2; MODE=${3:-echo}
res() { echo "$*" >> "$OUT/results.txt"; }
# slcand attached to the line as slcan0 (it opens the channel: C, S6, O), the link up
attach() {
    slcand -o -c -s6 -S 115200 "$TTY" slcan0 || res "SLCAND FAIL"
    for _ in 1 2 3 4 5 6 7 8 9 10; do ip link show slcan0 > /dev/null 2>&1 && break; sleep 0.2; done
    ip link set slcan0 up && res "SLCAN0 UP" || res "SLCAN0 FAIL $(ip link 2>&1 | tr '\n' ' ')"
}
# the channel closed as a host leaves it (slcand sends no C as it goes), at once: from slcand's
# end nothing reads the line, and the image's transmit queue fills; then a C on the line (the
# image reports its counters)
leave() {
    kill "$(pidof slcand)"
    for _ in $(seq 200); do pidof slcand > /dev/null || break; sleep 0.01; done
    printf 'C\r' > "$TTY"
    sleep 0.5
}
# player's second part, the overload: slcand attached again; the airspeed (40 m/s) and the
# cable (120 m) sent at 5 Hz by cansend for 8 s, each with its own message code; from the
# 2nd s to the 5th, cangen floods id 555 as fast as the kernel takes it (-g 0 -i: more
# frames than the line carries, the queue's refusals counted by cangen); candump's log
# into OUTDIR/overload.log; then slcand stopped and a C again (the image's counters)
overload() {
    attach
    candump -L slcan0 > "$OUT/overload.log" &
    rec=$!; sleep 0.5
    (
        fails=0
        for n in $(seq 0 39); do
            c=$(printf %02X "$n")
            cansend slcan0 "13C#0A0200${c}42200000" 2> /dev/null || fails=$((fails + 1))
            cansend slcan0 "708#0A0200${c}42F00000" 2> /dev/null || fails=$((fails + 1))
            sleep 0.2
        done
        echo "OVERLOAD INPUT_FAILS $fails" >> "$OUT/results.txt"
    ) &
    inputs=$!
    sleep 2
    cangen slcan0 -g 0 -i -I 555 -L 8 -D 0011223344556677 > "$OUT/cangen.txt" 2>&1 &
    gen=$!
    sleep 3
    kill -INT $gen; wait $gen
    wait $inputs
    sleep 1
    kill $rec
    res "OVERLOAD TX_PACKETS $(cat /sys/class/net/slcan0/statistics/tx_packets)"
    leave
}
: > "$OUT/results.txt"
stty -F "$TTY" 115200 raw -echo 2>/dev/null
attach
candump -L slcan0 > "$OUT/slcan.log" &
cd=$!; sleep 0.5
if [ "$MODE" = player ]; then
    canplayer -I /data/main.log slcan0=can0 || res "CANPLAYER FAIL"
    sleep 1.5
    kill $cd
    leave
    overload
    res "DONE"
    exit 0
fi
for f in 123#1122334455667788 000# 7FF#FF 1ABCDEF0#0102030405060708 00000001# 123#R 1FFFFFFF#R5; do
    cansend slcan0 "$f" || res "CANSEND FAIL $f"
    sleep 0.1
done
# bursts: 200 frames of random 11-bit ids, lengths and data, 2 ms apart; 100 of 29-bit ids
cangen slcan0 -g 2 -n 200 -I r -L r -D r || res "CANGEN FAIL"
cangen slcan0 -g 2 -n 100 -I r -L r -D r -e || res "CANGEN FAIL"
sleep 1.5
kill $cd
for c in tx_packets rx_packets tx_errors rx_errors rx_dropped rx_over_errors; do
    res "STAT $c $(cat /sys/class/net/slcan0/statistics/$c)"
done
res "DONE"
