#!/usr/bin/env bash
# Builds the core natively (g++ -O3) with its GoogleTest tests into build/native.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/fetch-liquidfun.sh" >/dev/null
out="$root/build/native"
if [ ! -f "$out/CMakeCache.txt" ]; then
  cmake -S "$root/wasm" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$out" -j2
