#!/usr/bin/env bash
# Installs, from Debian's packages, whatever asperity's build, tests, examples and plots need and
# this machine lacks. Safe to run repeatedly: it installs nothing when all is present.
set -euo pipefail
packages=(cmake ninja-build g++ libeigen3-dev libboost-dev doctest-dev libbenchmark-dev
          libcli11-dev nlohmann-json3-dev gnuplot-nox clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "asperity: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
