#!/usr/bin/env bash
# Installs what tcva needs from Debian 12 packages and builds Release into
# build/. Idempotent: installed packages are skipped, the build is incremental.
# Runs as root, or with sudo when not root.
#   scripts/setup.sh           the main job: the libraries, then build/tcva alone
#   scripts/setup.sh --tests   also the tools only the tests use (Chromium,
#                              clang-14 for the sanitizers and fuzzers, Slurm,
#                              GNU parallel, PyTorch for the speed reference,
#                              pngquant for scripts/publish_results.sh),
#                              then every target (scripts/test.sh runs this)
set -euo pipefail
cd "$(dirname "$0")/.."
tests=0
case "${1:-}" in
  "") ;;
  --tests) tests=1 ;;
  *) echo "setup: unknown option '$1' (none, or --tests)" >&2; exit 2 ;;
esac

packages=(
  build-essential cmake git pkg-config
  libbullet-dev libeigen3-dev libopencv-dev
  libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libtorch-dev libopenblas0-openmp libdnnl-dev libhdf5-dev libnlopt-cxx-dev
  libssl-dev python3-h5py python3-yaml
  gnuplot-nox fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
)
# installed sizes (dpkg, without their dependencies): chromium 290 MB, clang-14's
# runtime 43 MB and LLVM, python3-torch 47 MB, Slurm and munge 4 MB, parallel 3 MB
test_packages=(
  chromium
  clang-14 libclang-rt-14-dev
  parallel slurmctld slurmd slurm-client munge
  python3-torch pngquant
)
if [ "$tests" -eq 1 ]; then packages+=("${test_packages[@]}"); fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

# LibTorch resolves BLAS through the alternatives system: the reference BLAS is
# 5-25x slower here and the pthread OpenBLAS 2-3x slower next to torch's OpenMP
arch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)"
for lib in libblas.so.3 liblapack.so.3; do
  target="/usr/lib/${arch}/openblas-openmp/${lib}"
  if [ -e "$target" ]; then $sudo update-alternatives --set "${lib}-${arch}" "$target" >/dev/null; fi
done

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
# the main job needs the command alone: the tests add 32 sources (4,400 lines, 10 binaries) to its 52 (10,600)
if [ "$tests" -eq 1 ]; then cmake --build build -j"$(nproc)"; else cmake --build build --target tcva -j"$(nproc)"; fi
echo "setup: done, the command is build/tcva"
