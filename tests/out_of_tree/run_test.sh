#!/usr/bin/env bash
# The steps of docs/writing-a-plugin.md, run for real:
#   1. install the SDK from an existing build into a fresh prefix,
#   2. configure and build a plugin project against it with find_package(swell),
#   3. run a scene that uses the plugin with the installed swell,
# and check that the core was not rebuilt along the way.
# usage: run_test.sh SWELL_BUILD_DIR WORK_DIR CXX_COMPILER GENERATOR
set -euo pipefail
build=$1 work=$2 cxx=$3 generator=$4
here=$(cd "$(dirname "$0")" && pwd)
core="$build/lib/libswell-core.so"
before=$(stat -c %Y "$(readlink -f "$core")")

rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$here/my_plugin" -B "$work/my_plugin-build" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/my_plugin-build" > "$work/build.log"
test -f "$work/my_plugin-build/swell-plugins/my_eos.so"
test -f "$work/my_plugin-build/swell-plugins/my_eos.swell-plugin"

export SWELL_PLUGIN_PATH="$work/my_plugin-build/swell-plugins"
"$work/prefix/bin/swell" plugins tait_background | grep -q "background: a number in \[0, inf) \[Pa\], default 0"
"$work/prefix/bin/swell" run "$here/scene.json" --out "$work/run" --quiet

grep -q '"status": "finished"' "$work/run/summary.json"
grep -q "plugin library my_eos 1.0 ($work/my_plugin-build/swell-plugins/my_eos.so)" "$work/run/log.txt"
grep -q '"background": 100' "$work/run/scene.resolved.json"
after=$(stat -c %Y "$(readlink -f "$core")")
[ "$before" = "$after" ] || { echo "the core library was rebuilt"; exit 1; }
echo "out-of-tree plugin built against $work/prefix and used by a run: ok"
