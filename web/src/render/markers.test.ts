// On-world markers: placement in screen space, the score popup's rise and fade, ownership tests.
import { describe, expect, it } from 'vitest';
import { ARROW_PX, arrowPlacement, CHEVRON_PX, clearOfLabel, DEFAULT_HINTS, labelPlacement, SCORE_RISE_PX, scorePopup } from './marker_rules';

describe('green arrow', () => {
  it('sits above the cell top in screen pixels, bobbing a few pixels (still with reduced motion)', () => {
    const ys = Array.from({ length: 50 }, (_, i) => arrowPlacement(300, 200, i * 0.05, false).y);
    expect(Math.max(...ys)).toBeLessThanOrEqual(200 - ARROW_PX.gap);
    expect(Math.min(...ys)).toBeGreaterThanOrEqual(200 - ARROW_PX.gap - ARROW_PX.bob - 1e-9);
    expect(Math.max(...ys) - Math.min(...ys)).toBeGreaterThan(ARROW_PX.bob * 0.8);
    const still = Array.from({ length: 20 }, (_, i) => arrowPlacement(300, 200, i * 0.1, true).y);
    expect(new Set(still).size).toBe(1);
    expect(arrowPlacement(300, 200, 0, true).x).toBe(300);
  });
});

describe('score gain', () => {
  it('rises and fades out over its life; with reduced motion it only fades', () => {
    const start = scorePopup(0, false),
      mid = scorePopup(0.5, false),
      end = scorePopup(1, false);
    expect(start.rise).toBe(0);
    expect(mid.rise).toBeGreaterThan(SCORE_RISE_PX * 0.5);
    expect(end.rise).toBeCloseTo(SCORE_RISE_PX, 9);
    expect(mid.alpha).toBeCloseTo(1, 9);
    expect(end.alpha).toBeCloseTo(0, 9);
    expect(scorePopup(0.5, true).rise).toBe(0);
    expect(scorePopup(0.9, true).alpha).toBeLessThan(1);
  });
});

describe('consumption marker label', () => {
  it('goes once above the highest chevron, or nowhere without chevrons', () => {
    expect(labelPlacement([])).toBeNull();
    const at = labelPlacement([
      { x: 10, y: 300 },
      { x: 50, y: 120 },
      { x: 90, y: 200 },
    ])!;
    expect(at.x).toBe(50);
    expect(at.y).toBeLessThan(120 - CHEVRON_PX.h);
  });

  it('is off by default, with the Q key named', () => {
    expect(DEFAULT_HINTS.absorbableArrows).toBe(false);
    expect(DEFAULT_HINTS.consumeMarker).toBe(false);
    expect(DEFAULT_HINTS.consumeKeyLabel).toMatch(/Q/);
  });
});

describe('score gain and key label', () => {
  const label = { x: 200, y: 100, w: 60, h: 20 }; // spans x 170 … 230, y 80 … 100
  const overlaps = (x: number, y: number, w: number, h: number) => Math.abs(x - label.x) < (w + label.w) / 2 && y > label.y - label.h && y - h < label.y;

  it('moves a rising "+5" above the "hold Q" label wherever it would run through it', () => {
    for (let y = 160; y >= 40; y -= 2) {
      const at = clearOfLabel(205, y, 30, 22, label);
      expect(overlaps(205, at, 30, 22), `popup bottom at ${y} drawn at ${at}`).toBe(false);
      expect(at).toBeLessThanOrEqual(y);
    }
  });

  it('leaves a popup alone when there is no label or it is beside it', () => {
    expect(clearOfLabel(205, 95, 30, 22, null)).toBe(95);
    expect(clearOfLabel(300, 95, 30, 22, label)).toBe(95);
  });
});
