#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# make package's .deb (CPack): it holds the tools, the libraries' CMake package and the shared
# data, declares Debian packages as its dependencies, and its tools run from a scratch root it is
# unpacked into. Usage: deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/out" > "$scratch/cpack.log" \
  || { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/out/*.deb)
echo "package: $(basename "$deb")"
dpkg-deb -c "$deb" > "$scratch/contents.txt"
for f in ./usr/bin/marco ./usr/bin/marco-sim ./usr/bin/marco-ptu-bridge \
         ./usr/lib/cmake/marco/marcoConfig.cmake ./usr/share/marco/maps/office/office.map \
         ./usr/share/marco/missions/office_explore.ini ./usr/share/marco/ros/fleet.launch; do
  grep -q " $f\$" "$scratch/contents.txt" || { echo "not in the package: $f"; exit 1; }
done
depends=$(dpkg-deb -f "$deb" Depends)
for p in libmrpt-maps libopencv-core liblua5.4 libc6; do
  echo "$depends" | grep -q "$p" || { echo "no dependency on $p: $depends"; exit 1; }
done
dpkg-deb -x "$deb" "$scratch/root"
"$scratch/root/usr/bin/marco" map info "$scratch/root/usr/share/marco/maps/office/office.map" \
  > "$scratch/info.txt" || { cat "$scratch/info.txt"; exit 1; }
grep -q "office" "$scratch/info.txt" || { cat "$scratch/info.txt"; exit 1; }
echo "packaged, unpacked, run"
