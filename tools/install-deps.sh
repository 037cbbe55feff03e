#!/usr/bin/env bash
# Installs every Debian package poroheart's build, tests and tools need.
# Idempotent: does nothing (and prints nothing) when all packages are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev
  petsc-dev libopenblas0-serial
  libsundials-dev
  libhdf5-openmpi-dev
  libvtk9-dev
  libyaml-cpp-dev nlohmann-json3-dev libmuparser-dev
  gmsh
  googletest libgtest-dev
  openmpi-bin
  python3-numpy python3-matplotlib python3-vtk9
  xvfb xauth
  # fuzz tests (tests/fuzz): clang with the libFuzzer + ASan/UBSan runtimes (only recommended
  # by clang, so named here), and llvm-symbolizer for readable sanitizer reports
  clang libclang-rt-14-dev llvm-14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
