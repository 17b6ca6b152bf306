#!/usr/bin/env bash
# Installs, from Debian's packages, whatever this machine lacks of what swell
# needs. Safe to run again: it does nothing when all are present. Needs root
# (or sudo) only when something is missing.
#
#   tools/bootstrap.sh            building swell and running scenes
#   tools/bootstrap.sh --plots    and the plotting tools (matplotlib, numpy)
#   tools/bootstrap.sh --mpi      and Open MPI (mpirun, and the library a build
#                                 finds to run one simulation over ranks;
#                                 docs/parallel.md)
#   tools/bootstrap.sh --tests    and the tests: GoogleTest, Google Benchmark, Open MPI,
#                                 the plotting tools (the tools' tests use them),
#                                 and clang with LLVM's OpenMP runtime for the
#                                 ThreadSanitizer build of .ci/run
#                                 (docs/decisions.md, "ThreadSanitizer over the
#                                 threaded tests")
set -euo pipefail
run=(cmake ninja-build g++ make pkg-config libeigen3-dev nlohmann-json3-dev libspdlog-dev libfmt-dev python3)
plots=(python3-matplotlib python3-numpy)
mpi=(openmpi-bin libopenmpi-dev)
tests=(googletest libgtest-dev libbenchmark-dev clang libomp-dev "${mpi[@]}")
packages=("${run[@]}")
for option in "$@"; do
  case $option in
    --plots) packages+=("${plots[@]}") ;;
    --mpi) packages+=("${mpi[@]}") ;;
    --tests) packages+=("${plots[@]}" "${tests[@]}") ;;
    *) echo "tools/bootstrap.sh: unknown option '$option'; takes --plots, --mpi or --tests" >&2; exit 2 ;;
  esac
done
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
