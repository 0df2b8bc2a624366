#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds, and runs the whole test
# suite, then the same suite under AddressSanitizer + UBSan (build-asan/).
# Set SKYHERD_SKIP_SANITIZE=1 to run only the optimised configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build
(cd build && ctest --output-on-failure -j "$(nproc)")
# The Python package (pytest), then cmake --install, pip install and the
# out-of-tree C++ example against the installed package (docs/python.md, docs/plugins.md).
scripts/test_python.sh build
scripts/test_install.sh build
# skyherd batch on a real one-node Slurm cluster (installs slurm/munge if missing; needs root).
if [ "$(id -u)" -eq 0 ] && [ "${SKYHERD_SKIP_SLURM:-0}" != 1 ]; then
  SKYHERD_BIN=build/skyherd scripts/test_slurm.sh
else
  echo "test.sh: Slurm test skipped (needs root; SKYHERD_SKIP_SLURM=${SKYHERD_SKIP_SLURM:-0})"
fi
if [ "${SKYHERD_SKIP_SANITIZE:-0}" != 1 ]; then
  scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYHERD_SANITIZE=ON -DSKYHERD_BUILD_BENCH=OFF
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     LSAN_OPTIONS=suppressions="$PWD/../scripts/lsan.supp" \
     ctest --output-on-failure -j "$(nproc)")
fi
