// The juice rules: what shows with which settings, and how the vignette tightens.
import { describe, expect, it } from 'vitest';
import { juiceOn, swallowVibration, SWALLOW_VIBRATION_MS, VIGNETTE_SECONDS, vignetteAmount } from './juice';

const on = { effects: true, reducedMotion: false, vibrate: false };

describe('game feel feedback (docs/game.md, "Juice")', () => {
  it('shows nothing with reduced motion or with the effects setting off', () => {
    expect(juiceOn(on)).toBe(true);
    expect(juiceOn({ ...on, reducedMotion: true })).toBe(false);
    expect(juiceOn({ ...on, effects: false })).toBe(false);
    for (const t of [0, 1, 5, 9.9]) {
      expect(vignetteAmount(t, { ...on, reducedMotion: true })).toBe(0);
      expect(vignetteAmount(t, { ...on, effects: false })).toBe(0);
    }
  });

  it('tightens the vignette only in the last ten seconds, hardest at the end', () => {
    expect(VIGNETTE_SECONDS).toBe(10);
    expect(vignetteAmount(90, on)).toBe(0);
    expect(vignetteAmount(10, on)).toBe(0);
    expect(vignetteAmount(Number.NaN, on)).toBe(0);
    const seq = [9, 6, 3, 0].map((t) => vignetteAmount(t, on));
    for (let i = 1; i < seq.length; i++) expect(seq[i]!).toBeGreaterThan(seq[i - 1]!);
    expect(vignetteAmount(0, on)).toBe(1);
    expect(vignetteAmount(-2, on)).toBe(1);
  });

  it('vibrates on a swallow only when asked and possible, whatever the motion setting', () => {
    expect(swallowVibration(on, true)).toBe(0);
    expect(swallowVibration({ ...on, vibrate: true }, false)).toBe(0);
    expect(swallowVibration({ ...on, vibrate: true }, true)).toBe(SWALLOW_VIBRATION_MS);
    expect(swallowVibration({ ...on, vibrate: true, reducedMotion: true }, true)).toBe(SWALLOW_VIBRATION_MS);
  });
});
