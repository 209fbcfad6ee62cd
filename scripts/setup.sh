#!/usr/bin/env bash
# Installs the Debian packages the build needs (as root, or through sudo when it is there).
set -euo pipefail
packages=(build-essential cmake libeigen3-dev liblapack-dev libblas-dev libgtest-dev libgmock-dev
          libbenchmark-dev libcli11-dev nlohmann-json3-dev libmuparser-dev gnuplot-nox
          libspectra-dev        # Lanczos eigensolver of fem's modal analysis (header-only)
          libopenblas0-pthread  # thread-safe optimized LAPACK that fem links (dpbtrf, one thread a call)
          gfortran pkg-config   # libconmin_fortran and its tests (legacy Fortran drivers)
          pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest python3-matplotlib  # python/
          libopenmpi-dev openmpi-bin  # study search across the ranks of an MPI job (optional in CMake)
          clang-14 libclang-rt-14-dev)  # the libFuzzer targets of tests/fuzz and the clang build check
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""; [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi
