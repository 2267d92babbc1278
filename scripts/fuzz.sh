#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/: clang, AddressSanitizer, UBSan) into
# build-fuzz/ and runs them.
#   scripts/fuzz.sh                  every target, a few seconds each (CI)
#   scripts/fuzz.sh TARGET SECONDS   one target for longer, e.g. mesh_ply 600
#   scripts/fuzz.sh all SECONDS      every target, SECONDS each
# Each run starts from fuzz/seeds/TARGET (small valid files; the volume formats'
# are written by fuzz/VolumeSeeds.h into build-fuzz/seeds/) and the inputs of
# earlier crashes in fuzz/regressions/TARGET, and keeps what it finds in
# build-fuzz/corpus/TARGET. A crash stops the run with exit 1 and leaves the input
# in build-fuzz/crashes/TARGET/: copy it to fuzz/regressions/TARGET/, fix the bug.
set -euo pipefail
cd "$(dirname "$0")/.."
# The targets as fuzz/CMakeLists.txt makes them: one per fuzz/targets/NAME.cpp, and
# one per mesh format with seeds (fuzz/seeds/mesh_NAME/, built from targets/mesh_file.cpp).
targets=()
for f in fuzz/targets/*.cpp fuzz/seeds/mesh_*/; do
  name=$(basename "$f" .cpp)
  [[ $name == write_volume_seeds || $name == mesh_file ]] || targets+=("$name")
done
if (($# == 0)); then
  chosen=("${targets[@]}") seconds=3
elif (($# == 2)); then
  if [[ $1 == all ]]; then chosen=("${targets[@]}"); else chosen=("$1"); fi
  seconds=$2
else
  echo "usage: scripts/fuzz.sh [TARGET|all SECONDS]  (targets: ${targets[*]})" >&2
  exit 2
fi
for t in "${chosen[@]}"; do
  if [[ ! " ${targets[*]} " =~ " $t " ]]; then
    echo "fuzz.sh: unknown target '$t' (${targets[*]})" >&2
    exit 2
  fi
done

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f build-fuzz/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz "${generator[@]}" -DCMAKE_UNITY_BUILD=ON >/dev/null
fi
cmake --build build-fuzz --parallel "$(nproc)" >/dev/null
build-fuzz/write_volume_seeds build-fuzz/seeds  # DICOM, NIfTI and MetaImage seeds: made, not committed

for t in "${chosen[@]}"; do
  corpus=build-fuzz/corpus/$t crashes=build-fuzz/crashes/$t
  mkdir -p "$corpus" "$crashes" "fuzz/regressions/$t"
  # Every input that once crashed must pass first.
  if compgen -G "fuzz/regressions/$t/*" >/dev/null; then
    "build-fuzz/fuzz_$t" fuzz/regressions/$t/* >/dev/null 2>&1 || {
      echo "fuzz.sh: $t: a regression input crashes again (fuzz/regressions/$t)" >&2
      "build-fuzz/fuzz_$t" fuzz/regressions/$t/*
      exit 1
    }
  fi
  log=build-fuzz/$t.log
  if ! "build-fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$crashes/" -print_final_stats=1 "$corpus" $(ls -d fuzz/seeds/$t build-fuzz/seeds/$t 2>/dev/null) \
      >"$log" 2>&1; then
    echo "fuzz.sh: $t: a crash (input in $crashes/):" >&2
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -20 >&2
    exit 1
  fi
  runs=$(grep -oE "stat::number_of_executed_units: *[0-9]+" "$log" | grep -oE "[0-9]+$" || echo "?")
  echo "fuzz $t: ${seconds} s, ${runs} inputs, no crash"
done
