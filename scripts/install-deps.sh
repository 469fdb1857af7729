#!/usr/bin/env bash
# Installs the Debian 12 packages nhmd needs to build and test. Idempotent: installs only
# what is missing. Run as root (or with sudo available). Set NHMD_WITH_VTK=1 to also install
# libvtk9-dev for the benchmarks (heavy: it pulls a JDK, GDAL and MPI; not needed for tests).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libopenmesh-dev libtet1.5-dev tetgen
  librapidcheck-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  libfmt-dev zlib1g-dev libtbb-dev
  gmsh libgmsh-dev python3-meshio python3-numpy zip
  libexodusii-dev libnetcdf-dev netcdf-bin python3-netcdf4 libcgns-dev cgns-convert
)
if [ "${NHMD_WITH_VTK:-0}" = 1 ]; then packages+=(libvtk9-dev); fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then missing+=("$p"); fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
