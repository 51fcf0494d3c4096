#!/usr/bin/python3
"""mkconfig_doc.py [--check] HEADER DOC - the configuration's key table in
DOC (docs/configuration.md), made from TOW_CONFIG_LIST in HEADER
(firmware/tow_config.h): one row per key, between the lines
<!-- keys: generated ... --> and <!-- end of keys -->. `make config-doc`
rewrites it; --check exits 1 when DOC is not what it would write (a test).
towadvisor.ini(5) is made from the same table (tools/mkman_ini.py)."""
import re
import sys

BEGIN = "<!-- keys: generated from firmware/tow_config.h by tools/mkconfig_doc.py (make config-doc) -->"
END = "<!-- end of keys -->"
COLS = ["section", "key", "field", "type", "unit", "need", "deflt", "check", "lo", "hi", "err", "first", "text",
        "meaning"]


def rows(header):
    text = open(header).read()
    start = text.index("#define TOW_CONFIG_LIST(X)")
    body, i = [], text.index("\n", start) + 1
    while True:  # the macro's lines: each ends in a backslash but the last
        j = text.index("\n", i)
        line = text[i:j]
        body.append(line.rstrip().rstrip("\\"))
        if not line.rstrip().endswith("\\"):
            break
        i = j + 1
    src = "\n".join(body)
    out, k = [], 0
    while True:
        k = src.find("X(", k)
        if k < 0:
            break
        args, cur, depth, p, in_str = [], "", 0, k + 2, False
        while True:
            ch = src[p]
            if in_str:
                cur += ch
                if ch == "\\":
                    cur += src[p + 1]
                    p += 1
                elif ch == '"':
                    in_str = False
            elif ch == '"':
                in_str, cur = True, cur + ch
            elif ch in "([":
                depth, cur = depth + 1, cur + ch
            elif ch in ")]" and depth > 0:
                depth, cur = depth - 1, cur + ch
            elif ch == ")":
                args.append(cur.strip())
                break
            elif ch == "," and depth == 0:
                args.append(cur.strip())
                cur = ""
            else:
                cur += ch
            p += 1
        if len(args) != len(COLS):
            raise SystemExit("%s: a row of TOW_CONFIG_LIST has %d columns, not %d: %s" % (header, len(args), len(COLS),
                                                                                       args[:2]))
        row = dict(zip(COLS, args))
        for c in ("section", "key", "unit", "text", "meaning"):  # C string literals, adjacent ones joined
            row[c] = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', row[c]))
        out.append(row)
        k = p
    return out


def num(v):
    v = v.rstrip("f")
    return v[:-2] if v.endswith(".0") else v


def valid(r):
    c, lo, hi = r["check"], num(r["lo"]), num(r["hi"])
    if r["type"] == "B":
        return "true/false (also yes/no, 1/0)"
    if r["type"] == "T":
        return "printable ASCII, at most 63 characters"
    return {"GT": "> %s" % lo, "GE": ">= %s" % lo, "LT": "< %s" % lo, "OC": "(%s, %s]" % (lo, hi),
            "OO": "(%s, %s)" % (lo, hi), "CC": "[%s, %s]" % (lo, hi), "CO": "[%s, %s)" % (lo, hi),
            "BELOW": ">= 0 and < %s" % r["lo"], "ABOVE": "> %s" % r["lo"],
            "NODE": "a whole number 1-255"}[c]


def table(header):
    lines = [BEGIN, "", "| section | key | meaning | valid |", "| --- | --- | --- | --- |"]
    for r in rows(header):
        meaning = r["meaning"].replace("|", "\\|")
        if r["unit"] != "-":
            meaning += ", %s" % r["unit"]
        if r["need"] == "OPT":
            d = {"true": "true", "false": "false"}.get(r["deflt"], num(r["deflt"]))
            meaning = "optional, default %s: %s" % ("none" if r["type"] == "T" else d, meaning)
        lines.append("| %s | %s | %s | %s |" % (r["section"], r["key"], meaning, valid(r)))
    lines += ["", END]
    return "\n".join(lines)


def main():
    args = sys.argv[1:]
    check = args[:1] == ["--check"]
    if check:
        args = args[1:]
    header, doc = args
    text = open(doc).read()
    if BEGIN not in text or END not in text:
        raise SystemExit("%s: no %s ... %s" % (doc, BEGIN, END))
    new = text[:text.index(BEGIN)] + table(header) + text[text.index(END) + len(END):]
    if check:
        if new != text:
            print("%s: the key table is not what firmware/tow_config.h's list makes (make config-doc)" % doc)
            return 1
        print("%s: the key table is the list's, %d keys" % (doc, len(rows(header))))
        return 0
    open(doc, "w").write(new)
    return 0


sys.exit(main())
