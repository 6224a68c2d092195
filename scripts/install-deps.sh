#!/usr/bin/env bash
# Installs every Debian 12 package that nvis's build, tests, benchmarks and
# demo use. Idempotent: packages already present are left alone, and apt is
# only asked when something is missing.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config git
  libgmp-dev libmpfr-dev libboost-dev libcgal-dev
  catch2 librapidcheck-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev
  libembree-dev libtbb-dev libpng-dev libstb-dev libtinyobjloader-dev
  libppl-dev libcdd-dev
  assimp-testmodels libcgal-demo
  libeigen3-dev
  clang-14 libclang-rt-14-dev
  gnuplot-nox jq
  python3-dev python3-venv python3-setuptools python3-wheel python3-pip pybind11-dev python3-pybind11
  python3-numpy python3-hypothesis python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
