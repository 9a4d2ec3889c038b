import { describe, expect, it } from 'vitest';
import { LOW_PASS_PASSES, lowPassClosed, normalsClosed, offsetClosed, roundCorners, selfCrossings, sharpestTurn, smoothClosed } from './rim';

const LINK_RADIUS = 0.78;
/** The offsets the amoeba layer draws, in link radii: band edge, membrane line, inner edge. */
const OFFSETS = [2.3, 1, 0.2];

/** A counter-clockwise chain of link centres 2 link radii apart: a circle of radius `r` whose
 * points between angles a0 and a1 are pulled toward the centre by `dent(t)` (t 0 … 1 across). */
function dentedChain(r: number, a0: number, a1: number, dent: (t: number) => number): Float64Array {
  const n = Math.round((2 * Math.PI * r) / (2 * LINK_RADIUS));
  const p = new Float64Array(n * 2);
  for (let i = 0; i < n; i++) {
    const a = (i / n) * Math.PI * 2;
    const t = (a - a0) / (a1 - a0);
    const rr = t > 0 && t < 1 ? r - dent(t) : r;
    p[i * 2] = Math.cos(a) * rr;
    p[i * 2 + 1] = Math.sin(a) * rr;
  }
  return p;
}

/** The smoothed chain and its normals, as the layer computes them. */
function smoothed(chain: Float64Array, sub = 3) {
  const n = chain.length / 2,
    m = n * sub;
  const curve = new Float64Array(m * 2),
    nrm = new Float64Array(m * 2);
  smoothClosed(chain, n, sub, curve);
  normalsClosed(curve, m, nrm);
  return { curve, nrm, m };
}

function rawOffset(curve: Float64Array, nrm: Float64Array, m: number, d: number): Float64Array {
  const out = new Float64Array(m * 2);
  for (let i = 0; i < m * 2; i++) out[i] = curve[i]! + nrm[i]! * d;
  return out;
}

/** Seeded LCG in [0, 1). */
function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32;
}

/** The cortex cell's chain at its trailing edge as the page drew it (the demo, crawling right,
 * t = 5.75 s): links 1.08 apart fold into a slot about two link radii wide and two links deep,
 * whose membrane line's fold spans more segments than the offset alone would suggest. */
const TRAILING_FOLD = new Float64Array([
  -39.132, -0.277, -39.226, 0.818, -39.273, 1.95, -39.57, 3.043, -39.853, 4.129, -40.303, 5.157, -40.894, 6.109, -41.656, 6.929, -42.567, 7.579, -43.58, 8.053,
  -44.664, 8.332, -45.78, 8.391, -46.88, 8.204, -47.902, 7.757, -48.789, 7.081, -49.486, 6.21, -50.103, 5.355, -50.684, 4.534, -51.29, 3.779, -51.81, 2.956,
  -51.195, 2.23, -50.944, 1.308, -51.748, 0.777, -52.496, 1.381, -53.359, 1.776, -54.023, 1.107, -54.96, 1.053, -55.248, 0.151, -56.18, -0.006, -56.335, -0.961,
  -55.49, -1.413, -55.085, -2.281, -54.506, -3.064, -54.558, -4.097, -54.683, -5.227, -54.564, -6.361, -54.183, -7.441, -53.554, -8.404, -52.755, -9.243,
  -51.82, -9.938, -50.771, -10.463, -49.644, -10.814, -48.47, -10.995, -47.275, -11.015, -46.084, -10.888, -44.914, -10.633, -43.774, -10.264, -42.679, -9.78,
  -41.591, -9.286, -40.539, -8.768, -39.532, -8.214, -38.582, -7.609, -37.718, -6.923, -37.012, -6.105, -36.66, -5.104, -36.986, -4.097, -37.511, -3.175,
  -38.016, -2.218, -38.523, -1.207,
]);

const SHAPES: [string, Float64Array][] = [
  ['a V-shaped dent where a pellet enters', dentedChain(12, 1, 1.5, (t) => 5 * (1 - Math.abs(2 * t - 1)))],
  ['a narrow, deep notch', dentedChain(10, 2, 2.25, (t) => 6 * Math.sin(Math.PI * t))],
  ['a sawtooth trailing edge', dentedChain(11, 2.6, 3.8, (t) => 1.6 * Math.abs(Math.sin(t * Math.PI * 5)))],
  ["the cortex cell's trailing fold, a slot two link radii wide", TRAILING_FOLD],
];

describe('offsetClosed', () => {
  for (const [name, chain] of SHAPES) {
    it(`keeps every rim offset of ${name} a simple curve, where the raw offset folds`, () => {
      expect(selfCrossings(chain, chain.length / 2), 'the chain itself is simple').toBe(0);
      expect(sharpestTurn(chain, chain.length / 2), 'the chain bends sharply').toBeGreaterThan(40);
      const { curve, nrm, m } = smoothed(chain);
      const band = OFFSETS[0]! * LINK_RADIUS;
      expect(selfCrossings(rawOffset(curve, nrm, m, band), m), 'the raw band edge folds').toBeGreaterThan(0);
      for (const k of OFFSETS) {
        const out = new Float64Array(m * 2);
        offsetClosed(curve, nrm, m, k * LINK_RADIUS, out);
        expect(selfCrossings(out, m), `offset ${k} link radii`).toBe(0);
      }
    });
  }

  it('turns no band triangle over: the band edge never runs backwards against the membrane line', () => {
    for (const [, chain] of SHAPES) {
      const { curve, nrm, m } = smoothed(chain);
      const line = new Float64Array(m * 2),
        edge = new Float64Array(m * 2);
      offsetClosed(curve, nrm, m, LINK_RADIUS, line);
      offsetClosed(curve, nrm, m, OFFSETS[0]! * LINK_RADIUS, edge);
      for (let i = 0; i < m; i++) {
        const j = (i + 1) % m;
        // Segment direction of the edge against the line's: a turned-over quad points backwards.
        const lx = line[j * 2]! - line[i * 2]!,
          ly = line[j * 2 + 1]! - line[i * 2 + 1]!;
        const ex = edge[j * 2]! - edge[i * 2]!,
          ey = edge[j * 2 + 1]! - edge[i * 2 + 1]!;
        expect(lx * ex + ly * ey, `segment ${i}`).toBeGreaterThan(-1e-9);
      }
    }
  });

  it('keeps crumpled random chains simple at every offset (200 seeded outlines)', () => {
    let folded = 0,
      tried = 0;
    for (let seed = 1; tried < 200; seed++) {
      const rnd = lcg(seed);
      const r = 8 + rnd() * 6,
        n = Math.round((2 * Math.PI * r) / (2 * LINK_RADIUS));
      const chain = new Float64Array(n * 2);
      let wobble = 0;
      for (let i = 0; i < n; i++) {
        wobble = wobble * 0.5 + (rnd() - 0.5) * 3.2;
        const a = (i / n) * Math.PI * 2,
          rr = r + wobble;
        chain[i * 2] = Math.cos(a) * rr;
        chain[i * 2 + 1] = Math.sin(a) * rr;
      }
      if (selfCrossings(chain, n) > 0) continue; // the physics never crosses its own chain
      tried++;
      const { curve, nrm, m } = smoothed(chain);
      if (selfCrossings(rawOffset(curve, nrm, m, OFFSETS[0]! * LINK_RADIUS), m) > 0) folded++;
      for (const k of OFFSETS) {
        const out = new Float64Array(m * 2);
        offsetClosed(curve, nrm, m, k * LINK_RADIUS, out);
        expect(selfCrossings(out, m), `seed ${seed}, offset ${k}`).toBe(0);
      }
    }
    expect(folded, 'outlines whose raw band edge folds').toBeGreaterThan(50);
  });

  it('leaves a smooth convex outline exactly offset', () => {
    const chain = dentedChain(10, 0, 0, () => 0);
    const { curve, nrm, m } = smoothed(chain);
    const out = new Float64Array(m * 2);
    offsetClosed(curve, nrm, m, 2, out);
    expect(Array.from(out)).toEqual(Array.from(rawOffset(curve, nrm, m, 2)));
  });
});

/** The signed area of the closed polygon `p` (positive counter-clockwise). */
function area(p: Float64Array, m = p.length / 2): number {
  let a = 0;
  for (let i = 0, j = m - 1; i < m; j = i++) a += p[j * 2]! * p[i * 2 + 1]! - p[i * 2]! * p[j * 2 + 1]!;
  return a / 2;
}

/** Teeth one link wide: neighbouring points of the chain that both turn more than 20°, opposite
 * ways (the crenellated rear's slot walls). */
function narrowTeeth(p: Float64Array): number {
  const n = p.length / 2,
    turn: number[] = [];
  for (let i = 0; i < n; i++) {
    const a = ((i - 1 + n) % n) * 2,
      b = i * 2,
      c = ((i + 1) % n) * 2;
    const ux = p[b]! - p[a]!,
      uy = p[b + 1]! - p[a + 1]!,
      vx = p[c]! - p[b]!,
      vy = p[c + 1]! - p[b + 1]!;
    turn.push((Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy) * 180) / Math.PI);
  }
  let teeth = 0;
  for (let i = 0; i < n; i++) {
    const t0 = turn[i]!,
      t1 = turn[(i + 1) % n]!;
    if (Math.abs(t0) > 20 && Math.abs(t1) > 20 && t0 * t1 < 0) teeth++;
  }
  return teeth;
}

function lowPassed(chain: Float64Array): Float64Array {
  const n = chain.length / 2,
    out = new Float64Array(chain);
  lowPassClosed(out, n, LOW_PASS_PASSES, new Float64Array(n * 2));
  return out;
}

/** The membrane line the layer draws (one link radius out) from a chain. */
function membraneLine(chain: Float64Array): Float64Array {
  const { curve, nrm, m } = smoothed(chain);
  const out = new Float64Array(m * 2);
  offsetClosed(curve, nrm, m, LINK_RADIUS, out);
  return out;
}

describe('lowPassClosed', () => {
  it('draws the captured crenellated rear without teeth one link wide, the area kept within 1 %', () => {
    const drawn = lowPassed(TRAILING_FOLD);
    expect(narrowTeeth(TRAILING_FOLD), 'teeth in the physics chain').toBeGreaterThanOrEqual(4);
    expect(narrowTeeth(drawn), 'teeth drawn').toBe(0);
    const n = TRAILING_FOLD.length / 2;
    expect(sharpestTurn(TRAILING_FOLD, n)).toBeGreaterThan(70);
    expect(sharpestTurn(drawn, n)).toBeLessThan(40);
    expect(Math.abs(area(drawn) / area(TRAILING_FOLD) - 1), 'chain area change').toBeLessThan(0.001);
    const line = membraneLine(drawn),
      rawLine = membraneLine(TRAILING_FOLD);
    expect(Math.abs(area(line) / area(rawLine) - 1), 'membrane line area change').toBeLessThan(0.01);
    const { curve, nrm, m } = smoothed(drawn);
    for (const k of OFFSETS) {
      const out = new Float64Array(m * 2);
      offsetClosed(curve, nrm, m, k * LINK_RADIUS, out);
      expect(selfCrossings(out, m), `offset ${k}`).toBe(0);
    }
  });

  it('keeps a round cell where it is and a broad lobe nearly as tall', () => {
    const round = dentedChain(12, 0, 0, () => 0);
    const kept = lowPassed(round);
    for (let i = 0; i < kept.length; i++) expect(Math.abs(kept[i]! - round[i]!), `coordinate ${i}`).toBeLessThan(0.01 * LINK_RADIUS);
    // A pseudopod 4 tall over 1.6 rad of a cell of radius 11 (about 11 links wide at its base).
    const lobe = dentedChain(11, 1, 2.6, (t) => -4 * Math.sin(Math.PI * t));
    const tip = (p: Float64Array) => Math.max(...Array.from({ length: p.length / 2 }, (_, i) => Math.hypot(p[i * 2]!, p[i * 2 + 1]!)));
    expect(tip(lowPassed(lobe)) - 11, 'drawn lobe height').toBeGreaterThan(0.8 * 4);
    expect(Math.abs(area(lowPassed(lobe)) / area(lobe) - 1)).toBeLessThan(0.001);
  });
});

describe('selfCrossings', () => {
  it('counts the crossing of a bow tie and none in a square', () => {
    expect(selfCrossings([0, 0, 1, 0, 1, 1, 0, 1], 4)).toBe(0);
    expect(selfCrossings([0, 0, 1, 1, 1, 0, 0, 1], 4)).toBe(1);
  });
});

describe('roundCorners', () => {
  /** A red cell's drawn outline: 40 points on a circle, the satellites squeezed so one juts out
   * as a pointed corner (as seen where a cell is pressed between the amoeba and another). */
  function squeezed(): Float64Array {
    const m = 40,
      p = new Float64Array(m * 2);
    for (let i = 0; i < m; i++) {
      const a = (i / m) * Math.PI * 2,
        r = i === 30 ? 6.2 : i === 29 || i === 31 ? 4.6 : 5;
      p[i * 2] = Math.cos(a) * r;
      p[i * 2 + 1] = Math.sin(a) * r;
    }
    return p;
  }

  it('rounds a pointed corner of a squeezed red cell', () => {
    const p = squeezed();
    expect(sharpestTurn(p, 40), 'the corner before').toBeGreaterThan(50);
    roundCorners(p, 40, 20, 3, new Float64Array(80));
    expect(sharpestTurn(p, 40)).toBeLessThan(32);
    expect(selfCrossings(p, 40)).toBe(0);
  });

  it('leaves a round outline exactly as it is', () => {
    const m = 40,
      p = new Float64Array(m * 2);
    for (let i = 0; i < m; i++) {
      p[i * 2] = Math.cos((i / m) * Math.PI * 2) * 5;
      p[i * 2 + 1] = Math.sin((i / m) * Math.PI * 2) * 5;
    }
    const before = Array.from(p);
    roundCorners(p, m, 20, 3, new Float64Array(m * 2));
    expect(Array.from(p)).toEqual(before);
  });
});
