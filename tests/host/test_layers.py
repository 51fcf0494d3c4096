#!/usr/bin/python3
"""test_layers.py - every quoted #include against the floors.

The Makefile's SEES_<folder> lists (`make -s floors`) say which folders a
folder's sources may include from; the compiler enforces them already (each
folder is compiled with its own -I list), and this names the violation in
words: for each .c and .h under the listed folders, each `#include "x.h"`
must resolve (the file's own folder first, as the compiler does) to a header
in a folder on its list, and nothing outside tests/ may reach into tests/.
Prints one line per violation and exits 1, or a summary and exits 0.
"""
import os
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def floors():
    out = subprocess.run(["make", "-s", "--no-print-directory", "floors"], check=True, capture_output=True,
                         text=True).stdout
    table = {}
    for line in out.splitlines():
        folder, _, sees = line.partition(":")
        table[folder.strip()] = sees.split()
    return table


def main():
    table = floors()
    headers = {}  # basename -> folders holding it
    for folder in table:
        for name in os.listdir(folder):
            if name.endswith(".h"):
                headers.setdefault(name, []).append(folder)
    bad, n_files, n_inc = [], 0, 0
    for folder, sees in sorted(table.items()):
        for name in sorted(os.listdir(folder)):
            if not name.endswith((".c", ".h")):
                continue
            path = os.path.join(folder, name)
            n_files += 1
            for inc in INCLUDE.findall(open(path, encoding="utf-8", errors="replace").read()):
                n_inc += 1
                if "/" in inc:  # a path relative to the file
                    where = os.path.normpath(os.path.dirname(os.path.join(folder, inc)))
                    found = [where] if os.path.exists(os.path.join(folder, inc)) else []
                else:
                    found = [folder] if os.path.exists(os.path.join(folder, inc)) else headers.get(inc, [])
                if not found:
                    bad.append("%s: includes \"%s\", which no listed folder holds" % (path, inc))
                    continue
                # as the compiler searches: the file's folder, then its list; else the offender
                target = next((f for f in found if f == folder or f in sees), found[0])
                if target.startswith("tests") and not folder.startswith("tests"):
                    bad.append("%s: includes \"%s\" from %s: nothing outside tests/ includes tests/" %
                               (path, inc, target))
                elif target != folder and target not in sees:
                    bad.append("%s: includes \"%s\" from %s, which is not on %s's list (%s): a lower floor "
                               "reaching a higher one" % (path, inc, target, folder, " ".join(sees)))
    for b in bad:
        print(b)
    if bad:
        return 1
    print("layers: %d includes in %d files, each from its folder's list (%d folders)" % (n_inc, n_files, len(table)))
    return 0


sys.exit(main())
