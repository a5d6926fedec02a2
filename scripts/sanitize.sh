#!/usr/bin/env bash
# Builds the tests under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs
# them (the installed-package tests are left out: a sanitized library needs a sanitized consumer).
# The libtorch part (vmrn::net, vmrn) is left out too: Debian's libtorch is not built with the
# sanitizers, and its tests (scripts/test.sh runs them) would take most of CI's time under ASan.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DVMRD_WERROR=ON \
  -DVMRD_SANITIZE=address,undefined -DVMRD_BUILD_BENCHMARKS=OFF -DVMRD_WITH_TORCH=OFF >/dev/null
cmake --build build-asan
cd build-asan
# scripts/lsan.supp: leaks of third-party libraries only (Qt's D-Bus, in the annotator's window).
LSAN_OPTIONS="suppressions=$PWD/../scripts/lsan.supp" \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$(nproc)" -E '^install_consumer'
