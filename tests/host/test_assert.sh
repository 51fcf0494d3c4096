#!/bin/sh
# TOW_ASSERT (firmware/tow_port.h): with TOW_ASSERT_HOOK (our builds) a
# failed invariant reaches the platform's tow_assert_failed, which on the
# host says where and aborts; without the hook it compiles to nothing and
# does not evaluate its argument.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/a.c" <<'C'
#include "tow_port.h"
static int calls;
static int side(void) { return ++calls; }
int main(void)
{
    TOW_ASSERT(side() == 1); /* holds where it is evaluated */
    TOW_ASSERT(calls == 2);  /* fails where it is evaluated */
    return calls == 0 ? 0 : 7;
}
C
cc -std=c99 -Ifirmware -DTOW_ASSERT_HOOK "$t/a.c" host_sim/support/tow_assert.c -o "$t/on" || exit 1
cc -std=c99 -Ifirmware "$t/a.c" -o "$t/off" || exit 1
"$t/on" 2> "$t/err"; rc=$?
[ $rc -eq 134 ] || { echo "hook on: exit $rc, want 134 (abort)"; exit 1; }
grep -q "internal invariant failed at .*a.c:7" "$t/err" || { cat "$t/err"; exit 1; }
"$t/off"; rc=$?
[ $rc -eq 0 ] || { echo "hook off: exit $rc, want 0 (the argument not evaluated)"; exit 1; }
n=$(grep -c "TOW_ASSERT(" firmware/*.c | awk -F: '{s += $2} END {print s}')
echo "a failed invariant aborts with file:line under the hook, costs nothing without it; $n invariants in firmware/"
