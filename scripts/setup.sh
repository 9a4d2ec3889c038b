#!/usr/bin/env bash
# Brings a Debian 12 machine with Node 20 from nothing to a built Phago, skipping work already done:
#   1. apt packages (installed when run as root, otherwise prints the exact command and stops)
#   2. npm ci (when node_modules is missing or package-lock.json changed since the last install)
#   3. LiquidFun sources (scripts/fetch-liquidfun.sh: crates.io crate, sha256 verified)
#   4. the wasm core (scripts/build-wasm.sh), the site (vite build into dist/) and the embedding
#      library with its type declarations (vite.lib.config.ts and tsc into dist/lib/)
# With --test also the native core and its GoogleTest tests (scripts/build-native.sh).
# Used by `npm start` and `npm test`; safe to run any number of times.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

with_test=0
for arg in "$@"; do
  case "$arg" in
    --test) with_test=1 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup: unknown argument '$arg' (expected --test)" >&2; exit 2 ;;
  esac
done

say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] error: %s\n' "$*" >&2; exit 1; }
t0=$SECONDS

# --- 1. system packages ------------------------------------------------------------------
packages=(emscripten chromium nlohmann-json3-dev cmake ninja-build g++ curl ca-certificates patch)
# Tests also need GoogleTest, clang with libFuzzer and the sanitizer runtimes for the fuzz corpus,
# and Firefox ESR for the golden hashes in SpiderMonkey (wasm/tests/js/golden_firefox.test.ts).
if [ "$with_test" = 1 ]; then packages+=(googletest libgtest-dev clang-14 libclang-rt-14-dev firefox-esr); fi

missing=()
for p in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [ "$status" = "install ok installed" ] || missing+=("$p")
done
if [ "${#missing[@]}" -eq 0 ]; then
  say "apt packages present (${#packages[@]} checked)"
else
  if [ "$(id -u)" -ne 0 ]; then
    printf '[setup] missing apt packages: %s\n' "${missing[*]}" >&2
    printf '[setup] install them with:\n\n  sudo apt-get update && sudo apt-get install -y %s\n\n' "${missing[*]}" >&2
    printf '[setup] then run this command again.\n' >&2
    exit 1
  fi
  say "installing apt packages: ${missing[*]}"
  apt_log="$(mktemp)"
  if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"; } >"$apt_log" 2>&1; then
    tail -n 40 "$apt_log" >&2
    rm -f "$apt_log"
    die "apt-get install failed"
  fi
  rm -f "$apt_log"
  say "apt packages installed"
fi

# --- 2. Node and npm packages ----------------------------------------------------------------
command -v node >/dev/null || die "node not found: install Node.js 20 or newer"
node_major="$(node -p 'process.versions.node.split(".")[0]')"
[ "$node_major" -ge 20 ] || die "Node.js $(node -v) is too old: Phago needs Node.js 20 or newer"

lock_hash="$(sha256sum package-lock.json | cut -d' ' -f1)"
npm_stamp="node_modules/.phago-npm-ci.stamp"   # lives inside node_modules: deleting it resets
if [ -d node_modules ] && [ -f "$npm_stamp" ] && [ "$(cat "$npm_stamp")" = "$lock_hash" ]; then
  say "npm packages up to date"
else
  say "npm ci (package-lock.json $(printf '%.12s' "$lock_hash"))"
  npm ci --no-audit --no-fund --loglevel=error
  echo "$lock_hash" > "$npm_stamp"
fi

# --- 3. LiquidFun sources ----------------------------------------------------------------------
say "$(bash scripts/fetch-liquidfun.sh | tail -n 1)"

# --- 4. wasm core and site ---------------------------------------------------------------------
say "building wasm core (build/wasm)"
logs="$(mktemp -d)"
trap 'rm -rf "$logs"' EXIT
wasm_log="$logs/wasm.log"
if ! bash scripts/build-wasm.sh >"$wasm_log" 2>&1; then
  tail -n 80 "$wasm_log" >&2
  die "wasm build failed (scripts/build-wasm.sh)"
fi
grep -E '^(wasm:|ninja: no work)' "$wasm_log" | sed 's/^/[setup]   /' || true

# The site is rebuilt only when one of its inputs changed (sources, public files, configs, the
# generated core, the lock file) or dist/ is missing.
site_inputs() {
  {
    find index.html vite.config.* vite.lib.config.* tsconfig*.json package-lock.json scripts/bake_textures.mjs scripts/png_recompress.mjs scripts/pixi_lib_alias.mjs scripts/start_screen_html.mjs -maxdepth 0 -type f 2>/dev/null
    find web public examples -type f \
      ! -name '*.test.ts' ! -path 'web/**/__tests__/*' 2>/dev/null
  } | LC_ALL=C sort | xargs -r sha256sum | sha256sum | cut -d' ' -f1
}
site_hash="$(site_inputs)"
site_stamp="build/site.stamp"
if [ -f dist/index.html ] && [ -f "$site_stamp" ] && [ "$(cat "$site_stamp")" = "$site_hash" ]; then
  say "site up to date (dist/)"
else
  say "building site (vite build -> dist/)"
  vite_log="$logs/vite.log"
  if ! node node_modules/vite/bin/vite.js build --logLevel warn >"$vite_log" 2>&1; then
    tail -n 80 "$vite_log" >&2
    die "site build failed (vite build)"
  fi
  [ -s "$vite_log" ] && sed 's/^/[setup]   /' "$vite_log"
  [ -f dist/index.html ] || die "vite build produced no dist/index.html"
  say "building the embedding library (vite build --config vite.lib.config.ts -> dist/lib/)"
  if ! node node_modules/vite/bin/vite.js build --config vite.lib.config.ts --mode lib --logLevel warn >"$vite_log" 2>&1; then
    tail -n 80 "$vite_log" >&2
    die "library build failed (vite build --config vite.lib.config.ts)"
  fi
  [ -s "$vite_log" ] && sed 's/^/[setup]   /' "$vite_log"
  if ! node node_modules/typescript/bin/tsc -p tsconfig.lib.json >"$vite_log" 2>&1; then
    cat "$vite_log" >&2
    die "library type declarations failed (tsc -p tsconfig.lib.json)"
  fi
  echo "export * from './types/embed/index';" > dist/lib/phago.d.ts
  [ -f dist/lib/phago.js ] || die "the library build produced no dist/lib/phago.js"
  # A strict CSP (docs/embedding.md) forbids eval: the bundles must not need it.
  if grep -lE '\beval\(|new Function\(' dist/lib/*.js dist/lib/assets/*.js dist/assets/*.js >"$vite_log" 2>/dev/null; then
    cat "$vite_log" >&2
    die "a bundle uses eval or new Function (would break under a strict Content-Security-Policy)"
  fi
  mkdir -p build
  echo "$site_hash" > "$site_stamp"
fi

# --- 5. native core and tests (--test) ----------------------------------------------------------
if [ "$with_test" = 1 ]; then
  say "building native core and tests (build/native)"
  native_log="$logs/native.log"
  if ! bash scripts/build-native.sh >"$native_log" 2>&1; then
    tail -n 80 "$native_log" >&2
    die "native build failed (scripts/build-native.sh)"
  fi
  grep -E '^ninja: no work' "$native_log" | sed 's/^/[setup]   /' || true
fi

say "done in $((SECONDS - t0)) s"
