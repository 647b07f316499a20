#!/bin/sh
# run_fuzz.sh SOURCE_DIR BUILD_DIR TARGET RUNS [SEED_FILE...]: builds the fuzz tree (tests/fuzz,
# clang with libFuzzer and the sanitizers) in BUILD_DIR and runs TARGET for RUNS inputs, seeded
# with the SEED_FILEs that exist. Exit 77 (skipped) when clang++ or libFuzzer is absent.
set -eu
src="$1"
build="$2"
target="$3"
runs="$4"
shift 4
command -v clang++ > /dev/null 2>&1 || { echo "fuzz: clang++ is not installed: skipped"; exit 77; }
if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    clang++ -x c++ -fsanitize=fuzzer -o /dev/null - > /dev/null 2>&1; then
  echo "fuzz: clang++ cannot link libFuzzer (libclang-rt-14-dev): skipped"
  exit 77
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$src/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" --target "$target" -j 2 > "$build.$target.build.log" 2>&1 ||
  { cat "$build.$target.build.log"; exit 1; }
seeds=""
for f in "$@"; do
  if [ -f "$f" ]; then seeds="${seeds:+$seeds,}$f"; else echo "fuzz: no seed $f (skipped as a seed)"; fi
done
corpus="$build/$target.corpus"
mkdir -p "$corpus"
set -- -runs="$runs" -seed=1 -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/$target."
[ -n "$seeds" ] && set -- "$@" -seed_inputs="$seeds"
echo "fuzz: $target, $runs inputs"
"$build/$target" "$@" "$corpus"
