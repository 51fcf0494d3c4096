#!/bin/sh
# towplan (issue 16): its limits are towreplay's for the same (V, p, T),
# bit for bit; within 1e-3 ((51)) and 2e-3 (exact) of the double exact
# path over the whole chart; a body whose exact and lateral limits bind and
# which has no safe payout at low speed comes out so; the chart and the
# card are written and the card is one A5 page; a planned sortie's
# segments outside the band are where the replay of its log has them;
# bad input gets its message and exit code.
B=${1:-build}
P=$B/bin/towplan
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
PY=tests/host/plan_check.py

# ---- the core's limits: towreplay's, bit for bit; the exact path's within bounds ----
for cfg in examples/sortie.ini examples/lateral.ini; do
    n=$(basename "$cfg" .ini)
    case $n in sortie) tas=20:75:5 ;; *) tas=20:150:5 ;; esac
    "$P" --config "$cfg" --altitude-m 0,1500,3000 --tas $tas -o "$t/$n.csv" --vmin-out "$t/$n-vmin.csv" \
        --exact-out "$t/$n-exact.csv" 2> "$t/$n.sum" || fail "towplan $cfg"
    # one row every 100 s: the V_min rows' lengths change by up to the drum
    # between rows, which within 20 m/s is no length jump
    python3 $PY log "$t/$n.csv" "$t/$n-vmin.csv" 0.01 100 "$t/$n-log.csv" || fail "log"
    "$B/bin/towreplay" --config "$cfg" -o "$t/$n-rep.csv" --candump-out "$t/$n-frames.log" "$t/$n-log.csv" \
        2>/dev/null || fail "towreplay $cfg"
    python3 $PY replay "$t/$n.csv" "$t/$n-vmin.csv" "$t/$n-rep.csv" "$t/$n-frames.log" || fail "$cfg: towplan is not towreplay"
    python3 $PY exact "$t/$n-exact.csv" "$t/$n.sum" || fail "$cfg: towplan off the exact path"
done

# ---- the lateral body: exact and lateral bind, no safe payout at the low speeds ----
b=$(tail -n +2 "$t/lateral.csv" | awk -F, '$1 == 0 {print $12}' | uniq -c | awk '{printf "%s:%s ", $2, $1}')
echo "lateral body at sea level, s_min set by: $b"
case "$b" in "NO_SAFE_RANGE:8 lateral:10 exact:9 ") ;; *) fail "lateral body's bindings are '$b'" ;; esac
# and at each altitude the lowest airspeeds have none, the band opens later
for h in 0 1500 3000; do
    first=$(awk -F, -v h=$h 'NR > 1 && $1 == h {print $12; exit}' "$t/lateral.csv")
    [ "$first" = NO_SAFE_RANGE ] || fail "lateral body at $h m starts with $first"
done
grep -q "safe payout from 60 m/s (1293 .. 1400 m, s_min by lateral); 8 airspeeds with no safe range" "$t/lateral.sum" ||
    fail "summary of the lateral body: $(cat "$t/lateral.sum")"

# ---- chart, card ----
"$P" --config examples/lateral.ini --altitude-m 0,1500,3000 --tas 20:150:5 --plot "$t/c.png" --card "$t/c.pdf" \
    --units aviation --date 2026-12-15 -o /dev/null 2>/dev/null || fail "chart and card"
"$P" --config examples/sortie.ini --plot "$t/c.svg" -o /dev/null 2>/dev/null || fail "svg"
head -c 8 "$t/c.png" | od -An -c | grep -q "P   N   G" || fail "not a PNG"
grep -q "<svg" "$t/c.svg" || fail "not an SVG"
pdfinfo "$t/c.pdf" > "$t/info" 2>&1 || fail "pdfinfo: $(cat "$t/info")"
grep -q "^Pages: *1$" "$t/info" || fail "card is not one page"
# gnuplot gives the page in whole points: 419 x 595 (A5 is 419.53 x 595.28)
grep -q "^Page size: *419 x 595 pts" "$t/info" || fail "card is not A5: $(grep 'Page size' "$t/info")"
pdftotext "$t/c.pdf" - > "$t/text" || fail "pdftotext"
for s in "lateral-limit demonstrator" "$(sha256sum examples/lateral.ini | cut -c1-64)" "2026-12-15" \
         "Margin 0.1" "no safe range" "Float core vs double exact path"; do
    grep -qF "$s" "$t/text" || fail "card lacks '$s'"
done
pdftoppm -r 60 -png "$t/c.pdf" "$t/page" && [ -s "$t/page-1.png" ] || fail "pdftoppm"
echo "chart PNG and SVG, one-page A5 card with the body, the SHA-256, the date and the table"

# ---- the planned sortie against the replay of its log ----
"$P" --config examples/sortie.ini --sortie examples/sortie.scn -o /dev/null 2> "$t/sortie.sum" || fail "sortie"
sed 's/^rate_hz = .*/rate_hz = 5/' examples/sortie.ini > "$t/c5.ini"
"$B/bin/towreplay" --config "$t/c5.ini" -o "$t/srep.csv" examples/sortie.log 2>/dev/null || fail "replay sortie"
# the replay's rows outside the band (the body out past min_length), as segments
awk -F, 'NR > 1 && $2 > 10 && $11 != "INVALID" {
        out = ($11 == "NO_SAFE_RANGE") ? "no safe range" : ($2 < $8) ? "below s_min" : ($2 > $9) ? "above s_max" : "";
        if (out != cur) { if (cur != "") printf "%s %.1f %.1f\n", cur, a, p; cur = out; a = $1 }
        p = $1 }
     NR > 1 && !($2 > 10 && $11 != "INVALID") { if (cur != "") printf "%s %.1f %.1f\n", cur, a, p; cur = "" }
     END { if (cur != "") printf "%s %.1f %.1f\n", cur, a, p }' "$t/srep.csv" > "$t/rep.seg"
sed -n 's/^    t \([0-9.]*\) \.\. \([0-9.]*\) s: \([a-z_ ]*\).*/\3 \1 \2/p' "$t/sortie.sum" | sed 's/ *$//' > "$t/plan.seg"
[ -s "$t/plan.seg" ] || fail "no segments in $(cat "$t/sortie.sum")"
if ! awk 'NR == FNR { n = NR; k[NR] = $0; next }
          { m = FNR; split(k[FNR], a, " "); split($0, b, " ");
            la = length(a); lb = length(b);
            if (la != lb) exit 1;
            for (i = 1; i < la - 1; ++i) if (a[i] != b[i]) exit 1;
            if ((a[la-1] - b[lb-1])^2 > 0.25 || (a[la] - b[lb])^2 > 0.25) exit 1 }
          END { if (m != n) exit 1 }' "$t/plan.seg" "$t/rep.seg"; then
    echo "towplan's segments:"; cat "$t/plan.seg"; echo "the replay's:"; cat "$t/rep.seg"
    fail "sortie segments differ"
fi
echo "sortie: $(wc -l < "$t/plan.seg") segments outside the band, as the replay of its log has them:"
sed 's/^/  /' "$t/plan.seg"

# ---- bad input: message and exit code ----
try() { # code 'message' args...
    want=$1 msg=$2; shift 2
    "$P" "$@" -o /dev/null > "$t/out" 2>&1; rc=$?
    [ $rc -eq "$want" ] || fail "towplan $*: exit $rc, wanted $want: $(head -3 "$t/out")"
    grep -qF -- "$msg" "$t/out" || fail "towplan $*: no '$msg' in: $(head -3 "$t/out")"
}
C="--config examples/sortie.ini"
try 2 "the step must be above 0" $C --tas 20:60:0
try 2 "the step must be above 0" $C --tas 20:60:-5
try 2 "MIN 60 is above MAX 20" $C --tas 60:20:5
try 2 "is not MIN:MAX:STEP" $C --tas 20:60
try 2 "is not a number" $C --tas 20:sixty:5
try 2 "outside 0 .. 200" $C --tas 20:250:5
try 2 "12000 is outside the ISA troposphere" $C --altitude-m 0,12000
try 2 "-600 is outside the ISA troposphere" $C --altitude-m -600
try 2 "40000 is outside the ISA troposphere" $C --altitude-ft 40000
try 2 "'metric' is not si or aviation" $C --units metric
try 2 "does not end in .png or .svg" $C --plot chart.jpg
try 2 "does not end in .pdf" $C --card card.png
try 2 "--p-hpa and --sat-k go together" $C --p-hpa 900
try 2 "not both" $C --p-hpa 900 --sat-k 280 --altitude-m 0
try 2 "--config FILE is required" --tas 20:60:5
try 2 "at most 8 altitudes" $C --altitude-m 0,1,2,3,4,5,6,7,8
try 2 "towplan: nope.scn" $C --sortie nope.scn
sed 's/^cma = .*/cma = 0.2/' examples/sortie.ini > "$t/bad.ini"
try 3 "bad.ini:13: [body] cma: cma must be < 0" --config "$t/bad.ini"
try 3 "cannot open" --config "$t/none.ini"
printf '[body]\nname = %s\n' "$(printf 'x%.0s' $(seq 70))" > "$t/long.ini"
try 3 "[body] name: longer than 63 characters" --config "$t/long.ini"
printf '[body]\nname = caf\303\251\n' > "$t/utf.ini"
try 3 "[body] name: not printable ASCII" --config "$t/utf.ini"
printf 'duration_s 10\ntas_mps 0 40\ncable_m 0 100\naltitude_m 0 0 10 12000\n' > "$t/high.scn"
try 2 "high.scn:0: altitude_m outside the ISA troposphere (-500 .. 11000 m)" $C --sortie "$t/high.scn"
"$B/bin/towsim" "$t/high.scn" --csv "$t/high.csv" 2> "$t/out"; rc=$?
[ $rc -eq 1 ] && grep -qF "towsim: $t/high.scn:0: altitude_m outside the ISA troposphere" "$t/out" ||
    fail "towsim on a scenario above 11 km: exit $rc: $(cat "$t/out")"
echo "bad input: 22 cases, each its message and exit code"

# ---- the examples under docs/ are current ----
mkdir "$t/docs"
sh tools/plan_examples.sh "$B" "$t/docs" || fail "plan_examples.sh"
for f in towplan-sortie.png towplan-lateral.png towplan-card.pdf towplan-card.png towplan-lumped.png \
         towplan-longdrum.png towplan-longdrum-card.pdf towplan-longdrum-card.png; do
    cmp -s "$t/docs/$f" "docs/$f" || fail "docs/$f is not what 'make plan-examples' makes"
done
echo "docs/towplan-*: regenerate byte for byte"
