// Colour packing, the tint boost that keeps grown cytoplasm distinct, and the membrane profile.
import { describe, expect, it } from 'vitest';
import { boosted, packColor, rgba, white } from './colour';
import { BODY_FILL, membraneProfile } from './membrane';

const bytes = (c: number) => [c & 0xff, (c >>> 8) & 0xff, (c >>> 16) & 0xff, c >>> 24];
/** The core's tints (wasm/src/amoeba.cpp): hyaloplasm grey-beige, grown cytoplasm yellow-green. */
const tint = (r: number, g: number, b: number) => (r | (g << 8) | (b << 16) | (255 << 24)) >>> 0;

describe('colour packing', () => {
  it('keeps the state buffer byte order r, g, b, a', () => {
    expect(bytes(rgba(1, 0.5, 0, 0.2))).toEqual([255, 128, 0, 51]);
    expect(bytes(white(1))).toEqual([255, 255, 255, 255]);
    expect(bytes(packColor(tint(10, 20, 30), 0.5))).toEqual([10, 20, 30, 128]);
  });

  it('boosts chroma so grown cytoplasm stays apart from the original after blending', () => {
    const original = bytes(boosted(tint(200, 197, 193), 1));
    const grown = bytes(boosted(tint(176, 196, 156), 1));
    // Greenness (g minus the mean of r and b) is what tells grown cytoplasm apart.
    const green = (c: number[]) => c[1]! - (c[0]! + c[2]!) / 2;
    expect(green(grown) - green(original)).toBeGreaterThan(1.3 * (30 - 5));
    // A grey stays grey.
    expect(bytes(boosted(tint(120, 120, 120), 1)).slice(0, 3)).toEqual([120, 120, 120]);
  });
});

describe('membrane profile', () => {
  it('is clear outside, dark on the outline and ends in the body colour where the fill starts', () => {
    expect(membraneProfile(0)).toEqual([1, 1, 1].map((v) => expect.closeTo(v, 3)));
    const inner = membraneProfile(1);
    for (let c = 0; c < 3; c++) expect(inner[c]).toBeCloseTo(BODY_FILL[c]!, 3);
    const samples = Array.from({ length: 101 }, (_, i) => membraneProfile(i / 100)[0]);
    const darkest = samples.indexOf(Math.min(...samples));
    expect(darkest / 100).toBeGreaterThan(0.55); // on the outline (0.62 across the band)
    expect(darkest / 100).toBeLessThan(0.68);
    expect(Math.min(...samples)).toBeLessThan(0.75);
    // The bright line just inside is lighter than the body beyond it.
    expect(Math.max(...samples.slice(70, 90))).toBeGreaterThan(BODY_FILL[0] + 0.03);
  });
});
