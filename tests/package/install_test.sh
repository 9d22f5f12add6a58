#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# cmake --install into a scratch prefix, then a project of someone else's (consumer/) built on
# it with find_package(marco), and the installed tools run on the installed data.
# Usage: install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR
set -euo pipefail
build=$1
consumer=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
for f in bin/marco bin/marco-sim bin/marco-ptu-bridge lib/cmake/marco/marcoConfig.cmake \
         include/marco/planner/Planner.h share/marco/maps/office/office.map \
         share/marco/missions/office_follow.ini share/marco/activities/explore.lua \
         share/marco/config/mapping.ini share/marco/ros/fleet.launch; do
  [ -e "$scratch/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
cmake -S "$consumer" -B "$scratch/consumer" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log" \
  || { cat "$scratch/configure.log"; exit 1; }
cmake --build "$scratch/consumer" > "$scratch/build.log" || { cat "$scratch/build.log"; exit 1; }
out=$("$scratch/consumer/consumer" "$scratch/prefix/share/marco/maps/office/office.map")
echo "consumer: $out"
[ "$out" = "objects 9" ] || { echo "the consumer read the office wrong"; exit 1; }
# the installed tool finds its installed data: a mission whose map is named relative to it
"$scratch/prefix/bin/marco" run "$scratch/prefix/share/marco/missions/office_follow.ini" -q \
  --report "$scratch/report.json" > "$scratch/run.log" || { cat "$scratch/run.log"; exit 1; }
grep -q "reached 1 goal" "$scratch/run.log" || { cat "$scratch/run.log"; exit 1; }
echo "installed, consumed, run"
