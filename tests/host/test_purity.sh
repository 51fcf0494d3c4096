#!/bin/sh
# firmware/ is freestanding-friendly: no allocator, no stdio, no OS headers;
# system headers only in tow_port.h; the objects reference no allocator or
# stdio symbol.
B=${1:-build}
bad=0
hits=$(grep -nE '\b(malloc|calloc|realloc|free|printf|fprintf|sprintf|puts|fopen)\s*\(' firmware/*.c firmware/*.h)
[ -z "$hits" ] || { echo "allocator/stdio calls in firmware/:"; echo "$hits"; bad=1; }
sys=$(grep -nE '#\s*include\s*<' firmware/*.c firmware/*.h | grep -v '^firmware/tow_port.h:')
[ -z "$sys" ] || { echo "system headers outside tow_port.h:"; echo "$sys"; bad=1; }
os=$(grep -nE '#\s*include\s*<(stdio|stdlib|unistd|string|time|pthread|sys/|linux/|fcntl|signal)' firmware/tow_port.h)
[ -z "$os" ] || { echo "OS/stdio headers in tow_port.h:"; echo "$os"; bad=1; }
for o in "$B"/firmware/*.o; do
    u=$(nm -u "$o" | awk '{print $NF}' | grep -E '^(malloc|calloc|realloc|free|printf|puts|fprintf|sprintf|putchar|fopen|fwrite|write|abort|exit)$')
    [ -z "$u" ] || { echo "$o references: $u"; bad=1; }
done
ext=$(for o in "$B"/firmware/*.o; do nm -u "$o" | awk '{print $NF}'; done | sort -u | grep -v '^tow_' | tr '\n' ' ')
# nothing outside the core: no libm either (tow_math.c), so host and target agree bit for bit
[ -z "$ext" ] || { echo "core objects reference symbols outside firmware/: $ext"; bad=1; }
[ -n "$ext" ] || echo "core objects reference no symbol outside firmware/ (no libc, no libm)"
exit $bad
