#!/bin/sh
# Debian packages the build and the tests need; run as root (CI, fresh machine).
# Only what is missing is installed, so it is quick on a machine that has them.
set -e
pkgs="build-essential libcmocka-dev gnuplot-nox valgrind can-utils python3-can
      qemu-system-x86 qemu-system-arm busybox-static kmod cpio
      gcc-arm-none-eabi libnewlib-arm-none-eabi clang clang-tidy cppcheck"
missing=""
for p in $pkgs; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
    echo "installing:$missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    # shellcheck disable=SC2086
    apt-get install -y -q --no-install-recommends $missing
fi
