#!/bin/sh
# The damping watch's alarm on flights of the nonlinear lumped model
# (towsim --fly) whose bowing damping falls: a low-damping body
# (examples/sortie.ini with cd 1.0 and 10 kg: its bowing damping 0.030 at
# 48 m and 50 m/s, 0.015 at 38 m, zero near 31 m) flown at 48 m for
# 1000 s (the window fills), reeled in over 600 s (the true damping
# crosses [watch] zeta_alarm 0.02 near 41 m), then held: reeled to 38 m
# (true 0.015; the advisory's s_min is 36.9 m) and held 1500 s, or to 32 m
# (true 0.003, inside the advisory's limit) and held 2000 s; the default
# [watch] (900 s, two estimates in a row). 38 m keeps the bowing frequency
# within the watch's tuning band (x 1.25 of its tune at 48 m); on the way
# to 32 m it leaves it and the window restarts. towreplay gives the flags,
# tests/host/watch_detect.py the delay after the true crossing. Then the
# issue's ramp: the same body from 225 m (true 0.099) reeled in legs so
# that its true damping falls linearly to 0.002 at 32 m over 600 s.
#   watch_detect.sh BUILD SEEDS TURBULENCE...
# Then no false alarm: the same body steady where its true damping is 0.05
# or more, in light and severe turbulence (moderate's are watch-vs-towid's).
# REELS="38 32 ramp" (the default) chooses the reels, REELS=none leaves them out.
# Prints per reel and turbulence the seeds flagged and the delays, then the
# false alarms; exits 1 on a false alarm or a flight that fails (a seed not
# flagged is a measurement, reported, not a failure: docs/measurements.md
# says what was found).
B=${1:-build}
SEEDS=${2:-10}
shift 2
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
CFG=$t/low.ini
sed -f tests/host/low_damping.sed examples/sortie.ini > "$CFG"
[ $# -gt 0 ] || set -- light
# the damping ramped: from 225 m (true 0.099) to 32 m (0.002) over 600 s in six legs, their ends where
# the linearised damping falls by a sixth of that every 100 s (within 0.001 of a straight line in time
# at towsim's 41 points), after 1000 s at 225 m, then 2000 s held
RAMP=150:1000:1100:104:1100:1200:73:1200:1300:52.5:1300:1400:40:1400:1500:32:1500:1600
for to in ${REELS:-38 32 ramp}; do
    case $to in
        none) continue ;;
        ramp) seg=225:50:3600:0:$RAMP what="the damping ramped from 0.1 to 0 over 600 s (225 m to 32 m)" ;;
        *) seg=48:50:$((1600 + 1500 + (38 - to) * 50)):0:$to:1000:1600 # 1500 s held at 38 m, 2000 s at 32 m
           what="reeled from 48 m to $to m" ;;
    esac
    for turb in "$@"; do
        seq 1 "$SEEDS" | xargs -P 2 -I{} sh -c "$B/bin/towsim --fly --config $CFG --drag quasi-static \
            --wire-mass-per-m 0 --turbulence $turb --seed {} --candump $t/$turb-{}.log --truth $t/$turb-{}.json \
            $seg && $B/bin/towreplay --config $CFG $t/$turb-{}.log > $t/$turb-{}.csv 2>/dev/null \
            && rm $t/$turb-{}.log" || { echo "FAIL: a $turb flight"; exit 1; }
        args=""
        for s in $(seq 1 "$SEEDS"); do args="$args $t/$turb-$s.json $t/$turb-$s.csv"; done
        echo "$what, $turb turbulence:"
        # shellcheck disable=SC2086
        python3 tests/host/watch_detect.py 0.02 $args | sed "s|$t/||" || { echo "FAIL: watch_detect"; exit 1; }
    done
done

# no false alarm: the same body steady at 80 and 100 m (true bowing damping 0.055 and 0.065: near
# 0.05, where the watch still gives estimates; at 120 m and more mostly none), 3000 s each, SEEDS
# flights per turbulence; tests/host/watch_check.py counts flag 22 in segments of true damping
# 0.05 or more (no towid here: its intervals are watch-vs-towid's)
echo '{"segments": []}' > "$t/none.json"
rc=0
for turb in light severe; do
    seq 1 "$SEEDS" | xargs -P 2 -I{} sh -c "$B/bin/towsim --fly --config $CFG --drag quasi-static \
        --wire-mass-per-m 0 --turbulence $turb --seed {} --candump $t/fa-$turb-{}.log --truth $t/fa-$turb-{}.json \
        80:50:3000 100:50:3000 && $B/bin/towreplay --config $CFG $t/fa-$turb-{}.log \
        > $t/fa-$turb-{}.csv 2>/dev/null && rm $t/fa-$turb-{}.log" || { echo "FAIL: a $turb flight"; exit 1; }
    args=""
    for s in $(seq 1 "$SEEDS"); do args="$args $t/fa-$turb-$s.json $t/none.json $t/fa-$turb-$s.csv"; done
    # shellcheck disable=SC2086
    summary=$(python3 tests/host/watch_check.py 900 $args | tail -1) || { echo "FAIL: watch_check"; exit 1; }
    echo "steady, true damping 0.05 or more, $turb turbulence, $((SEEDS * 2 * 3000 / 3600)) h flown (the window" \
        "full in $((SEEDS * 2 * 2100 / 3600)) h): $summary"
    case "$summary" in *"false alarms 0") ;; *) echo "FAIL: $turb: a false alarm"; rc=1 ;; esac
done
exit $rc
