#!/usr/bin/env bash
# Runs every test suite in order and stops at the first failure:
#   1. static checks: the state layout's generated files are current (scripts/gen-state-layout.mjs
#      --check) and no numeric field offset is used elsewhere (scripts/check-offsets.mjs); the type
#      checker (tsc --noEmit), typescript-eslint (eslint.config.js), the formatter (prettier --check)
#      and the download sizes against their budget (scripts/bench/size_budget.json; bytes, not timings)
#   2. native GoogleTest tests of the core (build/native, built by `scripts/setup.sh --test`)
#   3. the fuzz seed corpus replayed under ASan and UBSan (scripts/fuzz.sh --replay)
#   4. vitest: TypeScript unit tests and Node tests that load the real wasm build
#   5. Playwright: end-to-end tests in Debian's Chromium against the built page (dist/)
#   6. the benchmark's --quick mode, whose JSON must have every field (figures go to build/bench)
# Run `bash scripts/setup.sh --test` first (`npm test` does both).
# Extra arguments are passed to Playwright, e.g. `bash scripts/test.sh --grep zoom`.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

t_all=$SECONDS
stage_no=0
stages=6
stage() {
  stage_no=$((stage_no + 1))
  printf '\n==================== [test %d/%d] %s ====================\n' "$stage_no" "$stages" "$*"
  t_stage=$SECONDS
}
passed() { printf -- '---- %s passed in %d s\n' "$1" "$((SECONDS - t_stage))"; }
trap 'rc=$?; [ $rc -eq 0 ] || printf "\n[test] FAILED in stage %d (exit %d) after %d s\n" "$stage_no" "$rc" "$((SECONDS - t_all))" >&2' EXIT

# --- 1. static checks ---------------------------------------------------------------------------
stage "state layout (wasm/schema/state_layout.json), tsc --noEmit, eslint, prettier --check"
node scripts/gen-state-layout.mjs --check
node scripts/check-offsets.mjs
node node_modules/typescript/bin/tsc --noEmit -p .
node node_modules/eslint/bin/eslint.js .
node node_modules/prettier/bin/prettier.cjs --check --log-level warn '**/*.{ts,mjs,js}'
# The download sizes of the built page against their budget (bytes, not timings).
node scripts/bench/sizes.mjs --check
passed "static checks"

# --- 2. native ----------------------------------------------------------------------------------
stage "native GoogleTest (build/native)"
[ -x build/native/phago_tests ] || { echo "build/native/phago_tests missing: run 'bash scripts/setup.sh --test'" >&2; exit 1; }
ctest --test-dir build/native --output-on-failure --no-tests=error -j "$(nproc)" --timeout 600
passed "native tests"

# --- 3. fuzz corpus -----------------------------------------------------------------------------
stage "fuzz seed corpus under ASan + UBSan (build/fuzz)"
bash scripts/fuzz.sh --replay
passed "fuzz corpus"

# --- 4. vitest ----------------------------------------------------------------------------------
stage "vitest (web/**/*.test.ts, wasm/tests/js/**/*.test.ts, scripts/**/*.test.ts)"
node node_modules/vitest/vitest.mjs run
passed "vitest"

# --- 5. Playwright ------------------------------------------------------------------------------
stage "Playwright e2e in /usr/bin/chromium (tests/e2e)"
[ -f dist/index.html ] || { echo "dist/index.html missing: run 'bash scripts/setup.sh'" >&2; exit 1; }
# A free port for the preview server Playwright starts (4173 unless taken, e.g. by another run).
if [ -z "${PHAGO_E2E_PORT:-}" ]; then
  PHAGO_E2E_PORT="$(node -e '
    const net = require("net");
    const tryPort = (p) => { const s = net.createServer();
      s.once("error", () => tryPort(p === 4173 ? 0 : p));
      s.listen(p, "127.0.0.1", () => { const port = s.address().port; s.close(() => console.log(port)); }); };
    tryPort(4173);')"
  export PHAGO_E2E_PORT
fi
node node_modules/@playwright/test/cli.js test "$@"
passed "Playwright"

# --- 6. bench --quick ----------------------------------------------------------------------------
stage "npm run bench -- --quick (into build/bench; docs/performance.md comes from a full run)"
node scripts/bench.mjs --quick --out build/bench
node scripts/bench/check.mjs build/bench/performance.json
passed "bench --quick"

printf '\n[test] all suites passed in %d s\n' "$((SECONDS - t_all))"
