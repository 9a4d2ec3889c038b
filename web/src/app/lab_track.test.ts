import { describe, expect, it } from 'vitest';
import { amoebaActivity, stageActivity } from './lab_objects';
import { pathSpeed, Track, trackCsv } from './lab_track';
import { AmoebaFlag, Stage } from '../core/state_layout';

describe('a track', () => {
  it("exports time in the organisms' seconds and positions in µm", () => {
    const t = new Track(1, 'neutrophil');
    t.add(2, 10, -4);
    t.add(2, 11, -4); // same simulated time: kept once
    t.add(2.5, 12, -3);
    expect(t.samples).toHaveLength(2);
    expect(trackCsv(t.samples, 0.65, 10)).toBe('time_s,x_um,y_um\n0,6.5,-2.6\n5,7.8,-1.95\n');
  });

  it("reads speed in µm per minute of the organisms' time, over readings spaced so wobble adds nothing", () => {
    // 1 unit per simulated second along x with a 0.05-unit wobble every frame; 0.65 µm per unit, ×10.
    const samples = [];
    for (let i = 0; i <= 600; i++) samples.push({ t: i / 60, x: i / 60, y: i % 2 ? 0.05 : 0 });
    const v = pathSpeed(samples, 0.65, 10)!;
    expect(v).toBeCloseTo((0.65 / 10) * 60, 1); // 3.9 µm/min
    expect(pathSpeed(samples.slice(0, 1), 0.65, 10)).toBeNull();
    // Only what came after `since`.
    expect(pathSpeed(samples, 0.65, 10, 5)).toBeCloseTo(3.9, 1);
  });
});

describe('what the card says an object is doing', () => {
  it("follows the state buffer's stages and flags", () => {
    expect(stageActivity(Stage.Free, 'swimming')).toBe('swimming');
    expect(stageActivity(Stage.Absorbing, 'x')).toBe('being engulfed');
    expect(stageActivity(Stage.Absorbed, 'x')).toBe('engulfed, inside a food vacuole');
    expect(stageActivity(Stage.Consuming, 'x')).toBe('being digested');
    expect(amoebaActivity(AmoebaFlag.Moving, 0)).toBe('crawling');
    expect(amoebaActivity(0, 2)).toBe('resting, holding 2 engulfed');
    expect(amoebaActivity(AmoebaFlag.Consuming | AmoebaFlag.Moving, 1)).toBe('digesting');
    expect(amoebaActivity(AmoebaFlag.Frozen, 1)).toBe('engulfing a cell');
  });
});
