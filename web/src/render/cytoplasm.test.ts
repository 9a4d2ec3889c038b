import { describe, expect, it } from 'vitest';
import { particleSizeFactor, particleTint } from './cytoplasm';

const rgb = (t: number) => [t & 0xff, (t >>> 8) & 0xff, (t >>> 16) & 0xff, t >>> 24] as const;

describe('cytoplasm particle looks from id and generation', () => {
  it('initial fill: pale beige hyaloplasm with about one in seven dark granules', () => {
    let dark = 0;
    for (let id = 0; id < 5000; id++) {
      const [r, g, b, a] = rgb(particleTint(id, 0));
      expect(a).toBe(255);
      expect(r).toBeGreaterThanOrEqual(g);
      expect(g).toBeGreaterThanOrEqual(b);
      if (r < 150) dark++;
    }
    expect(dark / 5000).toBeGreaterThan(0.11);
    expect(dark / 5000).toBeLessThan(0.17);
  });

  it('grown cytoplasm (any later generation) is greener than the fill, and a tint is fixed by its id', () => {
    for (let id = 0; id < 1000; id++) {
      const [r, g, b] = rgb(particleTint(id, 1 + (id % 3)));
      expect(g).toBeGreaterThan(r);
      expect(r).toBeGreaterThan(b);
      expect(particleTint(id, 2)).toBe(particleTint(id, 1));
    }
  });

  it('size factors lie in 0.6 … 1.6, mostly small', () => {
    let small = 0;
    for (let id = 0; id < 5000; id++) {
      const f = particleSizeFactor(id);
      expect(f).toBeGreaterThanOrEqual(0.6);
      expect(f).toBeLessThan(1.6);
      if (f < 1.1) small++;
    }
    expect(small / 5000).toBeGreaterThan(0.6);
  });
});
