#!/bin/sh
# The committed table regenerates byte for byte from towgen.
B=${1:-build}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$B/bin/towgen" > "$tmp" || { echo "towgen failed"; exit 1; }
if ! cmp -s "$tmp" firmware/tow_wire_table.c; then
    echo "firmware/tow_wire_table.c differs from towgen's output (run make tables):"
    diff "$tmp" firmware/tow_wire_table.c | head -20
    exit 1
fi
echo "firmware/tow_wire_table.c: $(wc -c < firmware/tow_wire_table.c) bytes, identical to towgen's output"
