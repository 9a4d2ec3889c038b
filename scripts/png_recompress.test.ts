import { readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { recompressPng } from './png_recompress.mjs';

/** The chunks of a PNG: type and body. */
function chunks(png: Buffer): { type: string; body: Buffer }[] {
  const out = [];
  for (let at = 8; at + 12 <= png.length; at += 12 + png.readUInt32BE(at)) {
    out.push({ type: png.toString('latin1', at + 4, at + 8), body: png.subarray(at + 8, at + 8 + png.readUInt32BE(at)) });
  }
  return out;
}
const scanlines = (png: Buffer) =>
  inflateSync(
    Buffer.concat(
      chunks(png)
        .filter((c) => c.type === 'IDAT')
        .map((c) => c.body),
    ),
  );

describe('recompressPng', () => {
  const png = readFileSync(new URL('../docs/division-sequence.png', import.meta.url));

  it('keeps the scanlines byte for byte and every other chunk, in one IDAT, no larger', () => {
    const out = recompressPng(png);
    expect(scanlines(out).equals(scanlines(png))).toBe(true);
    expect(out.length).toBeLessThanOrEqual(png.length);
    const types = chunks(out).map((c) => c.type);
    expect(types.filter((t) => t === 'IDAT')).toHaveLength(1);
    expect(types.filter((t) => t !== 'IDAT')).toEqual([...new Set(chunks(png).map((c) => c.type))].filter((t) => t !== 'IDAT'));
    expect(
      chunks(out)
        .find((c) => c.type === 'IHDR')!
        .body.equals(chunks(png).find((c) => c.type === 'IHDR')!.body),
    ).toBe(true);
  });

  it('refuses what is not a PNG', () => {
    expect(() => recompressPng(Buffer.from('GIF89a'))).toThrow(/not a PNG/);
  });
});
