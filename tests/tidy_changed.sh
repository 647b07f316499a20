#!/bin/sh
# clang-tidy (.clang-tidy: bugprone, performance, modernize) on the C++ files a change touches:
# those changed since ATC_TIDY_BASE (default: origin/main's merge base, else the last commit),
# plus uncommitted ones. Exit 77 (skipped) outside a git checkout or without a base.
set -eu
src="$1"
build="$2"
cd "$src"
git rev-parse --is-inside-work-tree > /dev/null 2>&1 || { echo "tidy: not a git checkout, skipped"; exit 77; }
base="${ATC_TIDY_BASE:-}"
if [ -z "$base" ]; then
  base=$(git merge-base HEAD origin/main 2>/dev/null || true)
  [ -n "$base" ] && [ "$base" != "$(git rev-parse HEAD)" ] || base=$(git rev-parse --verify -q HEAD~1 || true)
fi
[ -n "$base" ] || { echo "tidy: no base revision to compare with, skipped"; exit 77; }
files=$( { git diff --name-only "$base" HEAD; git diff --name-only HEAD; } | sort -u |
         grep -E '^(idl|simulator|service|trainer|tests)/.*\.cpp$' || true)
checked=""
for f in $files; do
  [ -f "$f" ] && grep -q "\"file\": \"[^\"]*/$f\"" "$build/compile_commands.json" && checked="$checked $f"
done
[ -n "$checked" ] || { echo "tidy: no C++ file changed since $base"; exit 0; }
echo "tidy: checking$checked (changed since $(git rev-parse --short "$base"))"
# shellcheck disable=SC2086 # one argument per file
clang-tidy --quiet -p "$build" $checked
