// The imaging modes' names and cycle, and the optical-path-length images they draw from.
import { describe, expect, it } from 'vitest';
import { OPL_ENCODING } from './atlas_layout';
import { membraneOpl, oplTexel, redCellThickness, rodThickness, DEFAULT_OPL } from './opl_images';
import { isOptics, nextOptics, OPTICS_MODES, type Optics } from './optics';

describe('imaging modes', () => {
  it('cycles bright field → phase → dark field → DIC → bright field, visiting every mode once', () => {
    expect(nextOptics('brightfield')).toBe('phase');
    expect(nextOptics('phase')).toBe('darkfield');
    expect(nextOptics('darkfield')).toBe('dic');
    expect(nextOptics('dic')).toBe('brightfield');
    const seen = new Set<string>();
    let m: Optics = OPTICS_MODES[0];
    for (let i = 0; i < OPTICS_MODES.length; i++, m = nextOptics(m)) seen.add(m);
    expect(seen.size).toBe(OPTICS_MODES.length);
  });

  it('knows exactly the four documented names', () => {
    for (const m of ['brightfield', 'phase', 'darkfield', 'dic']) expect(isOptics(m)).toBe(true);
    for (const bad of ['Phase', 'phase-contrast', '', 'fluorescence', null, 3, undefined]) expect(isOptics(bad)).toBe(false);
  });
});

describe('optical path length images', () => {
  it('encodes OPL so that multiplied texels add their OPLs', () => {
    expect(oplTexel(0)).toBe(1);
    const a = 0.13,
      b = 0.21;
    expect(-Math.log(oplTexel(a) * oplTexel(b)) / OPL_ENCODING).toBeCloseTo(a + b, 10);
    // 8-bit texels still tell the thickest objects apart from each other (no saturation below 1.5 waves).
    expect(Math.round(oplTexel(1.5) * 255)).toBeGreaterThan(2);
  });

  it('draws the red cell biconcave: thin in the middle, thickest on a ring at about 0.7 of the radius, nothing past the rim', () => {
    const centre = redCellThickness(0);
    let peakAt = 0,
      peak = 0;
    for (let i = 0; i <= 100; i++) {
      const t = redCellThickness(i / 100);
      if (t > peak) [peak, peakAt] = [t, i / 100];
    }
    expect(peak).toBeCloseTo(1, 3);
    expect(peakAt).toBeGreaterThan(0.6);
    expect(peakAt).toBeLessThan(0.8);
    // Evans & Fung: 0.81 µm in the middle against 2.6 µm at the ring.
    expect(centre).toBeGreaterThan(0.3);
    expect(centre).toBeLessThan(0.4);
    expect(redCellThickness(1)).toBe(0);
  });

  it('draws a bacillus solid, thickest on its axis and thinning like a cylinder to nothing at its rim', () => {
    expect(rodThickness(0, 10)).toBe(1);
    expect(rodThickness(5, 10)).toBeCloseTo(Math.sqrt(0.75), 3);
    for (let d = 0; d < 10; d += 0.5) expect(rodThickness(d + 0.5, 10)).toBeLessThanOrEqual(rodThickness(d, 10));
    expect(rodThickness(10, 10)).toBe(0);
    expect(rodThickness(12, 10)).toBe(0);
    // 1 µm of cytoplasm, Δn ≈ 0.055, in waves of 550 nm: between a thin lamella and a red cell's ring.
    expect(DEFAULT_OPL.bacillus).toBeGreaterThan(DEFAULT_OPL.amoebaEdge);
    expect(DEFAULT_OPL.bacillus).toBeLessThan(DEFAULT_OPL.redCell);
  });

  it('gives the amoeba no OPL outside its outline and its lamella inside, matching the fill', () => {
    expect(membraneOpl(0)).toBeLessThan(1e-4);
    expect(membraneOpl(1)).toBeCloseTo(DEFAULT_OPL.amoebaEdge, 3);
    let max = 0;
    for (let i = 0; i <= 100; i++) max = Math.max(max, membraneOpl(i / 100));
    expect(max).toBeGreaterThan(DEFAULT_OPL.amoebaEdge); // the cortex just inside
  });
});
