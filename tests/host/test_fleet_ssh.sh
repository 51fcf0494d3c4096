#!/bin/sh
# test_fleet_ssh.sh BUILD - fleet.sh -S: the same fleet run spread by GNU
# parallel over two hosts reached by ssh gives the database a local run
# gives. The two hosts are real sshd servers (Debian's openssh-server),
# each in a network namespace of its own behind a veth pair (10.77.1.2 and
# 10.77.2.2), logged into by key as a user of their own (towfleet-test,
# created here and removed after, home in the test's folder: no login
# scripts, and towreplay "installed" in its bin/). Checked: one row per
# readable sortie and the same rows as the local run's (the summaries equal
# but for the file names the hosts saw), jobs on both hosts (parallel's job
# log and each sshd's own log), the unreadable log failed on its host and
# reported, the hosts' work dirs removed. Needs root (ip netns, useradd).
set -u
B=${1:-build}
[ "$(id -u)" -eq 0 ] || exec sudo -n sh "$0" "$@"
command -v /usr/sbin/sshd >/dev/null || { echo "FAIL: no sshd (tools/install_deps.sh installs openssh-server)"; exit 1; }
U=towfleet-test
t=$(mktemp -d)
chmod 755 "$t"
# host h: network namespace tfn$h$$, veth tfv$h$$ here and tfp$h$$ there
cleanup() {
    for h in 1 2; do
        ssh -F "$t/ssh_config" -O exit "host$h" 2>/dev/null
        [ -f "$t/sshd$h.pid" ] && kill "$(cat "$t/sshd$h.pid")" 2>/dev/null
        ip link del "tfv$h$$" 2>/dev/null
        ip netns del "tfn$h$$" 2>/dev/null
    done
    pkill -u "$U" 2>/dev/null; sleep 0.2
    userdel -f "$U" 2>/dev/null
    rm -rf "$t"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# ---- the remote user and the two hosts ----
pkill -u "$U" 2>/dev/null; userdel -f "$U" 2>/dev/null
useradd -d "$t/home" -m -s /bin/sh -p '*' "$U" || fail "useradd"
mkdir -p "$t/home/bin" /run/sshd
cp "$B/bin/towreplay" "$B/bin/towid" "$t/home/bin/"
chown -R "$U" "$t/home"
ssh-keygen -q -t ed25519 -N '' -f "$t/hostkey" && ssh-keygen -q -t ed25519 -N '' -f "$t/id" || fail "ssh-keygen"
cp "$t/id.pub" "$t/authorized_keys"; chmod 644 "$t/authorized_keys"
: > "$t/ssh_config"
for h in 1 2; do
    ns=tfn$h$$
    ip netns add "$ns" && ip link add "tfv$h$$" type veth peer name "tfp$h$$" && ip link set "tfp$h$$" netns "$ns" &&
        ip addr add "10.77.$h.1/24" dev "tfv$h$$" && ip link set "tfv$h$$" up &&
        ip netns exec "$ns" ip addr add "10.77.$h.2/24" dev "tfp$h$$" && ip netns exec "$ns" ip link set "tfp$h$$" up ||
        fail "network namespace $ns"
    printf 'Port 2222\nListenAddress 10.77.%s.2\nHostKey %s/hostkey\nAuthorizedKeysFile %s/authorized_keys\nPermitRootLogin no\nStrictModes no\nPasswordAuthentication no\nKbdInteractiveAuthentication no\nUsePAM no\nPidFile %s/sshd%s.pid\nAllowUsers %s\n' \
        "$h" "$t" "$t" "$t" "$h" "$U" > "$t/sshd$h.conf"
    ip netns exec "$ns" /usr/sbin/sshd -f "$t/sshd$h.conf" -E "$t/sshd$h.log" || fail "sshd on host $h"
    printf 'Host host%s\n  HostName 10.77.%s.2\n  Port 2222\n  User %s\n  IdentityFile %s/id\n  IdentitiesOnly yes\n  StrictHostKeyChecking no\n  UserKnownHostsFile /dev/null\n  LogLevel ERROR\n  BatchMode yes\n  ControlMaster auto\n  ControlPath %s/cm-%%h\n  ControlPersist 60\n' \
        "$h" "$h" "$U" "$t" "$t" >> "$t/ssh_config"
done
for h in 1 2; do
    ok=
    for i in 1 2 3 4 5 6 7 8 9 10; do
        [ "$(ssh -F "$t/ssh_config" "host$h" 'echo "$SSH_CONNECTION"' 2>/dev/null | awk '{ print $3 }')" = "10.77.$h.2" ] && { ok=1; break; }
        sleep 0.3
    done
    [ -n "$ok" ] || { cat "$t/sshd$h.log"; fail "no ssh login to host $h"; }
done
echo "  two sshd hosts up (10.77.1.2, 10.77.2.2), login by key as $U"

# ---- the sorties: twelve of test_fleet.sh's, and a log that is not there ----
mkdir -p "$t/logs"
sh tests/host/fleet_sorties.sh "$B" "$t/logs" 12 || exit 1
echo "$t/logs/not-there.log examples/sortie.ini" >> "$t/logs/manifest"
mv "$t/logs/manifest" "$t/manifest"

# ---- the same run here and over ssh ----
TOWREPLAY=$B/bin/towreplay sh tools/fleet.sh -j 2 -d "$t/local.db" -o "$t/local" "$t/manifest" > "$t/local.out" 2>&1
[ $? -eq 1 ] || { cat "$t/local.out"; fail "the local run's exit is not 1 (one log unreadable)"; }
PARALLEL_SSH="ssh -F $t/ssh_config" TOWREPLAY=$t/home/bin/towreplay TOWID=$t/home/bin/towid \
    sh tools/fleet.sh -S 1/host1,1/host2 -d "$t/ssh.db" -o "$t/ssh" "$t/manifest" > "$t/ssh.out" 2>&1
rc=$?
sed 's/^/  | /' "$t/ssh.out"
[ $rc -eq 1 ] || fail "the ssh run's exit is $rc, not 1 (one log unreadable)"
grep -q "fleet.sh: 13 sorties, 1 failed; 12 rows" "$t/ssh.out" || fail "the ssh run's count line"
grep -q "failed: 13	host[12]	.*not-there.log" "$t/ssh.out" || fail "the unreadable log is not reported with its host"
grep -q "not-there.log: No such file" "$t/ssh/13.err" || fail "towreplay's message did not come back from its host"
# the rows: every column but the whole JSON the same; the JSON the same but
# for the file names the host saw (its work dir's)
q="SELECT log, body, format, config, config_sha256, exit_code, first_time_s, last_time_s, month, duration_s,
   evaluations, invalid_s, pay_out_s, hold_s, reel_in_s, no_safe_range_s, worst_margin, worst_margin_t_s,
   time_outside_s, first_outside_t_s, records, malformed, not_ours, message_codes_lost, foreign_nodes, bit_failed,
   json_remove(summary, '\$.log', '\$.config') FROM sorties ORDER BY log"
sqlite3 "$t/local.db" "$q" > "$t/local.rows"; sqlite3 "$t/ssh.db" "$q" > "$t/ssh.rows"
[ "$(wc -l < "$t/ssh.rows")" -eq 12 ] || fail "$(wc -l < "$t/ssh.rows") rows over ssh, not 12"
cmp -s "$t/local.rows" "$t/ssh.rows" || { diff "$t/local.rows" "$t/ssh.rows" | head; fail "the ssh run's rows differ from the local run's"; }
[ "$(sqlite3 "$t/ssh.db" "SELECT summary->>'log' FROM sorties WHERE log LIKE '%/s3.log'")" = s3.log ] ||
    fail "the host's towreplay did not read its own copy of the log"
sqlite3 "$t/ssh.db" "SELECT log FROM sorties WHERE time_outside_s > 0 ORDER BY log" > "$t/got"
sort -u "$t/logs/outside" > "$t/want"
cmp -s "$t/got" "$t/want" || { diff "$t/want" "$t/got"; fail "query 1 over ssh is not the scenarios' outside sorties"; }
outside=$(wc -l < "$t/got")
echo "  12 rows, the same as the local run's ($outside outside the band); the unreadable log failed on its host"
# both hosts ran jobs: parallel's job log, and each sshd's log of the logins
n1=$(awk -F'\t' 'NR > 1 && $2 == "host1"' "$t/ssh/joblog" | wc -l)
n2=$(awk -F'\t' 'NR > 1 && $2 == "host2"' "$t/ssh/joblog" | wc -l)
[ "$n1" -gt 0 ] && [ "$n2" -gt 0 ] && [ $((n1 + n2)) -eq 13 ] || fail "jobs per host: $n1 and $n2"
for h in 1 2; do
    grep -q "Accepted publickey for $U from 10.77.$h.1" "$t/sshd$h.log" || fail "host $h's sshd logged no login"
done
echo "  jobs: $n1 on host1, $n2 on host2 (parallel's job log; both sshd logs show the logins)"
left=$(find "$t/home" -mindepth 1 -maxdepth 1 -name '.towfleet-*' | wc -l)
[ "$left" -eq 0 ] || { find "$t/home" -path '*/.towfleet-*' | head; fail "$left work dirs left on the hosts"; }
echo "  the hosts' work dirs removed (--cleanup)"

# ---- towid on each sortie over the hosts: 20 sorties with the body IMU, ten
# a body (the quasi-static model's modes; a body flown as full drag), 30
# minutes each (tests/host/imu_log.c), the modes into the database and the
# pooled verdict per body and airspeed band (tools/fleet_id.sql) ----
mkdir -p "$t/imu"
sed 's/^name = .*/name = full-drag body/' examples/sortie.ini > "$t/imu/full.ini"
: > "$t/imu/manifest"
seq 1 10 | xargs -P 2 -I{} sh -c "$B/tests/imu_log --config examples/sortie.ini --model paper --seed {} \
    --out $t/imu/q{}.log 150:50:450 300:50:450 400:50:450 300:70:450 && \
    $B/tests/imu_log --config examples/sortie.ini --model lumped_full_drag --seed {} --out $t/imu/f{}.log \
    150:50:450 300:50:450 400:50:450 300:70:450" || fail "imu_log"
for i in $(seq 1 10); do
    printf '%s examples/sortie.ini\n%s %s\n' "$t/imu/q$i.log" "$t/imu/f$i.log" "$t/imu/full.ini" >> "$t/imu/manifest"
done
PARALLEL_SSH="ssh -F $t/ssh_config" TOWREPLAY=$t/home/bin/towreplay TOWID=$t/home/bin/towid \
    sh tools/fleet.sh -S 1/host1,1/host2 -d "$t/imu.db" -o "$t/imusum" "$t/imu/manifest" > "$t/imu.out" 2>&1 ||
    { cat "$t/imu.out"; fail "fleet.sh over ssh on the IMU sorties"; }
grep -q "fleet.sh: 20 sorties, 0 failed; 20 rows" "$t/imu.out" || { cat "$t/imu.out"; fail "the IMU run's count line"; }
[ "$(sqlite3 "$t/imu.db" "SELECT count(*) FROM identified")" -eq 20 ] || fail "not 20 identifications"
nm=$(sqlite3 "$t/imu.db" "SELECT count(*) FROM modes")
ni=$(sqlite3 "$t/imu.db" "SELECT sum(modes) FROM identified")
[ "$nm" -gt 100 ] && [ "$nm" -eq "$ni" ] || fail "$nm mode rows, the identifications count $ni"
# the rows came from the hosts: each id.json names the host's copy of the log
[ "$(sqlite3 "$t/imu.db" "SELECT result->>'log' FROM identified WHERE log LIKE '%/q3.log'")" = q3.log ] ||
    fail "the host's towid did not read its own copy of the log"
n1=$(awk -F'\t' 'NR > 1 && $2 == "host1"' "$t/imusum/joblog" | wc -l)
n2=$(awk -F'\t' 'NR > 1 && $2 == "host2"' "$t/imusum/joblog" | wc -l)
[ "$n1" -gt 0 ] && [ "$n2" -gt 0 ] || fail "identification jobs per host: $n1 and $n2"
sqlite3 -separator ' | ' "$t/imu.db" < tools/fleet_id.sql > "$t/pooled" || fail "fleet_id.sql"
sed 's/^/  | /' "$t/pooled" | head -4
for band in 50 70; do
    grep -q "^R&M 1312 typical body (SPEC 5 example) | $band | .* | quasi-static$" "$t/pooled" ||
        fail "the quasi-static body's pooled verdict at $band m/s"
    grep -q "^full-drag body | $band | .* | full$" "$t/pooled" ||
        fail "the full-drag body's pooled verdict at $band m/s"
done
echo "  towid on 20 IMU sorties over both hosts ($n1 and $n2 jobs): $nm modes in the database; the pooled verdict"
echo "  names the quasi-static drag law for the one body and full drag for the other, at 50 and 70 m/s"
# a database whose table modes predates the full-drag heavy wire's column
# gains it, and the sorties loaded into it after carry that prediction
cp "$t/imu.db" "$t/old.db"
sqlite3 "$t/old.db" "ALTER TABLE modes DROP COLUMN heavy_wire_full_drag_zeta" || fail "old.db"
head -2 "$t/imu/manifest" > "$t/imu/two"
TOWREPLAY=$B/bin/towreplay TOWID=$B/bin/towid sh tools/fleet.sh -d "$t/old.db" -o "$t/oldsum" "$t/imu/two" > "$t/old.out" 2>&1 ||
    { cat "$t/old.out"; fail "fleet.sh into a database of the earlier table"; }
[ "$(sqlite3 "$t/old.db" "SELECT count(*) FROM modes WHERE heavy_wire_full_drag_zeta IS NOT NULL")" -gt 0 ] &&
    [ "$(sqlite3 "$t/old.db" "SELECT count(*) FROM modes")" -eq "$nm" ] ||
    fail "the earlier table: no full-drag heavy wire's damping, or the modes' count changed"
echo "  a database of the earlier table gains heavy_wire_full_drag_zeta and keeps its $nm modes"
# fleet_id.sql's rule is towid's: with each sortie its own body and every
# mode in one airspeed band, the pooled verdict of a sortie is the one
# towid gave it: the same drag law (or neither, or not enough data), the
# same number of compared modes and the named model's chi-square within 0.01 +
# 1e-4 of it (the table holds towid's numbers to 6 digits, and the paper
# and the lumped quasi-static wire can differ in the fourth)
cp "$t/imu.db" "$t/each.db"
sqlite3 "$t/each.db" "UPDATE sorties SET body = log; UPDATE modes SET tas_mps = 55" || fail "each.db"
sqlite3 -separator '|' "$t/each.db" < tools/fleet_id.sql > "$t/each.sql" || fail "fleet_id.sql on each.db"
sqlite3 -separator '|' "$t/each.db" "SELECT log, json(result) FROM identified" > "$t/each.towid"
/usr/bin/python3 - "$t/each.sql" "$t/each.towid" <<'PY' || fail "fleet_id.sql's verdict of a sortie alone is not towid's"
import json, sys
law = lambda v: v["drag_law"] or v["model"]
sql = {}
for l in open(sys.argv[1]):
    f = l.rstrip("\n").split("|")
    if len(f) == 11: sql[f[0]] = (int(f[2]), float(f[4]), f[10] or f[9])
same = 0
for l in open(sys.argv[2]):
    log, j = l.rstrip("\n").split("|", 1)
    v = json.loads(j)["verdict"]
    named = v["chi2"].get(v["model"])  # the model named, or (neither, not enough data) the best on the compared modes
    c2 = named["compared_chi2"] if named else min(x["compared_chi2"] for x in v["chi2"].values() if x)
    n, s2, w = sql.get(log, (None, float("nan"), None))
    if n != v["compared_modes"] or w != law(v) or not abs(s2 - c2) <= 0.01 + 1e-4 * c2:
        print("  %s: towid %s on %d modes, chi2 %.4g; fleet_id.sql %s on %s, %.4g" % (log, v["model"], v["compared_modes"], c2, w, n, s2))
    else:
        same += 1
print("  fleet_id.sql on each sortie alone: towid's verdict, compared modes and chi-square in %d of %d" % (same, len(sql)))
sys.exit(0 if same == len(sql) == 20 else 1)
PY
# the stand-in rule (tow_verdict.h) in fleet_id.sql, on two bodies of hand-made modes, each 0.2 in
# [0.1, 0.3] (one deviation 0.1 / 1.645), as tests/unit/test_ident.c's: A, the paper best on the six
# every model predicts but missing the two only it does, names the lumped quasi-static wire; B, the
# lumped wire best and missing its point, the paper within its own over 26 modes but not the six: neither
sqlite3 "$t/each.db" "$(/usr/bin/python3 - <<'PY'
sd = 0.1 / 1.645
rows = []
def add(log, name, p, q, f, h, hf):
    n = lambda x: "NULL" if x is None else repr(x)
    rows.append("INSERT INTO modes (log, kind, status, name, tas_mps, zeta, zeta_lo, zeta_hi, paper_zeta, "
                "lumped_quasi_static_zeta, lumped_full_drag_zeta, heavy_wire_zeta, heavy_wire_full_drag_zeta) "
                "VALUES ('%s', 'ambient', 'ok', '%s', 55, 0.2, 0.1, 0.3, %s, %s, %s, %s, %s);"
                % (log, name, n(p), n(q), n(f), n(h), n(hf)))
for i in range(6): add("standin-a", "bowing", 0.19, 0.185, 0.45, 0.3, 0.45)
for i in range(2): add("standin-a", "lateral", 0.6, None, None, None, None)
for i in range(6): add("standin-b", "bowing", 0.2 + 5 ** 0.5 * sd, 0.2 + 2 * sd, 0.6, 0.6, 0.6)
for i in range(20): add("standin-b", "lateral", 0.2, None, None, None, None)
rows.append("INSERT INTO sorties (log, body) VALUES ('standin-a', 'stand-in A'), ('standin-b', 'stand-in B');")
print("\n".join(rows))
PY
)" || fail "the stand-in bodies"
sqlite3 -separator '|' "$t/each.db" < tools/fleet_id.sql | grep '^stand-in' > "$t/standin" || fail "fleet_id.sql on the stand-ins"
grep -q '^stand-in A|50|6|lumped_quasi_static|0.37|.*|lumped_quasi_static|quasi-static$' "$t/standin" &&
    grep -q '^stand-in B|50|6|lumped_quasi_static|24.0|.*|neither|$' "$t/standin" ||
    { cat "$t/standin"; fail "fleet_id.sql's stand-in rule"; }
echo "  fleet_id.sql's stand-in: the lumped wire named for the paper that misses its own modes; neither where the paper fits only its own"

# ---- one damping-against-length plot per body from the pooled modes
# (tools/fleet_plot.sh): a PNG each, holding every mode the pooled verdict
# counts (the count from SQL with fleet_id.sql's rule); a body whose
# sorties name two configurations refused, the other still plotted ----
TOWID=$B/bin/towid sh tools/fleet_plot.sh -d "$t/imu.db" -o "$t/plots" > "$t/plot.out" 2>&1 ||
    { cat "$t/plot.out"; fail "fleet_plot.sh"; }
for body in "R&M 1312 typical body (SPEC 5 example)" "full-drag body"; do
    png=$t/plots/$(printf '%s' "$body" | tr -c 'A-Za-z0-9._-' '_').png
    file "$png" | grep -q "PNG image data, 2000 x 950" || fail "no two-airspeed plot for $body: $(file "$png")"
    q=$(sqlite3 "$t/imu.db" "SELECT count(*) FROM modes m JOIN sorties s USING (log) WHERE s.body = '$body'
        AND m.status != 'not enough data' AND m.name IN ('pendulum', 'bowing', 'pitching', 'lateral') AND m.zeta_lo IS NOT NULL")
    [ "$q" -gt 40 ] && grep -q "$png: $q measured modes, 2 airspeeds" "$t/plot.out" ||
        { cat "$t/plot.out"; fail "the plot of $body does not hold its $q pooled modes"; }
done
cp "$t/imu.db" "$t/two.db"
sqlite3 "$t/two.db" "UPDATE sorties SET config_sha256 = 'another' WHERE log LIKE '%/q3.log'"
TOWID=$B/bin/towid sh tools/fleet_plot.sh -d "$t/two.db" -o "$t/plots2" > "$t/plot2.out" 2>&1
[ $? -eq 1 ] && grep -q "R&M 1312 typical body (SPEC 5 example)': its sorties name 2 configurations" "$t/plot2.out" &&
    [ ! -e "$t/plots2/R_M_1312_typical_body__SPEC_5_example_.png" ] && [ -s "$t/plots2/full-drag_body.png" ] ||
    { cat "$t/plot2.out"; fail "a body of two configurations"; }
echo "  tools/fleet_plot.sh: one plot per body with every pooled mode; a body of two configurations refused"

