#!/bin/sh
# Checks that the project's C and C++ sources follow .clang-format (Google base, 100 columns).
set -eu
cd "$1"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  files=$(git ls-files '*.cpp' '*.hpp' '*.h' '*.c')
else
  files=$(find idl simulator service trainer tests -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c')
fi
# shellcheck disable=SC2086 # one argument per file
clang-format --dry-run --Werror $files
echo "format_check: $(echo "$files" | wc -w) files follow .clang-format"
