#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Runs a MARCO tool for roslaunch: $MARCO_BIN_DIR's (a folder of tools), else the build tree
# $MARCO_BUILD_DIR's, else the source tree's build/, else the one on PATH (installed).
# Usage: find-tool.sh TOOL BUILD_SUBDIR [ARGS...]
tool=$1
subdir=$2
shift 2
here=$(dirname "$(readlink -f "$0")")
for candidate in "${MARCO_BIN_DIR:+$MARCO_BIN_DIR/$tool}" \
                 "${MARCO_BUILD_DIR:+$MARCO_BUILD_DIR/apps/$subdir/$tool}" \
                 "$here/../../../build/apps/$subdir/$tool" "$(command -v "$tool")"; do
  if [ -n "$candidate" ] && [ -x "$candidate" ]; then
    exec "$candidate" "$@"
  fi
done
echo "$tool not found: build it (make build), install it, or set MARCO_BIN_DIR" >&2
exit 1
