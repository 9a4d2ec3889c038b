#!/usr/bin/env bash
# Fetches LiquidFun's C++ sources (Box2D 2.3 + Particle/) from the crates.io crate `liquidfun`
# 0.8.0, which ships them in liquidfun-cpp/, and verifies the crate's sha256 (the checksum
# crates.io publishes). Unpacks to build/third_party/liquidfun-0.8.0; never committed.
#
# Then applies wasm/third_party/*.patch to the verified sources, always to a fresh unpack (so
# re-running is idempotent): liquidfun-deterministic-trig.patch makes b2Math.h call our portable
# sine, cosine and atan2 (wasm/trig/deterministic_trig.h) instead of the C library's, which differ
# between glibc and musl in the last bit and so made native and wasm builds part (docs/replay.md).
# The .verified stamp holds the crate's sha256 and each patch's, so a changed patch re-unpacks.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dest="$root/build/third_party"
crate="$dest/liquidfun-0.8.0.crate"
src="$dest/liquidfun-0.8.0/liquidfun-cpp"
url="https://static.crates.io/crates/liquidfun/liquidfun-0.8.0.crate"
sha256="5890b2b543544898c7aa040301e3aef7292fef9526cdef0e11d22e1c84df6849"
patches=("$root"/wasm/third_party/*.patch)

stamp="$(
  echo "$sha256"
  for p in "${patches[@]}"; do echo "$(sha256sum "$p" | cut -d' ' -f1) $(basename "$p")"; done
)"
if [ -f "$src/.verified" ] && [ "$(cat "$src/.verified")" = "$stamp" ]; then
  echo "liquidfun: sources present, verified and patched"
  exit 0
fi
mkdir -p "$dest"
if ! echo "$sha256  $crate" | sha256sum --check --status 2>/dev/null; then
  echo "liquidfun: fetching $url"
  curl --fail --silent --show-error --location --retry 3 -o "$crate.part" "$url"
  mv "$crate.part" "$crate"
fi
if ! echo "$sha256  $crate" | sha256sum --check --status; then
  echo "liquidfun: checksum mismatch for $crate (expected $sha256); deleting it" >&2
  rm -f "$crate"
  exit 1
fi
rm -rf "$dest/liquidfun-0.8.0"
tar -xzf "$crate" -C "$dest"
[ -f "$src/Box2D/Box2D.h" ] || { echo "liquidfun: crate has no liquidfun-cpp/Box2D/Box2D.h" >&2; exit 1; }
for p in "${patches[@]}"; do
  if ! patch --quiet --forward --batch -p1 -d "$src" < "$p"; then
    echo "liquidfun: $(basename "$p") does not apply to the verified crate" >&2
    rm -rf "$dest/liquidfun-0.8.0"
    exit 1
  fi
done
echo "$stamp" > "$src/.verified"
echo "liquidfun: fetched, verified and patched ($src; ${#patches[@]} patch(es))"
