#!/bin/sh
# Installs the Debian packages vsim needs, only those missing. Used by `make run` / `make test`.
set -eu
PKGS="build-essential cmake pkg-config libeigen3-dev libsundials-dev liburdfdom-dev
liburdfdom-headers-dev libtinyxml2-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
googletest libgtest-dev libgmock-dev libbenchmark-dev
libosmesa6-dev libassimp-dev libpng-dev ffmpeg gnuplot-nox
libfreetype-dev fonts-dejavu-core chromium
libslicot-dev liblapack-dev libblas-dev gfortran libmujoco-dev
libopenmpi-dev openmpi-bin time
pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-scipy
python3-matplotlib python3-pandas"
# `install-deps.sh fuzz` (make fuzz): the compiler and runtime of the libFuzzer targets instead.
[ "${1:-}" = fuzz ] && PKGS="clang libclang-rt-14-dev cmake"
missing=""
for p in $PKGS; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && exit 0
echo "vsim: installing Debian packages:$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "vsim: need root (or sudo) to install:$missing" >&2; exit 1
  fi
fi
$SUDO apt-get update -qq
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
