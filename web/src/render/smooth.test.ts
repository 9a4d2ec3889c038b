import { describe, expect, it } from 'vitest';
import { smooth } from './smooth';

describe('smooth', () => {
  it('is 0 up to e0, 1 from e1 and the cubic 3t² − 2t³ between, also run downward (e0 > e1)', () => {
    expect([smooth(0.2, 0.8, 0), smooth(0.2, 0.8, 0.2), smooth(0.2, 0.8, 0.8), smooth(0.2, 0.8, 2)]).toEqual([0, 0, 1, 1]);
    expect(smooth(0.2, 0.8, 0.5)).toBeCloseTo(0.5, 12);
    expect(smooth(0, 1, 0.25)).toBeCloseTo(0.15625, 12);
    expect(smooth(1, 0.97, 1.5)).toBe(0);
    expect(smooth(1, 0.97, 0.5)).toBe(1);
  });
});
