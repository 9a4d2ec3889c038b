import { describe, expect, it } from 'vitest';
import { formatLength, roundLength, scaleBar } from './scale_bar_length';

describe('the scale bar length', () => {
  it('is the largest of 1, 2, 5 times a power of ten that fits', () => {
    expect([0.7, 1, 1.9, 2, 4.99, 5, 9.99, 10, 19, 20, 49, 50, 99, 100, 180, 260, 999].map(roundLength)).toEqual([
      0.5, 1, 1, 2, 2, 5, 5, 10, 10, 20, 20, 50, 50, 100, 100, 200, 500,
    ]);
    expect(roundLength(0)).toBe(0);
    expect(roundLength(NaN)).toBe(0);
  });

  it('is drawn at its true length for every zoom: pixels / zoom × µm per unit = the label', () => {
    for (const zoom of [5, 7.3, 16, 23.9, 40]) {
      for (const um of [0.65, 1, 25]) {
        const bar = scaleBar(zoom, um, 160);
        expect(bar.pixels).toBeLessThanOrEqual(160 + 1e-9);
        expect(bar.pixels).toBeGreaterThan(160 / 2.5 - 1e-9); // 1-2-5 steps are at most 2.5 apart
        expect((bar.pixels / zoom) * um).toBeCloseTo(bar.micrometres, 9);
      }
    }
    // 16 px per unit at 0.65 µm per unit: 160 px are 6.5 µm, so the bar shows 5 µm in 123 px.
    expect(scaleBar(16, 0.65, 160)).toEqual({ micrometres: 5, pixels: expect.closeTo(123.08, 2) });
  });

  it('reads in µm, and in mm from 1000 µm', () => {
    expect(formatLength(5)).toBe('5 µm');
    expect(formatLength(0.5)).toBe('0.5 µm');
    expect(formatLength(12.345)).toBe('12.3 µm');
    expect(formatLength(1000)).toBe('1 mm');
    expect(formatLength(2500)).toBe('2.5 mm');
  });
});
