#!/usr/bin/env bash
# the one error policy (base/error.h): a bad input is a tcva::Error (exit 2,
# naming the file, key or value), so no library throws std::invalid_argument,
# which main once mapped to exit 2 beside the policy; a std::runtime_error is
# left only for failures of the machine (fork, OpenGL, an HDF5 call), a bug's exit 1.
set -euo pipefail
src=$1
hits=$(grep -rnE --include='*.cpp' --include='*.h' '(throw|catch \(const) std::invalid_argument' \
  "$src"/base "$src"/schema "$src"/worldgen "$src"/physics "$src"/render "$src"/dataset "$src"/learn "$src"/plan "$src"/pipelines || true)
if [ -n "$hits" ]; then
  echo "error_policy_test: std::invalid_argument in the libraries (throw tcva::Error for bad input):"
  echo "$hits"
  exit 1
fi
echo ok
