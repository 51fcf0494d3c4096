#!/usr/bin/env python3
"""size_report.py TGT [--check] - memory report of the MCU build.

Flash (code, tables) and RAM (.data, .bss) of the firmware core's objects,
from arm-none-eabi-size; the worst-case stack of each public entry point
along its deepest call chain, from GCC's -fstack-usage frames joined by the
-fcallgraph-info call graph (no recursion allowed: a cycle is an error; a
callee with no frame information is an error, so nothing is left out).
--check fails (exit 1) when a budget is exceeded. The budgets and the
tools come from the MCU's make file (linker/$(MCU).mk) through the
environment the Makefile exports: BUDGET_FLASH, BUDGET_RAM, BUDGET_STACK,
MCU_SIZE, MCU_NM, MCU_NAME, MCU_FW_OBJ (the core's objects).
"""
import glob
import os
import re
import subprocess
import sys

def env(name):
    v = os.environ.get(name)
    if not v:
        sys.exit("size_report.py: %s not set (run it through make: make size)" % name)
    return v


BUDGET_RAM, BUDGET_STACK, BUDGET_FLASH = int(env("BUDGET_RAM")), int(env("BUDGET_STACK")), int(env("BUDGET_FLASH"))
SIZE, NM, MCU_NAME = env("MCU_SIZE"), env("MCU_NM"), env("MCU_NAME")
ENTRIES = ["tow_app_tick", "tow_app_rx", "tow_app_rx_decoded", "tow_app_init", "tow_app_reconfigure", "tow_adv_update",
           "tow_adv_update_partial", "tow_adv_complete", "tow_adv_init", "tow_adv_set_input",
           "tow_config_validate", "tow_watch_sample", "tow_watch_tune", "tow_watch_check_missing"]


def sizes(objs):
    out = subprocess.run([SIZE, "-A"] + objs, check=True, capture_output=True,
                         text=True).stdout
    res, cur = {}, None
    for line in out.splitlines():
        m = re.match(r"^(\S+)\s+:", line)
        if m:
            cur = os.path.basename(m.group(1))
            res[cur] = {"text": 0, "rodata": 0, "data": 0, "bss": 0}
            continue
        f = line.split()
        if cur and len(f) >= 2 and f[1].isdigit():
            sec, n = f[0], int(f[1])
            for k in ("text", "rodata", "data", "bss"):
                if sec == "." + k or sec.startswith("." + k + "."):
                    res[cur][k] += n
    return res


def callgraph(cis):
    frame, edges = {}, {}
    for ci in cis:
        txt = open(ci).read()
        for m in re.finditer(r'node: \{ title: "([^"]+)" label: "([^"]*)"', txt):
            title, label = m.group(1), m.group(2)
            s = re.search(r"\\n(\d+) bytes \((\w+)\)", label)
            if s:
                if s.group(2) != "static":
                    sys.exit("stack of %s is %s, not static" % (title, s.group(2)))
                frame[title] = int(s.group(1))
        for m in re.finditer(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', txt):
            edges.setdefault(m.group(1), set()).add(m.group(2))
    return frame, edges


def worst(fn, frame, edges, stack):
    if fn in stack:
        sys.exit("recursion: " + " -> ".join(stack + [fn]))
    if fn not in frame:
        sys.exit("no stack information for %s (called from %s)" % (fn, stack[-1] if stack else "?"))
    best, path = 0, []
    for callee in sorted(edges.get(fn, ())):
        d, p = worst(callee, frame, edges, stack + [fn])
        if d > best:
            best, path = d, p
    return frame[fn] + best, [fn] + path


def short(name):
    return name.split(":")[-1]


def main():
    tgt = sys.argv[1] if len(sys.argv) > 1 else "build/target"
    check = "--check" in sys.argv
    # the core's objects as the Makefile lists them (a glob would count a
    # stale object of a file that no longer exists)
    objs = sorted(env("MCU_FW_OBJ").split())
    sz = sizes(objs)
    code = sum(v["text"] for v in sz.values())
    tables = sz.get("tow_wire_table.o", {}).get("rodata", 0)
    other_ro = sum(v["rodata"] for k, v in sz.items() if k != "tow_wire_table.o")
    ram_d = sum(v["data"] for v in sz.values())
    ram_b = sum(v["bss"] for v in sz.values())
    print("%s memory report (-O2, core = firmware/*.c)" % MCU_NAME)
    print("  %-34s %8s" % ("", "bytes"))
    print("  %-34s %8d" % ("flash: core code (.text)", code))
    print("  %-34s %8d" % ("flash: wire table (const)", tables))
    print("  %-34s %8d" % ("flash: other constants", other_ro))
    print("  %-34s %8d   budget %d" % ("flash: code + tables", code + tables + other_ro, BUDGET_FLASH))
    print("  %-34s %8d" % ("RAM: core .data", ram_d))
    print("  %-34s %8d" % ("RAM: core .bss", ram_b))
    print("  %-34s %8d   budget %d" % ("RAM: core .data + .bss", ram_d + ram_b, BUDGET_RAM))
    elf = os.path.join(tgt, "selftest.elf")
    nm = subprocess.run([NM, "-S", elf], capture_output=True, text=True).stdout
    adv = [int(l.split()[1], 16) for l in nm.splitlines() if l.endswith(" adv")]
    if adv:
        print("  (the advisor's state, a tow_adv_t, belongs to the caller: %d bytes in the"
              " self-test's .bss)" % adv[0])
    print("  per object (text / rodata / data / bss):")
    for k in sorted(sz):
        v = sz[k]
        print("    %-22s %7d %7d %5d %5d" % (k, v["text"], v["rodata"], v["data"], v["bss"]))
    # the core's graph, plus libc_min's memcpy / memset that struct copies
    # call and the platform's tow_assert_failed (self-test, semihosting)
    frame, edges = callgraph([o[:-2] + ".ci" for o in objs] +
                             [os.path.join(tgt, "hal", n + ".ci") for n in ("libc_min", "selftest", "semihost")])
    print("worst-case stack per entry point (own frames along the deepest call chain):")
    deepest = 0
    for e in ENTRIES:
        d, p = worst(e, frame, edges, [])
        deepest = max(deepest, d)
        print("  %-20s %5d bytes  %s" % (e, d, " -> ".join("%s(%d)" % (short(f), frame[f]) for f in p)))
    print("  %-20s %5d bytes   budget %d" % ("deepest", deepest, BUDGET_STACK))
    # the SLCAN image (hal/cortex_m/slcan_app.c): main's deepest chain over
    # the core and the image's own objects; tow_loop_once's indirect calls
    # are the image's clock and hal_can_t (hal_slcan_uart.c)
    img = os.environ.get("SLCAN_IMAGE_OBJ", "").split()
    image_over = False
    if img:
        f2, e2 = callgraph([o[:-2] + ".ci" for o in objs + img])
        drv = ["hal/cortex_m/hal_slcan_uart.c:drv_recv", "hal/cortex_m/hal_slcan_uart.c:drv_send", "hal_slcan_now_ms"]
        # (an indirect call anywhere else on main's chains has no frame: worst() stops there)
        loop = e2.get("tow_loop_once", set())
        if "__indirect_call" in loop:
            loop.discard("__indirect_call")
            loop.update(drv)
        d, p = worst("main", f2, e2, [])
        ld = open(os.environ.get("MCU_LDSCRIPT", "linker/cortex_m4f.ld")).read()
        room = int(re.search(r"STACK_SIZE = (\d+)K", ld).group(1)) * 1024 - int(re.search(r"STACK_GUARD = (\d+)", ld).group(1))
        print("  %-20s %5d bytes  %s (the SLCAN image; its stack %d bytes above the guard)"
              % ("main", d, " -> ".join("%s(%d)" % (short(f), f2[f]) for f in p), room))
        image_over = d > room
    bad = []
    if code + tables + other_ro > BUDGET_FLASH:
        bad.append("flash")
    if ram_d + ram_b > BUDGET_RAM:
        bad.append("RAM")
    if deepest > BUDGET_STACK:
        bad.append("stack")
    if image_over:
        bad.append("the SLCAN image's stack")
    if check and bad:
        sys.exit("budget exceeded: " + ", ".join(bad))
    if check:
        print("all budgets met")


main()
