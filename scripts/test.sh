#!/usr/bin/env bash
# The test command: set up (if needed), build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --tests
ctest --test-dir build --output-on-failure --no-tests=error -j"$(nproc)"
