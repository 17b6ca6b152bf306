#!/usr/bin/env bash
# Runs the libFuzzer harnesses of tests/fuzz/ for a given time each, all at
# once (one process each), then merges what they found into a minimal corpus
# in tests/fuzz/corpus/NAME/ (commit it: the test suite replays it). A crash
# leaves crash-* in build-fuzz/NAME/: copy it into the corpus as
# regression_WHAT, fix the bug, and fuzz.replay_NAME keeps it as a test.
#
#   tools/fuzz.sh [SECONDS_EACH=60] [NAME ...]    (NAME: scene_loader set_override checkpoint_reader sweep_parser)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(scene_loader set_override checkpoint_reader sweep_parser)

cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSWELL_FUZZ=ON -DSWELL_BUILD_TESTS=ON -DSWELL_NATIVE=OFF >/dev/null
targets=()
for n in "${names[@]}"; do targets+=("fuzz_$n"); done
cmake --build build-fuzz --target "${targets[@]}" kernels eos boundaries controllers rigid

export SWELL_PLUGIN_PATH="$PWD/build-fuzz/lib/swell/plugins" OMP_NUM_THREADS=1
for n in "${names[@]}"; do
  mkdir -p "build-fuzz/$n/corpus"
  # New inputs go to build-fuzz/NAME/corpus; the repository's corpus seeds it;
  # tests/fuzz/NAME.dict, where there is one, gives it the input's words.
  dict=()
  [ -f "tests/fuzz/$n.dict" ] && dict=(-dict="../../tests/fuzz/$n.dict")
  (cd "build-fuzz/$n" && "../bin/fuzz_$n" -max_total_time="$seconds" -rss_limit_mb=4096 \
       -max_len=65536 -print_final_stats=1 "${dict[@]}" corpus "../../tests/fuzz/corpus/$n" > fuzz.log 2>&1; \
   echo "exit $?" >> fuzz.log) &
done
wait
status=0
for n in "${names[@]}"; do
  log="build-fuzz/$n/fuzz.log"
  echo "== $n: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') executions in" \
       "$(grep -E '^Done [0-9]+ runs' "$log" | awk '{print $5}') s, $(tail -1 "$log")"
  if ls "build-fuzz/$n"/crash-* "build-fuzz/$n"/timeout-* "build-fuzz/$n"/oom-* >/dev/null 2>&1; then
    echo "   found: $(ls "build-fuzz/$n"/crash-* "build-fuzz/$n"/timeout-* "build-fuzz/$n"/oom-* 2>/dev/null)"
    status=1
  fi
  # Merge into a minimal set that covers the same code; regression inputs always stay.
  rm -rf "build-fuzz/$n/merged" && mkdir -p "build-fuzz/$n/merged"
  (cd "build-fuzz/$n" && "../bin/fuzz_$n" -merge=1 merged corpus "../../tests/fuzz/corpus/$n" \
      > merge.log 2>&1)
  find "tests/fuzz/corpus/$n" -type f ! -name 'regression_*' ! -name '*.json' ! -name '*.checkpoint' -delete
  cp -n "build-fuzz/$n/merged"/* "tests/fuzz/corpus/$n/" 2>/dev/null || true
  echo "   corpus: $(ls "tests/fuzz/corpus/$n" | wc -l) inputs"
done
exit $status
