// The frame loop's fixed-step clock and the launch parameters.
import { describe, expect, it } from 'vitest';
import { FixedStepClock, MAX_STEPS_PER_FRAME } from './fixed_step';
import { parseLaunchParams } from './url_params';

describe('fixed-step clock', () => {
  it('turns real time into whole steps and carries the remainder', () => {
    const c = new FixedStepClock(1 / 60);
    expect(c.advance(1 / 120)).toBe(0);
    expect(c.advance(1 / 120 + 1e-9)).toBe(1);
    expect(c.advance(2.5 / 60)).toBe(2);
    expect(c.advance(0.6 / 60)).toBe(1);
  });

  it('caps the steps per frame and drops the backlog of a stalled tab', () => {
    const c = new FixedStepClock(1 / 60);
    expect(c.advance(10)).toBe(MAX_STEPS_PER_FRAME);
    expect(c.advance(0)).toBe(0);
    expect(c.advance(-1)).toBe(0);
  });
});

describe('URL parameters', () => {
  it('defaults to the demo scene and accepts plain names and integer seeds', () => {
    expect(parseLaunchParams('')).toEqual({ scene: 'demo', seed: 1 });
    expect(parseLaunchParams('?scene=test-invalid&seed=4242')).toEqual({ scene: 'test-invalid', seed: 4242 });
  });

  it('refuses path characters and non-integer seeds, naming the value', () => {
    expect(() => parseLaunchParams('?scene=..%2Findex')).toThrow(/scene/);
    expect(() => parseLaunchParams('?scene=Demo')).toThrow(/scene/);
    expect(() => parseLaunchParams('?seed=abc')).toThrow(/seed.*abc/);
    expect(() => parseLaunchParams('?seed=-1')).toThrow(/seed/);
    expect(() => parseLaunchParams('?seed=1.5')).toThrow(/seed/);
    expect(() => parseLaunchParams('?seed=99999999999')).toThrow(/seed/);
  });
});
