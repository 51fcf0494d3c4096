#!/bin/sh
# Configuration errors name the file, the line and the key.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
n=0
try() { # description, sed expression applied to the example, expected text
    n=$((n + 1))
    sed "$2" examples/sortie.ini > "$t/c$n.ini"
    out=$("$B/bin/towreplay" --config "$t/c$n.ini" /dev/null 2>&1); rc=$?
    [ $rc -eq 3 ] || { echo "$1: exit $rc, want 3"; exit 1; }
    printf '%s\n' "$out" | grep -qF "$3" || { echo "$1: want '$3', got: $out"; exit 1; }
}
try "negative mass" 's/^mass_kg = 20/mass_kg = -20/' "c1.ini:7: [body] mass_kg: mass_kg must be > 0"
try "unstable body" 's/^cma = -0.54.*/cma = 0.2/' "c2.ini:13: [body] cma: cma must be < 0 (cma >= 0: body is statically unstable)"
try "zero diameter" 's/^diameter_m = 0.003/diameter_m = 0/' "c3.ini:17: [wire] diameter_m: diameter_m must be > 0"
try "negative margin" 's/^margin = 0.1 .*/margin = -0.1/' "[advisor] margin: margin must be in [0, 10]"
try "unknown key" 's/^cd = 0.34.*/cdd = 0.34/' "c5.ini:11: [body] cdd: unknown key"
try "unknown section" 's/^\[wire\]/[wires]/' "c6.ini:16: [wires]: unknown section (body, wire, limits, advisor, monitor, tolerance, can, watch)"
try "not a number" 's/^czw = 3.4.*/czw = 3,4/' "c7.ini:12: [body] czw: '3,4' is not a number"
try "nan" 's/^czw = 3.4.*/czw = nan/' "[body] czw: 'nan' is not a finite number"
try "huge" 's/^czw = 3.4.*/czw = 1e99/' "[body] czw: '1e99' is not a finite number in float range"
try "missing key" '/^cmq/d' "c10.ini:0: [body] cmq: missing"
try "duplicate key" 's/^cd = 0.34.*/cd = 0.34\ncd = 0.35/' "c11.ini:12: [body] cd: given twice (first on line 11)"
try "no value" 's/^cd = 0.34.*/cd =/' "[body] cd: no value"
try "no equals" 's/^cd = 0.34.*/cd 0.34/' "c13.ini:11: expected 'key = value'"
try "bad bool" 's/^\[advisor\]/[advisor]\nallow_isa = maybe/' "[advisor] allow_isa: 'maybe' is not true or false"
try "min over drum" 's/^min_length_m = 10/min_length_m = 500/' "[limits] min_length_m: min_length_m must be >= 0 and below drum_length_m"
try "zero rate" 's/^rate_hz = 10/rate_hz = 0/' "[advisor] rate_hz: rate_hz must be in (0, 1000]"
# the optional sections: [monitor] and [tolerance] keys out of range (the
# example has 32 lines; hysteresis_m is on line 32, the key lands on 34)
try "tension fraction 1.5" 's/^hysteresis_m = 3/hysteresis_m = 3\n[monitor]\ntension_low_fraction = 1.5/' "c17.ini:34: [monitor] tension_low_fraction: tension_low_fraction must be in (0, 1)"
try "negative low_ms" 's/^hysteresis_m = 3/hysteresis_m = 3\n[monitor]\ntension_low_ms = -1/' "c18.ini:34: [monitor] tension_low_ms: tension_low_ms must be in [0, 60000]"
try "zero tension tolerance" 's/^hysteresis_m = 3/hysteresis_m = 3\n[monitor]\ntension_tolerance = 0/' "c19.ini:34: [monitor] tension_tolerance: tension_tolerance must be in (0, 10]"
try "persist too long" 's/^hysteresis_m = 3/hysteresis_m = 3\n[monitor]\ntension_persist_ms = 1e6/' "c20.ini:34: [monitor] tension_persist_ms: tension_persist_ms must be in [0, 600000]"
try "negative accuracy" 's/^hysteresis_m = 3/hysteresis_m = 3\n[monitor]\ntension_accuracy_n = -2/' "c21.ini:34: [monitor] tension_accuracy_n: tension_accuracy_n must be >= 0"
try "tolerance 0.5" 's/^hysteresis_m = 3/hysteresis_m = 3\n[tolerance]\ncd = 0.5/' "c22.ini:34: [tolerance] cd: the cd tolerance must be in [0, 0.5)"
try "negative tolerance" 's/^hysteresis_m = 3/hysteresis_m = 3\n[tolerance]\npitch_inertia = -0.1/' "c23.ini:34: [tolerance] pitch_inertia: the pitch_inertia tolerance must be in [0, 0.5)"
try "unknown tolerance key" 's/^hysteresis_m = 3/hysteresis_m = 3\n[tolerance]\nmass = 0.1/' "c24.ini:34: [tolerance] mass: unknown key"
try "node 0" 's/^hysteresis_m = 3/hysteresis_m = 3\n[can]\nnode_tas = 0/' "c25.ini:34: [can] node_tas: '0' is not a node-ID (a whole number 1 .. 255)"
try "node 256" 's/^hysteresis_m = 3/hysteresis_m = 3\n[can]\nnode_cable = 256/' "c26.ini:34: [can] node_cable: '256' is not a node-ID"
try "node 10.5" 's/^hysteresis_m = 3/hysteresis_m = 3\n[can]\nnode_id = 10.5/' "c27.ini:34: [can] node_id: '10.5' is not a node-ID"
try "unknown node key" 's/^hysteresis_m = 3/hysteresis_m = 3\n[can]\nnode_altitude = 3/' "c28.ini:34: [can] node_altitude: unknown key"
printf 'mass_kg = 20\n' > "$t/o.ini"
out=$("$B/bin/towreplay" --config "$t/o.ini" /dev/null 2>&1)
printf '%s' "$out" | grep -qF "o.ini:1: mass_kg: key outside any [section]" || { echo "outside section: $out"; exit 1; }
echo "$n bad configurations refused with file:line [section] key"
