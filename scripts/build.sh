#!/usr/bin/env bash
# Configures and builds ROTA in ./build (Release). Installs missing Debian packages first.
# Usage: bash scripts/build.sh [TARGET ...]   (no target: everything, tests and benchmarks included;
# `rota` alone is what the examples need)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ "$#" -eq 0 ]; then
  cmake --build build -j"$(nproc)"
else
  cmake --build build -j"$(nproc)" --target "$@"
fi
