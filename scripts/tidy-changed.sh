#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs clang-tidy (the checks of the repository's .clang-tidy) on the .cpp files changed since a
# base commit, compiled as BUILD_DIR's compile_commands.json says; any warning fails.
#   scripts/tidy-changed.sh [BUILD_DIR]              BUILD_DIR: default build (configured)
#   TIDY_BASE=origin/main scripts/tidy-changed.sh    the base: default HEAD~1, the last commit
# Changes not yet committed count too. Warnings in the project's headers that a changed file
# includes are reported with it.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build}
base=${TIDY_BASE:-HEAD~1}
db="$build/compile_commands.json"

if ! command -v clang-tidy >/dev/null 2>&1; then
  echo "tidy: clang-tidy is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi
if ! git rev-parse --verify --quiet "$base^{commit}" >/dev/null; then
  if [ "$base" = HEAD~1 ]; then
    echo "tidy: HEAD has no parent in this clone (a shallow clone, or the first commit):" \
      "no files to compare, nothing checked."
    exit 0
  fi
  echo "tidy: TIDY_BASE=$base is not a commit of this clone" >&2
  exit 1
fi

if [ ! -f "$db" ]; then
  echo "tidy: $db does not exist; configure $build first (make configure)" >&2
  exit 1
fi
mapfile -t changed < <(git diff --name-only --diff-filter=d "$base" -- '*.cpp')
files=()
for f in "${changed[@]}"; do
  if grep -qF "\"file\": \"$root/$f\"" "$db"; then
    files+=("$root/$f")
  else
    echo "tidy: $f is not compiled in $build; not checked."
  fi
done
if [ ${#files[@]} -eq 0 ]; then
  echo "tidy: no compiled .cpp file changed since $base; nothing checked."
  exit 0
fi

echo "tidy: clang-tidy on ${#files[@]} .cpp files changed since $base ..."
jobs=$(nproc)
if printf '%s\0' "${files[@]}" |
  xargs -0 -n 1 -P "$jobs" clang-tidy -p "$build" --quiet --warnings-as-errors='*'; then
  echo "tidy: no warnings."
else
  echo "tidy: clang-tidy found the problems above (.clang-tidy lists the checks)." >&2
  exit 1
fi
