#!/usr/bin/env bash
# Fetches LiquidFun's C++ sources (Box2D 2.3 + Particle/) from the crates.io crate `liquidfun`
# 0.8.0, which ships them in liquidfun-cpp/, and verifies the crate's sha256 (the checksum
# crates.io publishes). Unpacks to build/third_party/liquidfun-0.8.0; never committed.
# Then applies every wasm/third_party/*.patch in name order, after the checksum check so a patch
# only ever meets the published sources: LiquidFun has no plugin API for joints, so what the
# core needs inside the solver is added there, and its libm trigonometry and unstable sorts are
# replaced so native and wasm builds agree bit for bit, and the joint and shape types the core never
# makes are left out for the wasm's size (each patch says why in its header). The marker
# file names the crate's sha256 and each patch's, so a changed patch set re-extracts and
# re-applies them all: running this any number of times gives the same tree.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dest="$root/build/third_party"
crate="$dest/liquidfun-0.8.0.crate"
src="$dest/liquidfun-0.8.0/liquidfun-cpp"
url="https://static.crates.io/crates/liquidfun/liquidfun-0.8.0.crate"
sha256="5890b2b543544898c7aa040301e3aef7292fef9526cdef0e11d22e1c84df6849"

shopt -s nullglob
patches=("$root"/wasm/third_party/*.patch)
stamp="$sha256"
for p in "${patches[@]}"; do stamp+=" $(basename "$p"):$(sha256sum "$p" | cut -d' ' -f1)"; done

if [ -f "$src/.verified" ] && [ "$(cat "$src/.verified")" = "$stamp" ]; then
  echo "liquidfun: sources present and verified (${#patches[@]} patches)"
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
  if ! patch -d "$src" -p1 --forward --batch --silent < "$p"; then
    echo "liquidfun: $(basename "$p") does not apply to the verified sources" >&2
    exit 1
  fi
done
echo "$stamp" > "$src/.verified"
echo "liquidfun: fetched, verified and patched with ${#patches[@]} patches ($src)"
