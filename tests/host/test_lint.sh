#!/bin/sh
# make lint: cppcheck and clang-tidy over firmware/, hal/, the INI loader,
# the log readers (they parse files from outside) and the lumped-mass
# model (host_sim/models/tow_lumped.c: its results go on the card), warnings as
# errors (configuration: .clang-tidy; the cppcheck flags below), and MISRA
# C:2012 over firmware/ against its deviation list (tests/host/misra.sh,
# docs/misra.md).
set -e
READERS="host_sim/logfmt/tow_lines.c host_sim/logfmt/tow_logrd.c host_sim/logfmt/tow_candump.c host_sim/logfmt/tow_csvlog.c
         host_sim/logfmt/tow_asc.c host_sim/logfmt/tow_trc.c host_sim/logfmt/tow_blf.c host_sim/logfmt/tow_sqlite.c
         host_sim/logfmt/tow_zlog.c"
READERS="$READERS host_sim/models/tow_lumped.c host_sim/models/tow_fly.c"
# the identification and towid: their numbers are set beside the models'
IDENT="host_sim/ident/tow_ssi.c host_sim/ident/tow_frf.c host_sim/ident/tow_sig.c host_sim/ident/tow_synth.c host_sim/ident/tow_segment.c
       host_sim/ident/tow_verdict.c host_sim/models/tow_modes.c host_sim/programs/towid.c host_sim/support/tow_gnuplot.c
       host_sim/support/tow_json.c"
READERS="$READERS $IDENT"
# the daemon and the display: they read the bus, as the readers read files
PROGRAMS="host_sim/programs/towadvd.c host_sim/programs/towview.c"
SRC="firmware/*.c hal/*.c hal/linux/*.c hal/fake/*.c host_sim/support/tow_ini.c $READERS $PROGRAMS"
# every folder's headers (the compiler's own lists are per folder; the tools take the union)
INC=$(make -s --no-print-directory floors | cut -d: -f2 | tr ' ' '\n' | sort -u | sed '/^$/d; s/^/-I/' | tr '\n' ' ')
# both cores: cppcheck's -j, clang-tidy a file a process, two at a time
# shellcheck disable=SC2086
cppcheck -j 2 --enable=warning,style,performance,portability --std=c99 -DTOW_ASSERT_HOOK --inline-suppr --error-exitcode=1 -q \
    $INC --suppress=missingIncludeSystem $SRC hal/cortex_m/*.c
echo "cppcheck: clean"
printf '%s\n' firmware/*.c |
    xargs -P 2 -I{} clang-tidy -quiet {} -- -std=c99 -Ifirmware -fno-math-errno -DTOW_ASSERT_HOOK 2>/dev/null
# shellcheck disable=SC2086
printf '%s\n' hal/*.c hal/linux/*.c hal/fake/*.c host_sim/support/tow_ini.c $READERS $PROGRAMS |
    xargs -P 2 -I{} clang-tidy -quiet {} -- -std=gnu11 -DTOW_ASSERT_HOOK $INC 2>/dev/null
echo "clang-tidy: clean"
sh tests/host/misra.sh
