#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Formats every tracked .cpp and .h file with the repository's .clang-format (clang-format 14,
# Debian 12's), or with --check only lists the files that differ from it and fails if any do.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v clang-format >/dev/null 2>&1; then
  echo "format: clang-format is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi

mapfile -d '' files < <(git ls-files -z -- '*.cpp' '*.h')

if [ "${1:-}" != "--check" ]; then
  clang-format -i -- "${files[@]}"
  echo "format: ${#files[@]} files formatted."
  exit 0
fi

# One run over all files; each difference is reported as FILE:LINE:COL: error: ...
status=0
out=$(clang-format --dry-run --Werror -- "${files[@]}" 2>&1) || status=$?
mapfile -t bad < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: .*/\1/p' <<<"$out" | sort -u)
if [ $status -ne 0 ] && [ ${#bad[@]} -eq 0 ]; then
  echo "$out" >&2
  echo "format: clang-format failed (exit $status)" >&2
  exit 1
fi
if [ ${#bad[@]} -ne 0 ]; then
  echo "format: ${#bad[@]} of ${#files[@]} files are not formatted as .clang-format says:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "Format them with: make format   (or: clang-format -i ${bad[*]})" >&2
  exit 1
fi
echo "format: all ${#files[@]} C++ files are formatted."
