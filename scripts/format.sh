#!/usr/bin/env bash
# The house style (.clang-format) on every C++ source: `scripts/format.sh`
# rewrites them, `scripts/format.sh --check` lists those that differ and fails
# (the clang_format ctest). Installs clang-format-14 when it is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
format=${CLANG_FORMAT:-clang-format-14}
command -v "$format" > /dev/null || "$root/scripts/install-deps.sh"
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'include/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'pvrsh/src/*.cpp' 2> /dev/null ||
                     find src include tests pvrsh/src -name '*.cpp' -o -name '*.hpp')
if [ "${1:-}" = "--check" ]; then
  status=0
  for f in "${files[@]}"; do
    "$format" --style=file --dry-run -Werror "$f" > /dev/null 2>&1 || { echo "format: $f differs from .clang-format"; status=1; }
  done
  [ $status -eq 0 ] && echo "format: ${#files[@]} files as .clang-format has them"
  exit $status
fi
"$format" --style=file -i "${files[@]}"
echo "format: ${#files[@]} files formatted"
