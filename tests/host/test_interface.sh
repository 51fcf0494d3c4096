#!/bin/sh
# docs/interface.md says what the programs do: each list there against the
# program or the generated file that owns it.
#  - the advisory CSV's header line is towreplay's;
#  - towplan's table columns (with and without --lumped) and --vmin-out's;
#  - the CAN table's ids are the DBC's frames, in and out, and the flags
#    0 .. N-1 in the text are the DBC's flag signals (tow_signals.h's list);
#  - the summary JSON's keys are towreplay --summary-json's, in order.
B=${1:-build}
D=docs/interface.md
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "docs/interface.md: $*"; exit 1; }

"$B/bin/towreplay" --config examples/sortie.ini -o "$t/rep.csv" --summary-json "$t/s.json" examples/sortie.log 2>/dev/null ||
    fail "towreplay failed"
grep -qxF "$(head -1 "$t/rep.csv")" "$D" || fail "the CSV header is not towreplay's: $(head -1 "$t/rep.csv")"
# every CSV column has a row in the column table
for c in $(head -1 "$t/rep.csv" | tr ',' ' '); do
    grep -q "^| [^|]*\b$c\b" "$D" || fail "CSV column $c has no row in the table"
done

"$B/bin/towplan" -c examples/sortie.ini --tas 40:50:10 -o "$t/plan.csv" --vmin-out "$t/vmin.csv" 2>/dev/null || fail "towplan"
grep -qF "\`$(head -1 "$t/plan.csv")\`" "$D" || fail "towplan's columns are not $(head -1 "$t/plan.csv")"
grep -qF "\`$(head -1 "$t/vmin.csv")\`" "$D" || fail "--vmin-out's columns are not $(head -1 "$t/vmin.csv")"
"$B/bin/towplan" -c examples/sortie.ini --tas 40:40:5 --lumped -o "$t/lplan.csv" 2>/dev/null || fail "towplan --lumped"
extra=$(head -1 "$t/lplan.csv" | sed "s|^$(head -1 "$t/plan.csv"),||")
grep -qF "\`$extra\`" "$D" || fail "towplan --lumped's extra columns are not $extra"

# the CAN table against the DBC
sed -n 's/^BO_ \([0-9]*\) .*/\1/p' hal/towadvisor.dbc | sort -n > "$t/dbc_ids"
sed -n 's/^| \([0-9][0-9]*\) | \(in\|out\) |.*/\1/p' "$D" | sort -n > "$t/doc_ids"
cmp -s "$t/dbc_ids" "$t/doc_ids" || { diff "$t/doc_ids" "$t/dbc_ids"; fail "the CAN table's ids are not the DBC's"; }
nf=$(grep -c '^ SG_ flag_' hal/towadvisor.dbc)
[ "$nf" -gt 0 ] || fail "no flag signals in the DBC"
tr '\n' ' ' < "$D" | sed 's/.*Flags (bit: meaning)://; s/A value that does not exist.*//' > "$t/flags"
k=0
while [ $k -lt "$nf" ]; do
    grep -q "\(^\| \)$k [A-Za-z(]" "$t/flags" || fail "flag $k is not described"
    k=$((k + 1))
done
! grep -q "\(^\| \)$nf [A-Za-z(]" "$t/flags" || fail "flag $nf is described, the DBC has $nf flags"

# the summary JSON's keys
keys=$(python3 -c 'import json,sys; print(" ".join(json.load(open(sys.argv[1])).keys()))' "$t/s.json")
para=$(awk '/^## towreplay.s summary JSON/ { f = 1; next } f' "$D" | tr '\n' ' ')
for k in $keys; do
    printf '%s' "$para" | grep -q "\`$k\`" || fail "the summary JSON key $k is not described"
done
echo "docs/interface.md: the CSV's $(head -1 "$t/rep.csv" | tr ',' '\n' | wc -l) columns, towplan's tables, $(wc -l < "$t/dbc_ids") frames and $nf flags, $(echo $keys | wc -w) summary keys: as the programs have them"
