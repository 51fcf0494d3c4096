#!/bin/sh
# Debian packages the build and the tests need; run as root (CI, fresh machine).
# Only what is missing is installed, so it is quick on a machine that has them.
# "install_deps.sh run": only what `make run` needs.
set -e
if [ "${1:-}" = run ]; then
    pkgs="build-essential gnuplot-nox zlib1g-dev liblzma-dev libsqlite3-dev nettle-dev libsystemd-dev"
else
    pkgs="build-essential libcmocka-dev gnuplot-nox valgrind can-utils python3-can python3
          qemu-system-x86 qemu-system-arm busybox-static kmod cpio iproute2 time
          gcc-arm-none-eabi libnewlib-arm-none-eabi clang clang-tidy cppcheck lcov python3-canmatrix
          libmicrohttpd-dev libjs-chart.js chromium chromium-driver python3-selenium curl
          nettle-dev poppler-utils fonts-dejavu-core zlib1g-dev liblzma-dev libsqlite3-dev sqlite3 xz-utils gzip
          parallel libsystemd-dev help2man man-db systemd debhelper lintian fakeroot dpkg-dev"
fi
missing=""
for p in $pkgs; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
    echo "installing:$missing"
    export DEBIAN_FRONTEND=noninteractive
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -q
    # shellcheck disable=SC2086
    $SUDO apt-get install -y -q --no-install-recommends $missing
fi
