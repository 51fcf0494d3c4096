#!/bin/sh
# bench_log.sh BUILD LINES OUT.log - the benchmarks' large candump log:
# towsim with every input at 50 Hz (air-data rates), 7 frames per 1/50 s,
# so LINES / 350 seconds of flight: climb, pay out, speed changes.
set -e
B=$1; dur=$(( $2 / 350 ))
scn=$3.scn
cat > "$scn" <<SCN
duration_s $dur
frame_rate_hz 50
tas_mps 0 40 $((dur / 3)) 60 $((2 * dur / 3)) 35 $dur 50
cable_m 0 0 300 150 $((dur / 3)) 300 $((2 * dur / 3)) 120 $dur 200
altitude_m 0 900
terrain_m 0 100
SCN
"$B/bin/towsim" "$scn" --config examples/sortie.ini --candump "$3"
