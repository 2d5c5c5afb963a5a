#!/bin/sh
# setup-debian.sh -- installs what libphf needs on a fresh Debian machine
# (run as root, or with sudo).  Idempotent; takes seconds when all is there.
set -eu
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
need=""
for pkg in build-essential pkg-config check libsubunit-dev libcjson-dev \
           gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm libnlopt-dev \
           liblcm-dev liblcm-bin iproute2 gdb python3 python3-pip; do
    dpkg -s "$pkg" >/dev/null 2>&1 || need="$need $pkg"
done
if [ -n "$need" ]; then
    echo "setup: installing$need"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $need >/dev/null
fi
# Python side: numpy/scipy (independent truth in the tests), pytest, matplotlib (plots),
# lcm (PyPI: live LCM in examples/lcm_listener.py and the LCM tests).
PY=${PYTHON:-python3}
if ! $PY -c 'import numpy, scipy, pytest, matplotlib, lcm' >/dev/null 2>&1; then
    echo "setup: pip installing numpy scipy pytest matplotlib lcm"
    $PY -m pip install -q numpy scipy pytest matplotlib lcm 2>/dev/null \
      || $PY -m pip install -q --break-system-packages numpy scipy pytest matplotlib lcm
fi
echo "setup: done"
