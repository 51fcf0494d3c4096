#!/bin/sh
# examples/sortie.log is towsim's output for examples/sortie.scn, byte for byte.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
"$B/bin/towsim" examples/sortie.scn --config examples/sortie.ini --candump "$t/s.log" || exit 1
cmp "$t/s.log" examples/sortie.log || { echo "examples/sortie.log differs from towsim's output (make example-log)"; exit 1; }
echo "examples/sortie.log: $(wc -l < examples/sortie.log) lines, identical to towsim's output"
