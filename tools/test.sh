#!/usr/bin/env bash
# The test command: set-up if needed, build (Release, tests on), run the gtest suite with ctest.
#   tools/test.sh [ctest args...]      e.g. tools/test.sh -R ctm
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
bash tools/setup.sh
BUILD_DIR=${LWRL_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLWRL_BUILD_TESTS=ON >/dev/null
cmake --build "$BUILD_DIR" -j"${LWRL_JOBS:-2}"
cd "$BUILD_DIR"
ctest --output-on-failure -j"${LWRL_TEST_JOBS:-2}" "$@"
