#!/usr/bin/env bash
# The long stability run: seeded AI play on the demo scene for N simulated minutes (default 30)
# at every quality level, every invariant checked every step. Prints progress and a summary;
# fails if any step violates an invariant. Usage: npm run soak [-- <minutes>]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
minutes="${1:-30}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
node -e '
  const q = require(process.argv[1]);
  for (const l of q.levels) require("fs").writeFileSync(`${process.argv[2]}/${l.name}.json`, JSON.stringify(l));
' "$root/public/quality.json" "$tmp"
status=0
for level in low medium high ultra; do
  echo "soak: $level, $minutes simulated minutes"
  "$root/build/native/phago_bench" soak "$root/public/scenes/demo.json" "$tmp/$level.json" "$minutes" | tee -a "$tmp/summary" || status=1
done
echo "summary:"
cat "$tmp/summary"
exit $status
