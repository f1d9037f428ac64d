#!/usr/bin/env bash
# The tests that can run under AddressSanitizer + UndefinedBehaviorSanitizer
# (label `sanitize`: everything that does not link LibTorch) and the libFuzzer
# targets (label `fuzz`, each for TCVA_FUZZ_SECONDS, 60 by default), built
# with clang-14 into build-asan/ by the asan preset of CMakePresets.json.
# CI runs it after scripts/test.sh (which installs clang-14 and builds the
# Release build/tcva that makes the fuzz seeds).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan -DTCVA_FUZZ_SECONDS="${TCVA_FUZZ_SECONDS:-60}" > /dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"
