// FNV-1a (32-bit) over the bytes of the state buffer's words, little-endian as they lie in wasm
// memory: two worlds with the same hash are, for all practical purposes, bit-identical. Used by
// the snapshot's `hash` and `hashAtStart` for determinism checks (same seed, same world). Header
// word 51, where the core writes the same hash itself, is taken as 0, so the two agree
// (docs/state-buffer.md) and replays (docs/replay.md) can be compared with the page.

const FNV_OFFSET = 0x811c9dc5;
const FNV_PRIME = 0x01000193;

/** FNV-1a of `count` words of `words` from index `start`; a 32-bit unsigned integer. The word at
 * absolute index `zeroAt` (if any) is hashed as 0: the core stores its own hash there. */
export function fnv1aWords(words: Uint32Array, start = 0, count = words.length - start, zeroAt = -1): number {
  let h = FNV_OFFSET;
  const end = Math.min(words.length, start + count);
  for (let i = Math.max(0, start); i < end; i++) {
    const w = i === zeroAt ? 0 : words[i]!;
    h = Math.imul(h ^ (w & 0xff), FNV_PRIME);
    h = Math.imul(h ^ ((w >>> 8) & 0xff), FNV_PRIME);
    h = Math.imul(h ^ ((w >>> 16) & 0xff), FNV_PRIME);
    h = Math.imul(h ^ (w >>> 24), FNV_PRIME);
  }
  return h >>> 0;
}

/** The hash as 8 hex digits, the form the snapshot reports. */
export function hashHex(h: number): string {
  return (h >>> 0).toString(16).padStart(8, '0');
}
