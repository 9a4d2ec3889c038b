#!/usr/bin/env bash
# Builds the core with Emscripten into web/src/core/generated/phago_core.{js,wasm}.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}" # Debian's emcc needs acorn from here
"$root/scripts/fetch-liquidfun.sh" >/dev/null
out="$root/build/wasm"
if [ ! -f "$out/CMakeCache.txt" ]; then
  emcmake cmake -S "$root/wasm" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$out" --target phago_core -j2
gen="$root/web/src/core/generated"
mkdir -p "$gen"
for f in phago_core.js phago_core.wasm; do
  cmp -s "$out/$f" "$gen/$f" || cp "$out/$f" "$gen/$f"
done
echo "wasm: $(stat -c %s "$gen/phago_core.wasm") bytes, $(gzip -9c "$gen/phago_core.wasm" | wc -c) gzip"
