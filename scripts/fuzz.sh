#!/usr/bin/env bash
# Fuzzes the input readers (docs/fuzzing.md): builds the libFuzzer targets
# with clang in build-fuzz/ (AddressSanitizer + UBSan), then runs each for
# SECONDS (default 60) on its seed corpus. Exit 0: nothing found; 1: a target
# crashed, leaked, timed out or ran out of memory (its input is saved as
# build-fuzz/artifacts/TARGET-*; re-run it with build-fuzz/fuzz/TARGET FILE).
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
CLANG=clang++-14
TARGETS=(fuzz_scenario fuzz_sweep fuzz_csv)

# clang and its runtime (libFuzzer, the sanitizers), and the project's own packages.
scripts/install-deps.sh
if ! command -v "$CLANG" >/dev/null || ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed"; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "fuzz.sh: installing clang-14 libclang-rt-14-dev" >&2
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends clang-14 libclang-rt-14-dev >&2
fi

LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CLANG" \
  -DSKYHERD_FUZZ=ON -DSKYHERD_BUILD_BENCH=OFF "${LAUNCHER[@]}" >/dev/null
cmake --build build-fuzz -j2 --target "${TARGETS[@]}"

# Seed corpora: the committed fuzz/corpus/TARGET/ plus the shipped scenarios
# and sweeps; new inputs libFuzzer finds go to build-fuzz/corpus/TARGET/.
mkdir -p build-fuzz/artifacts
for t in "${TARGETS[@]}"; do mkdir -p "build-fuzz/corpus/$t"; done
cp scenarios/*.yaml build-fuzz/corpus/fuzz_scenario/
cp sweeps/*.yaml build-fuzz/corpus/fuzz_sweep/

status=0
for t in "${TARGETS[@]}"; do
  echo "fuzz.sh: $t for ${SECONDS_EACH} s" >&2
  dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      LSAN_OPTIONS=suppressions="$PWD/scripts/lsan.supp" \
      "build-fuzz/fuzz/$t" -max_total_time="$SECONDS_EACH" -timeout=30 -rss_limit_mb=4096 \
      -max_len=65536 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="build-fuzz/artifacts/$t-" \
      "build-fuzz/corpus/$t" "fuzz/corpus/$t" 2>"build-fuzz/$t.log"; then
    echo "fuzz.sh: $t FOUND A PROBLEM (build-fuzz/$t.log, build-fuzz/artifacts/):" >&2
    grep -E "ERROR|SUMMARY|unexpected|Test unit written" "build-fuzz/$t.log" | head -20 >&2 || true
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "build-fuzz/$t.log" | tail -2 >&2 || true
  fi
done
if [ $status -eq 0 ]; then echo "fuzz.sh: nothing found (${TARGETS[*]}, ${SECONDS_EACH} s each)"; fi
exit $status
