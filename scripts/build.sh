#!/usr/bin/env bash
# Configures and builds the project in build/ (warnings are errors). Extra arguments are passed
# to `cmake --build` (e.g. `--target vmrd`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVMRD_WERROR=ON >/dev/null
cmake --build build "$@"
