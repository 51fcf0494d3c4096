#!/bin/sh
# fleet_sorties.sh BUILD DIR COUNT - the generated sorties of the fleet
# tests (test_fleet.sh, test_fleet_ssh.sh): DIR/sI.log (candump from towsim, 300 s
# at 5 Hz), DIR/manifest ("LOG CONFIG" a line) and DIR/outside (the logs
# whose scenario leaves the band). Sortie i: month 1 + i % 12 of 2026;
# every 7th (i % 7 == 3) reels in to 20 m for a minute (outside the band);
# every 10th (i % 10 == 5) flies low over high ground (no safe range, so
# outside too); odd ones with the load-cell config, even ones with the
# example's.
set -u
B=$1; t=$2; n=$3
: > "$t/manifest"; : > "$t/outside"
for i in $(seq 0 $((n - 1))); do
    m=$((i % 12)); start=$(date -u -d "2026-$(printf %02d $((m + 1)))-10 08:00:00" +%s)
    cable="0 150 300 150"; alt="0 900 300 900"
    [ $((i % 7)) -eq 3 ] && { cable="0 150 100 150 120 20 160 20 180 150"; echo "$t/s$i.log" >> "$t/outside"; }
    # no safe range is outside the band too: no length is inside an empty one
    [ $((i % 10)) -eq 5 ] && { alt="0 900 100 900 130 320 200 320 230 900"; echo "$t/s$i.log" >> "$t/outside"; }
    printf 'duration_s 300\nframe_rate_hz 5\nstart_epoch_s %s\ntas_mps 0 45 300 45\ncable_m %s\naltitude_m %s\nterrain_m 0 100 100 100 130 250 200 250 230 100\n' \
        "$start" "$cable" "$alt" > "$t/s$i.scn"
    "$B/bin/towsim" "$t/s$i.scn" --config examples/sortie.ini --candump "$t/s$i.log" 2>/dev/null || { echo "FAIL: towsim $i"; exit 1; }
    cfg=examples/sortie.ini; [ $((i % 2)) -eq 1 ] && cfg=examples/loadcell.ini
    echo "$t/s$i.log $cfg" >> "$t/manifest"
done
