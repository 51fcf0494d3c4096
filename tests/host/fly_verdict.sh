#!/bin/sh
# towid on flights of the nonlinear lumped model (towsim --fly): 30
# minutes each, 100, 200 and 350 m at 50 and 70 m/s for 300 s apiece with
# two payout pulses, moderate Dryden turbulence, examples/sortie.ini; SEEDS
# flights per drag law, both with a light wire: the paper's quasi-static
# one and full drag (towid's verdict is counted by its drag law: a light or
# a heavy wire, towid cannot tell these apart). Prints per drag law the verdicts and,
# per mode, how many ambient segments identified it and how many of those
# intervals hold the flight's true damping (towid_check.py), and the same
# of the free decays, which the verdict does not weigh.
# FLY_EXCITE=multisine: the winch's multisine (towsim --multisine-mps 0.8)
# in place of the pulses, at 300, 350 and 400 m (its length's 5.4 m within
# towid's 2 % band), towid reading the plane of symmetry's forced response.
#   fly_verdict.sh BUILD SEEDS [--targets]
# Always: a verdict that names the other drag law fails (the quasi-static
# law on a full-drag flight, or full drag on a quasi-static one), and so
# does, on the quasi-static flights, a bowing interval holding the truth
# in under 80 % of the segments that identified it. Full drag's bowing is
# printed, not held: its heavily damped modes are read low
# (docs/measurements.md, a known gap).
# FLY_NAMED=1: each flight's verdict must name its own drag law (make
# test's multisine flights, seeds 1 and 2: towid's forced segments drop
# SSI-cov's pendulum beside a resolved forced mode, without which seed 2's
# full-drag flight says "neither"). FLY_ALSO_FULL="S ...": full-drag
# flights of these seeds as well (make test's 44: SSI-cov's pendulum
# beside a harmonic of the multisine, which towid drops, else "neither").
# --targets (make fly-verdict): the issue's targets for both drag laws,
# each named in every flight, the other never, bowing covered in 80 %; a
# target missed is said and fails.
B=${1:-build}
SEEDS=${2:-20}
TARGETS=${3:-}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
CFG=examples/sortie.ini
SEGS="100:50:300:2 200:50:300:2 350:50:300:2 100:70:300:2 200:70:300:2 350:70:300:2"
EXCITE=""
if [ "${FLY_EXCITE:-pulses}" = multisine ]; then
    # the winch's multisine in place of the pulses (towid's forced response): its 5.4 m of
    # length at 0.8 m/s RMS within the segments' 2 % from 300 m up, the drum's 400 m the longest
    SEGS="300:50:300:0 350:50:300:0 400:50:300:0 300:70:300:0 350:70:300:0 400:70:300:0"
    EXCITE="--multisine-mps 0.8"
fi
rc=0
for law in quasi-static full; do
    list=$(seq 1 "$SEEDS")
    [ "$law" = full ] && list="$list ${FLY_ALSO_FULL:-}"
    n=$(echo $list | wc -w)
    echo $list | tr ' ' '\n' | xargs -P 2 -I{} sh -c "$B/bin/towsim --fly --config $CFG --drag $law --wire-mass-per-m 0 --seed {} $EXCITE \
        --candump $t/$law-{}.log --truth $t/$law-{}.json $SEGS && $B/bin/towid --config $CFG \
        --json $t/$law-{}.id.json $t/$law-{}.log > /dev/null 2>&1" || { echo "FAIL: a $law flight or its towid"; exit 1; }
    args=""
    for s in $list; do args="$args $t/$law-$s.json $t/$law-$s.id.json"; done
    # shellcheck disable=SC2086
    python3 tests/host/towid_check.py $args > "$t/$law.check" || { echo "FAIL: towid_check"; exit 1; }
    summary=$(grep '^logs ' "$t/$law.check")
    echo "$law flights: $summary"
    echo "$law flights' $(grep '^decays: ' "$t/$law.check") (listed, not weighed)"
    python3 - "$law" "$n" "$TARGETS" "$summary" <<'PY' || rc=1
import json, os, re, sys
law, seeds, targets, line = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
laws = json.loads(re.search(r"drag_laws (\{.*?\})", line).group(1))
right = laws.get(law, 0)
wrong = sum(n for k, n in laws.items() if k not in (law, "none"))
m = re.search(r"bowing found (\d+) of (\d+) covered (\d+)", line)
found, covered = (int(m.group(1)), int(m.group(3))) if m else (0, 0)
print("%s: the drag law named in %d of %d flights, the other in %d; bowing identified in %d segments, "
      "its interval holding the truth in %d" % (law, right, seeds, wrong, found, covered))
ok = wrong == 0 and (law == "full" or found == 0 or covered >= 0.8 * found)
if os.environ.get("FLY_NAMED") and right < seeds:
    print("%s: FAIL: the drag law named in %d of %d flights (FLY_NAMED)" % (law, right, seeds))
    ok = False
if targets:
    if wrong:
        print("%s: TARGET MISSED: the other drag law named in %d of %d flights" % (law, wrong, seeds))
        ok = False
    if right < seeds:
        print("%s: TARGET MISSED: the drag law named in %d of %d flights" % (law, right, seeds))
        ok = False
    if found == 0 or covered < 0.8 * found:
        print("%s: TARGET MISSED: bowing covered in %d of %d (80 %% asked)" % (law, covered, found))
        ok = False
sys.exit(0 if ok else 1)
PY
done
exit $rc
