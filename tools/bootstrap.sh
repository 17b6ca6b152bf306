#!/usr/bin/env bash
# Installs, from Debian's packages, whatever of swell's build and test
# dependencies this machine lacks. Safe to run again: it does nothing when all
# are present. Needs root (or sudo) only when something is missing.
set -euo pipefail
# clang and libomp-dev (LLVM's OpenMP runtime and its Archer tool): the
# ThreadSanitizer build of .ci/run (docs/decisions.md, issue 7).
packages=(cmake ninja-build g++ make pkg-config libeigen3-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
          googletest libgtest-dev libbenchmark-dev python3 python3-matplotlib python3-numpy
          clang libomp-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "bootstrap: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
