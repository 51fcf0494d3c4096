#!/usr/bin/env python3
"""dbc_decode.py DBC LOG - a test-only DBC reader, independent of the C
codec: parses BO_ / SG_ / VAL_ / SIG_VALTYPE_ lines and decodes every frame
of a candump log by the DBC alone (Motorola bit order for @0, Intel for @1;
IEEE float where SIG_VALTYPE_ says 1). Prints one line per frame:
  t message signal=value ... (values %.9g: a float32 round-trips; NaN 'nan')."""
import re
import struct
import sys


def load(path):
    msgs, vt, vals = {}, {}, {}
    cur = None
    for line in open(path):
        m = re.match(r"^BO_ (\d+) (\w+): (\d+) (\w+)", line)
        if m:
            cur = int(m.group(1))
            msgs[cur] = {"name": m.group(2), "dlc": int(m.group(3)), "sigs": []}
            continue
        m = re.match(r"^ SG_ (\w+) : (\d+)\|(\d+)@([01])([+-]) \(([^,]+),([^)]+)\) \[[^]]*\] \"([^\"]*)\"", line)
        if m and cur is not None:
            msgs[cur]["sigs"].append(dict(name=m.group(1), start=int(m.group(2)), len=int(m.group(3)),
                                          intel=m.group(4) == "1", signed=m.group(5) == "-",
                                          factor=float(m.group(6)), offset=float(m.group(7)), unit=m.group(8)))
            continue
        m = re.match(r"^SIG_VALTYPE_ (\d+) (\w+) : ([12]);", line)
        if m:
            vt[(int(m.group(1)), m.group(2))] = int(m.group(3))
            continue
        m = re.match(r"^VAL_ (\d+) (\w+) (.*);", line)
        if m:
            vals[(int(m.group(1)), m.group(2))] = {int(k): v for k, v in re.findall(r'(\d+) "([^"]*)"', m.group(3))}
    return msgs, vt, vals


def raw_bits(data, sig):
    """the signal's raw value, by the DBC's bit numbering"""
    v = 0
    if sig["intel"]:
        for k in range(sig["len"]):
            b = sig["start"] + k
            v |= ((data[b // 8] >> (b % 8)) & 1) << k
    else:
        # Motorola: start is the MSB; walk down within a byte, then to the next byte's bit 7
        b = sig["start"]
        for _ in range(sig["len"]):
            v = (v << 1) | ((data[b // 8] >> (b % 8)) & 1)
            b = b - 1 if b % 8 else b + 15
    return v


def decode(msgs, vt, vals, fid, data):
    m = msgs[fid]
    out = {}
    for s in m["sigs"]:
        r = raw_bits(data, s)
        if vt.get((fid, s["name"])) == 1:
            v = struct.unpack(">f", r.to_bytes(4, "big"))[0]
        else:
            if s["signed"] and r >> (s["len"] - 1):
                r -= 1 << s["len"]
            v = r * s["factor"] + s["offset"]
        out[s["name"]] = v
        if (fid, s["name"]) in vals and int(v) in vals[(fid, s["name"])]:
            out[s["name"] + "_text"] = vals[(fid, s["name"])][int(v)]
    return m["name"], out


def fmt(v):
    if isinstance(v, str):
        return v
    if v != v:
        return "nan"
    return "%.9g" % v


def main():
    msgs, vt, vals = load(sys.argv[1])
    unknown = 0
    for line in open(sys.argv[2]):
        m = re.match(r"^\((\d+\.\d+)\) \S+ ([0-9A-F]{3})#([0-9A-F]*)$", line.strip())
        if not m:
            continue
        fid = int(m.group(2), 16)
        data = bytes.fromhex(m.group(3))
        if fid not in msgs or len(data) != msgs[fid]["dlc"]:
            unknown += 1
            continue
        name, sig = decode(msgs, vt, vals, fid, data)
        print(m.group(1), name, " ".join("%s=%s" % (k, fmt(v)) for k, v in sig.items()))
    if unknown:
        print("frames not in the DBC: %d" % unknown, file=sys.stderr)
        sys.exit(1)


main()
