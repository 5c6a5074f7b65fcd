#!/usr/bin/env bash
# Installs the Debian packages quadtune builds with (Debian 12 "bookworm" or later).
set -euo pipefail
packages=(
  cmake g++ make git
  libeigen3-dev nlohmann-json3-dev libfmt-dev libcli11-dev libxsimd-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libnlopt-cxx-dev libceres-dev libpagmo-dev
  libopenmpi-dev openmpi-bin
  gnuplot-nox chromium fonts-dejavu-core
  python3-dev python3-numpy pybind11-dev python3-pybind11 python3-pytest
  python3-scipy python3-optuna python3-deap
  clang-14 libclang-rt-14-dev libfuzzer-14-dev
)
sudo_if_needed() { if [[ $(id -u) -eq 0 ]]; then "$@"; else sudo "$@"; fi; }
export DEBIAN_FRONTEND=noninteractive
sudo_if_needed apt-get update -qq
sudo_if_needed apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "install-deps: ${#packages[@]} Debian packages present"
