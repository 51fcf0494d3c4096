#!/bin/sh
# Debian packages the build and the tests need; run as root (CI, fresh machine).
# Only what is missing is installed, so it is quick on a machine that has them.
# "install_deps.sh run": only what `make run` needs.
set -e
if [ "${1:-}" = run ]; then
    pkgs="build-essential gnuplot-nox zlib1g-dev liblzma-dev libsqlite3-dev nettle-dev libsystemd-dev"
else
    pkgs="build-essential libcmocka-dev liblapacke-dev liblapack-dev libblas-dev gnuplot-nox valgrind can-utils python3-can python3
          qemu-system-x86 qemu-system-arm busybox-static kmod cpio iproute2 time
          gcc-arm-none-eabi libnewlib-arm-none-eabi clang clang-tidy cppcheck lcov python3-canmatrix
          libmicrohttpd-dev libjs-chart.js chromium chromium-driver python3-selenium curl
          nettle-dev poppler-utils fonts-dejavu-core zlib1g-dev liblzma-dev libsqlite3-dev sqlite3 xz-utils gzip
          parallel rsync openssh-server openssh-client libsystemd-dev help2man man-db systemd debhelper lintian fakeroot dpkg-dev
          gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user-static zlib1g-dev:arm64 liblzma-dev:arm64
          libsqlite3-dev:arm64 nettle-dev:arm64 libsystemd-dev:arm64 libmicrohttpd-dev:arm64
          liblapacke-dev:arm64 liblapack-dev:arm64 libblas-dev:arm64"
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
    # the arm64 libraries of the cross build (make cross-arm64) are Debian's own, multiarch
    case $missing in *:arm64*) dpkg --print-foreign-architectures | grep -qx arm64 || $SUDO dpkg --add-architecture arm64 ;; esac
    $SUDO apt-get update -q
    # shellcheck disable=SC2086
    $SUDO apt-get install -y -q --no-install-recommends $missing
fi
