#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build/fuzz and either replays the
# committed seed corpus once (--replay, used by npm test) or fuzzes each target for N seconds
# (default 60; `npm run fuzz -- 600`), then merges what it found into the committed corpus
# (wasm/fuzz/corpus-<target>.tar.gz, minimised by libFuzzer's -merge).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/fetch-liquidfun.sh" >/dev/null
out="$root/build/fuzz"
if [ ! -f "$out/CMakeCache.txt" ]; then
  CXX=clang++-14 cmake -S "$root/wasm/fuzz" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$out" -j2 >/dev/null
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
for t in scene api; do
  rm -rf "$out/corpus-$t" && mkdir -p "$out/corpus-$t"
  tar -xzf "$root/wasm/fuzz/corpus-$t.tar.gz" -C "$out/corpus-$t"
done

if [ "${1:-}" = "--replay" ]; then
  for t in scene api; do
    n=$(ls "$out/corpus-$t" | wc -l)
    "$out/fuzz_$t" -runs=0 -artifact_prefix="$out/" "$out/corpus-$t" >/dev/null 2>"$out/replay-$t.log" ||
      { tail -40 "$out/replay-$t.log"; exit 1; }
    echo "fuzz corpus: $t, $n inputs replayed under ASan and UBSan, no crash, no leak"
  done
  exit 0
fi

seconds="${1:-60}"
for t in scene api; do
  echo "fuzzing $t for $seconds s"
  mkdir -p "$out/found-$t"
  "$out/fuzz_$t" -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 -artifact_prefix="$out/" \
    "$out/found-$t" "$out/corpus-$t" 2>&1 | grep -E "^(stat::number_of_executed_units|stat::new_units_added|==|SUMMARY)" || true
  rm -rf "$out/merged-$t" && mkdir -p "$out/merged-$t"
  "$out/fuzz_$t" -merge=1 -artifact_prefix="$out/" "$out/merged-$t" "$out/corpus-$t" "$out/found-$t" >/dev/null 2>&1
  tar -C "$out/merged-$t" -czf "$root/wasm/fuzz/corpus-$t.tar.gz" .
  echo "corpus $t: $(ls "$out/merged-$t" | wc -l) inputs"
done
ls "$out"/crash-* "$out"/leak-* 2>/dev/null && { echo "crashes found: see above" >&2; exit 1; }
echo "no crash found"
