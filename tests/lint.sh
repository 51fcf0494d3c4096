#!/bin/sh
# make lint: cppcheck and clang-tidy over firmware/, hal/, the INI loader,
# the log readers (they parse files from outside) and the lumped-mass
# model (host_sim/tow_lumped.c: its results go on the card), warnings as
# errors (configuration: .clang-tidy; the cppcheck flags below), and MISRA
# C:2012 over firmware/ against its deviation list (tests/misra.sh,
# docs/misra.md).
set -e
READERS="host_sim/tow_lines.c host_sim/tow_logrd.c host_sim/tow_candump.c host_sim/tow_csvlog.c host_sim/tow_asc.c
         host_sim/tow_trc.c host_sim/tow_blf.c host_sim/tow_sqlite.c host_sim/tow_zlog.c"
READERS="$READERS host_sim/tow_lumped.c"
SRC="firmware/*.c hal/*.c hal/linux/*.c hal/fake/*.c host_sim/tow_ini.c $READERS"
cppcheck --enable=warning,style,performance,portability --std=c99 -DTOW_ASSERT_HOOK --inline-suppr --error-exitcode=1 -q \
    -Ifirmware -Ihost_sim -Ihal -Ihal/linux -Ihal/fake -Ihal/cortex_m --suppress=missingIncludeSystem $SRC hal/cortex_m/*.c
echo "cppcheck: clean"
for f in firmware/*.c; do
    clang-tidy -quiet "$f" -- -std=c99 -Ifirmware -fno-math-errno -DTOW_ASSERT_HOOK 2>/dev/null
done
for f in hal/*.c hal/linux/*.c hal/fake/*.c host_sim/tow_ini.c $READERS; do
    clang-tidy -quiet "$f" -- -std=gnu11 -DTOW_ASSERT_HOOK -Ifirmware -Ihost_sim -Ihal -Ihal/linux -Ihal/fake 2>/dev/null
done
echo "clang-tidy: clean"
sh tests/misra.sh
