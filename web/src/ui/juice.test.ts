// The juice rules: what shows with which settings, and how the vignette tightens.
import { describe, expect, it } from 'vitest';
import { BEAT_SECONDS, juiceOn, lastSecondsBeat, swallowVibration, SWALLOW_VIBRATION_MS, VIGNETTE_ONSET, VIGNETTE_SECONDS, vignetteAmount } from './juice';

const on = { effects: true, reducedMotion: false, vibrate: false };

describe('game feel feedback (docs/game.md, "Juice")', () => {
  it('shows nothing with reduced motion or with the effects setting off', () => {
    expect(juiceOn(on)).toBe(true);
    expect(juiceOn({ ...on, reducedMotion: true })).toBe(false);
    expect(juiceOn({ ...on, effects: false })).toBe(false);
    for (const t of [0, 1, 5, 9.9]) {
      expect(vignetteAmount(t, { ...on, reducedMotion: true })).toBe(0);
      expect(vignetteAmount(t, { ...on, effects: false })).toBe(0);
      expect(lastSecondsBeat(t, { ...on, reducedMotion: true })).toBe(0);
      expect(lastSecondsBeat(t, { ...on, effects: false })).toBe(0);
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

  it('is felt as soon as the last ten seconds start, not only in the final two', () => {
    expect(VIGNETTE_ONSET).toBeGreaterThanOrEqual(0.25);
    expect(vignetteAmount(9.99, on)).toBeGreaterThanOrEqual(VIGNETTE_ONSET);
    expect(vignetteAmount(5, on)).toBeGreaterThan(0.45);
  });

  it('beats once per whole second of the last ten, with the tick, and holds still at the end', () => {
    expect(lastSecondsBeat(12, on)).toBe(0);
    expect(lastSecondsBeat(10, on)).toBe(0);
    expect(lastSecondsBeat(0, on)).toBe(0);
    expect(lastSecondsBeat(-1, on)).toBe(0);
    expect(lastSecondsBeat(Number.NaN, on)).toBe(0);
    for (let second = 9; second >= 1; second--) {
      expect(lastSecondsBeat(second, on), `at ${second} s`).toBe(1);
      expect(lastSecondsBeat(second - 0.1, on)).toBeLessThan(1);
      expect(lastSecondsBeat(second - 0.1, on)).toBeGreaterThan(0);
      expect(lastSecondsBeat(second - BEAT_SECONDS, on)).toBeCloseTo(0, 9);
      expect(lastSecondsBeat(second - 0.5, on), 'settled between beats').toBe(0);
    }
  });

  it('vibrates on a swallow only when asked and possible, whatever the motion setting', () => {
    expect(swallowVibration(on, true)).toBe(0);
    expect(swallowVibration({ ...on, vibrate: true }, false)).toBe(0);
    expect(swallowVibration({ ...on, vibrate: true }, true)).toBe(SWALLOW_VIBRATION_MS);
    expect(swallowVibration({ ...on, vibrate: true, reducedMotion: true }, true)).toBe(SWALLOW_VIBRATION_MS);
  });
});
