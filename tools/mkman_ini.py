#!/usr/bin/python3
"""mkman_ini.py docs/configuration.md VERSION DATE > towadvisor.ini.5 - the configuration
file's man page, generated from its one source: docs/configuration.md's table under
"Configuration (INI, SI units)" (section, key, meaning, valid range), so the
page and the documentation cannot disagree."""
import re
import sys


def roff(text):
    text = text.replace("\\|", "|").replace("`", "").replace("**", "")
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return re.sub(r"^([.'])", r"\\&\1", text)


def main():
    readme, version, date = sys.argv[1:4]
    lines = open(readme).read().split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("## Configuration"))
    rows, intro, i = [], [], start + 1
    while not lines[i].startswith("| section"):
        if lines[i].strip() and not lines[i].startswith("<!--"):
            intro.append(lines[i].strip())
        i += 1
    i += 2
    while lines[i].startswith("|"):
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", lines[i])[1:-1]]
        rows.append(cells)
        i += 1
    out = [
        '.TH TOWADVISOR.INI 5 "%s" "towadvisor %s" "File Formats"' % (date, version),
        ".SH NAME",
        "towadvisor.ini \\- the towadvisor configuration file (body, wire, limits, advisor)",
        ".SH SYNOPSIS",
        ".I /etc/towadvisor/IFACE.ini",
        ".SH DESCRIPTION",
        "An INI file in SI units, read by",
        ".BR towadvd (8),",
        ".BR towreplay (1),",
        ".BR towsim (1),",
        ".BR towplan (1)",
        "and",
        ".BR towview (1).",
        "Lines are",
        ".BI [ section ]",
        "or",
        ".IB key \" = \" value\\fR,",
        "with comments after",
        ".B ;",
        "or",
        ".BR # .",
        ".PP",
        roff(" ".join(intro)),
        ".SH KEYS",
    ]
    section = None
    for sec, key, meaning, valid in rows:
        if sec != section:
            out += [".SS [%s]" % sec]
            section = sec
        out += [".TP", ".B " + roff(key), roff(meaning) + ".", "Valid: " + roff(valid) + "."]
    out += [
        ".SH FILES",
        ".TP",
        ".I /etc/towadvisor/sortie.ini",
        "the typical body of R&M 1312 (Glauert, 1930); copy it to",
        ".I /etc/towadvisor/can0.ini",
        "for",
        ".BR towadvd@can0.service .",
        ".SH SEE ALSO",
        ".BR towadvd (8),",
        ".BR towreplay (1),",
        ".BR towplan (1)",
    ]
    print("\n".join(out))


if __name__ == "__main__":
    main()
