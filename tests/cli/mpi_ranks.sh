#!/usr/bin/env bash
# mpi_ranks.sh MPIEXEC SWELL SCENE
# Under an MPI launcher: one rank runs the scene exactly as a plain process
# does (series.csv byte for byte), and more ranks are refused on every rank,
# said once, within a time limit (no rank waits for another), writing nothing.
set -u
mpiexec=$1 swell=$2 scene=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root
# Under mpirun, LeakSanitizer (the sanitizer build) is off: Open MPI keeps
# memory at exit in components it has unloaded, which it cannot attribute.
# The plain run keeps it on.
mpi_asan="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
fail() { echo "FAIL: $*"; exit 1; }

"$swell" run "$scene" --out "$work/plain" --quiet >/dev/null 2>&1 || fail "the plain run failed"
ASAN_OPTIONS=$mpi_asan timeout 120 "$mpiexec" -np 1 "$swell" run "$scene" --out "$work/one" --quiet \
  >"$work/one.out" 2>&1 || { cat "$work/one.out"; fail "one rank under $mpiexec failed"; }
cmp -s "$work/plain/series.csv" "$work/one/series.csv" ||
  fail "one rank under MPI gave another series.csv than a plain process"

ASAN_OPTIONS=$mpi_asan timeout 60 "$mpiexec" --oversubscribe -np 3 "$swell" run "$scene" --out "$work/three" \
  >"$work/three.out" 2>&1
rc=$?
[ "$rc" = 124 ] && fail "3 ranks did not stop within 60 s"
[ "$rc" = 0 ] && fail "3 ranks ran instead of being refused"
said=$(grep -c "swell: error: started as 3 MPI ranks, but this version runs a simulation on one rank" "$work/three.out")
[ "$said" = 1 ] || { cat "$work/three.out"; fail "the refusal was said $said times, not once"; }
[ -e "$work/three" ] && fail "the refused run wrote $work/three"
echo "mpi_ranks: ok (one rank byte-identical, 3 ranks refused with exit $rc)"
