#!/usr/bin/env python3
"""A wire table with one bit flipped, as flash corruption would leave it:
the Nth float literal of firmware/tow_wire_table.c with bit B of its IEEE
single inverted (tests/host/test_bit.sh, the target's flipped image).

  flip_table.py IN.c OUT.c [N [B]]   (default N 1000, B 3)
"""
import re
import struct
import sys

src = open(sys.argv[1]).read()
n = int(sys.argv[3]) if len(sys.argv) > 3 else 1000
b = int(sys.argv[4]) if len(sys.argv) > 4 else 3
body = src.index("tow_wire_tbl[")
lits = list(re.finditer(r"-?[0-9][0-9.e+-]*f\b", src[body:]))
m = lits[n]
v = float(m.group(0)[:-1])
u = struct.unpack("<I", struct.pack("<f", v))[0] ^ (1 << b)
w = struct.unpack("<f", struct.pack("<I", u))[0]
a, e = body + m.start(), body + m.end()
out = src[:a] + "%.9gf" % w + src[e:]
open(sys.argv[2], "w").write(out)
sys.stderr.write("flipped bit %d of entry %d: %s -> %.9g\n" % (b, n, m.group(0), w))
