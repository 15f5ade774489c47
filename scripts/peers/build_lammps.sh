#!/usr/bin/env bash
# Builds LAMMPS with the MACHDYN package (Smooth Mach Dynamics: TLSPH and ULSPH) from Debian's
# source package, for the side-by-side figures of docs/performance.md. Debian's binary package lacks
# MACHDYN: its debian/rules still asks for the pre-2021 option name PKG_USER-SMD, which CMake ignores.
# Not part of CI. Usage: scripts/peers/build_lammps.sh [DIR]  (default build/peers); it prints the
# path of the lmp executable it built. Needs root for the deb-src entry and the build dependencies.
set -euo pipefail
dir=$(realpath -m "${1:-build/peers}")
mkdir -p "$dir"
if [ -x "$dir/lammps-build/lmp" ]; then echo "$dir/lammps-build/lmp"; exit 0; fi

# Source lines: Debian 12 keeps them in deb822 form; add a deb-src twin of the main archive once.
src=/etc/apt/sources.list.d/grit-peers-deb-src.sources
if ! apt-get source --print-uris lammps >/dev/null 2>&1; then
  cat > "$src" <<'SOURCES'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
  apt-get update -qq
fi
command -v mpicxx >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libopenmpi-dev openmpi-bin

cd "$dir"
if ! ls -d lammps-*/ >/dev/null 2>&1; then apt-get source -qq lammps; fi
tree=$(ls -d lammps-*/ | head -1)
# Only what the Taylor bar needs: MACHDYN (which needs Eigen, from libeigen3-dev) and MPI; no
# other package, no FFT, no OpenMP (one MPI rank per core, as LAMMPS runs best).
cmake -S "$tree/cmake" -B lammps-build -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=yes -DBUILD_OMP=no \
  -DPKG_MACHDYN=yes -DDOWNLOAD_EIGEN3=no -DFFT=KISS -DBUILD_SHARED_LIBS=no -DLAMMPS_MACHINE= >/dev/null
cmake --build lammps-build -j"$(nproc)" >/dev/null
echo "$dir/lammps-build/lmp"
