#!/usr/bin/env bash
# Builds everything and runs every test with ctest.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)"
