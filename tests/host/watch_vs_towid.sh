#!/bin/sh
# The damping watch against towid and the truth on flights of the nonlinear
# lumped model (towsim --fly): 150, 300 and 400 m at 50 m/s and 300 m at
# 70 m/s, each for the window and 300 s more (so that the window fills
# inside it: 1200 s for the default 900 s window; WINDOW=S sets [watch]
# window_s), moderate Dryden turbulence, examples/sortie.ini; SEEDS flights per
# drag law (the paper's quasi-static light wire, and full drag). towreplay
# gives the watch's estimates (the CSV's zeta_bowing columns), towid its
# intervals; tests/host/watch_check.py compares them.
# WATCH_EXCITE=multisine: the winch's multisine at 300 and 400 m in place of
# 150-400 m at rest (towid's forced response reads full drag's bowing;
# docs/measurements.md).
#   watch_vs_towid.sh BUILD SEEDS
# Prints per drag law the totals; exits 1 on a false alarm (flag 22 in a
# segment whose true bowing damping is 0.05 or more) or a flight that fails.
B=${1:-build}
SEEDS=${2:-20}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
WINDOW=${WINDOW:-900}
CFG=$t/body.ini
{ cat examples/sortie.ini; printf '\n[watch]\nwindow_s = %s\n' "$WINDOW"; } > "$CFG"
S=$((WINDOW + 300))
SEGS="150:50:$S 300:50:$S 400:50:$S 300:70:$S"
EXCITE=""
if [ "${WATCH_EXCITE:-}" = multisine ]; then
    # the winch's multisine (towid's forced response reads full drag's bowing), 300 m and up: its 5.4 m
    # of length within towid's 2 %
    SEGS="300:50:$S 400:50:$S 300:70:$S 400:70:$S"
    EXCITE="--multisine-mps 0.8"
fi
rc=0
for law in quasi-static full; do
    seq 1 "$SEEDS" | xargs -P 2 -I{} sh -c "$B/bin/towsim --fly --config $CFG --drag $law --wire-mass-per-m 0 --seed {} $EXCITE \
        --candump $t/$law-{}.log --truth $t/$law-{}.json $SEGS && $B/bin/towid --config $CFG \
        --json $t/$law-{}.id.json $t/$law-{}.log > /dev/null 2>&1 && $B/bin/towreplay --config $CFG \
        $t/$law-{}.log > $t/$law-{}.csv 2>/dev/null && rm $t/$law-{}.log" || { echo "FAIL: a $law flight"; exit 1; }
    args=""
    for s in $(seq 1 "$SEEDS"); do args="$args $t/$law-$s.json $t/$law-$s.id.json $t/$law-$s.csv"; done
    # shellcheck disable=SC2086
    python3 tests/host/watch_check.py "$WINDOW" $args > "$t/$law.check" || { echo "FAIL: watch_check"; exit 1; }
    summary=$(tail -1 "$t/$law.check")
    echo "$law flights: $summary"
    case "$summary" in *"false alarms 0") ;; *) echo "FAIL: $law: a false alarm"; rc=1 ;; esac
done
exit $rc
