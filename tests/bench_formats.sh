#!/bin/sh
# make bench-formats: frames a second for each log format, towreplay (read,
# decode and advise) against python-can's reader of the same file (Debian's
# python3-can 4.1: iterate its messages, nothing more), paired in rounds as
# bench-replay does: each round the best of TR_RUNS towreplay runs and one
# python-can run back to back, the ratio per round, the median and range
# reported. The log: FRAMES frames (default 500,000) from towsim at 50 Hz,
# written in each format by tests/logfmt_write.py, log2asc, gzip and xz.
set -e
B=${1:-build}
D=$B/bench/formats
FRAMES=${FRAMES:-500000}
ROUNDS=${ROUNDS:-3}
TR_RUNS=${TR_RUNS:-3}
PY=/usr/bin/python3
mkdir -p "$D/w"
dur=$((FRAMES / 350))
cat > "$D/big.scn" <<SCN
duration_s $dur
frame_rate_hz 50
tas_mps 0 40 $((dur / 3)) 60 $((2 * dur / 3)) 35 $dur 50
cable_m 0 0 300 150 $((dur / 3)) 300 $((2 * dur / 3)) 120 $dur 200
altitude_m 0 900
terrain_m 0 100
SCN
"$B/bin/towsim" "$D/big.scn" --config examples/sortie.ini --candump "$D/big.log"
$PY tests/logfmt_write.py "$D/big.log" "$D/w" > /dev/null
log2asc -I "$D/big.log" -O "$D/w/log2asc.asc" can0
gzip -c "$D/big.log" > "$D/w/candump.log.gz"
xz -T1 -c "$D/big.log" > "$D/w/candump.log.xz"
sync
# python-can's reader of each file, timed in the same process
pyread() {
    $PY - "$1" <<'PY'
import can, gzip, lzma, sys, time
p = sys.argv[1]
t = time.time()
if p.endswith(".gz"):
    r = can.CanutilsLogReader(gzip.open(p, "rt"))
elif p.endswith(".xz"):
    r = can.CanutilsLogReader(lzma.open(p, "rt"))
elif p.endswith(".asc"):
    r = can.ASCReader(p)
elif p.endswith(".trc"):
    r = can.TRCReader(p)
elif p.endswith(".blf"):
    r = can.BLFReader(p)
elif p.endswith(".db"):
    r = can.SqliteReader(p)
else:
    r = can.CanutilsLogReader(p)
n = sum(1 for _ in r)
print(n, time.time() - t)
PY
}
printf '%-26s %10s %14s %14s %9s %s\n' format frames "towreplay f/s" "python-can f/s" ratio "range (per round)"
for f in "$D/big.log" "$D"/w/log2asc.asc "$D"/w/trc21.trc "$D"/w/blf-default.blf "$D"/w/blf-level0.blf \
         "$D"/w/sqlite.db "$D"/w/candump.log.gz "$D"/w/candump.log.xz; do
    : > "$D/rounds.txt"
    for r in $(seq "$ROUNDS"); do
        best=
        for i in $(seq "$TR_RUNS"); do
            t0=$(date +%s.%N)
            "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$f" 2> "$D/sum.txt"
            t1=$(date +%s.%N)
            best=$(awk -v a="$best" -v t0="$t0" -v t1="$t1" 'BEGIN { b = t1 - t0; print (a == "" || b < a) ? b : a }')
        done
        echo "$best $(pyread "$f")" >> "$D/rounds.txt"
    done
    recs=$(sed -n 's/.* records \([0-9]*\),.*/\1/p' "$D/sum.txt")
    awk -v name="$(basename "$f")" -v recs="$recs" '
    { tr[NR] = $1; n = $2; tp[NR] = $3; q[NR] = $3 / $1 }
    END {
        for (i = 2; i <= NR; ++i) for (j = i; j > 1 && q[j - 1] > q[j]; --j) { t = q[j]; q[j] = q[j - 1]; q[j - 1] = t }
        med = (NR % 2) ? q[(NR + 1) / 2] : (q[NR / 2] + q[NR / 2 + 1]) / 2
        btr = tr[1]; btp = tp[1]
        for (i = 2; i <= NR; ++i) { if (tr[i] < btr) btr = tr[i]; if (tp[i] < btp) btp = tp[i] }
        printf "%-26s %10d %14.0f %14.0f %8.1fx %.1f-%.1fx%s\n", name, recs, recs / btr, n / btp, med, q[1], q[NR], \
            (n == recs) ? "" : sprintf(" (python-can read %d)", n)
    }' "$D/rounds.txt"
done
