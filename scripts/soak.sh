#!/usr/bin/env bash
# The long stability run: seeded AI play on the demo scene (or <scene>, e.g. survival: rivals that
# hunt and engulf) for N simulated minutes (default 30) at every quality level (or <levels...>),
# every invariant checked every step. Prints progress and a summary; fails if any step violates
# an invariant. Usage: npm run soak [-- <minutes> [<scene> [<level>...]]]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
minutes="${1:-30}"
scene="${2:-demo}"
levels=("${@:3}")
[ ${#levels[@]} -gt 0 ] || levels=(low medium high ultra)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
node -e '
  const q = require(process.argv[1]);
  for (const l of q.levels) require("fs").writeFileSync(`${process.argv[2]}/${l.name}.json`, JSON.stringify(l));
' "$root/public/quality.json" "$tmp"
status=0
for level in "${levels[@]}"; do
  echo "soak: $scene, $level, $minutes simulated minutes"
  "$root/build/native/phago_bench" soak "$root/public/scenes/$scene.json" "$tmp/$level.json" "$minutes" | tee -a "$tmp/summary" || status=1
done
echo "summary:"
cat "$tmp/summary"
exit $status
