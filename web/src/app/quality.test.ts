// Quality levels: the document, the choice between URL, setting and default, and `auto`.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { AUTO, AutoQuality, levelJson, levelNames, parseQualityDoc, resolveQualityChoice } from './quality';

const doc = parseQualityDoc(readFileSync(new URL('../../../public/quality.json', import.meta.url), 'utf8'));

describe('quality.json', () => {
  it('lists low, medium, high and ultra, cheapest first, with a default', () => {
    expect(levelNames(doc)).toEqual(['low', 'medium', 'high', 'ultra']);
    expect(levelNames(doc)).toContain(doc.default);
    expect(JSON.parse(levelJson(doc.levels[0]!)).name).toBe('low');
  });

  it('refuses documents that are not quality levels', () => {
    expect(() => parseQualityDoc('{')).toThrow(/JSON/);
    expect(() => parseQualityDoc('{"format":"phago-quality","levels":[]}')).toThrow();
    expect(() => parseQualityDoc('{"format":"phago-quality","levels":[{"name":"auto"}]}')).toThrow(/auto/);
  });
});

describe('choosing a level', () => {
  it('prefers ?quality=, then the remembered setting, then the default', () => {
    expect(resolveQualityChoice('low', 'ultra', doc)).toEqual({ choice: 'low', notice: null });
    expect(resolveQualityChoice('auto', null, doc).choice).toBe(AUTO);
    expect(resolveQualityChoice(null, 'ultra', doc)).toEqual({ choice: 'ultra', notice: null });
    expect(resolveQualityChoice(null, null, doc).choice).toBe(doc.default);
    expect(resolveQualityChoice(null, 'bogus', doc).choice).toBe(doc.default);
  });

  it('falls back with a notice naming a bad ?quality= and the valid names', () => {
    const c = resolveQualityChoice('extreme', null, doc);
    expect(c.choice).toBe(doc.default);
    expect(c.notice).toMatch(/extreme/);
    expect(c.notice).toMatch(/low, medium, high, ultra, auto/);
  });
});

/** Feeds `frames` frames of 1/60 s simulated per 1/60 s of wall time at a physics cost of `ms`
 * per frame; returns the level after each frame. */
function run(a: AutoQuality, frames: number, ms: (level: number) => number): number[] {
  const out: number[] = [];
  for (let i = 0; i < frames; i++) {
    a.sample(ms(a.index), 1000 / 60, 1000 / 60);
    out.push(a.index);
  }
  return out;
}

describe('auto quality', () => {
  it('steps down under an artificial load until the physics fits half the frame', () => {
    // Cost per frame doubles per level: 4, 8, 16, 32 ms for a 16.7 ms frame; budget 8.3 ms.
    const a = new AutoQuality(4, 3);
    run(a, 60 * 30, (l) => 4 * 2 ** l);
    expect(a.index).toBe(1);
    expect(a.changes.map((c) => c.to)).toEqual([2, 1]);
  });

  it('never oscillates: a level left by stepping down is never entered again', () => {
    // Load right at the edge, alternating windows above and below the budget, for ten minutes.
    const a = new AutoQuality(4, 2);
    let t = 0;
    run(a, 60 * 600, (l) => {
      t++;
      const base = [1, 2.5, 6, 14][l]!;
      return base * (Math.floor(t / 150) % 2 ? 1.6 : 0.7);
    });
    const seen = new Set<number>();
    for (const c of a.changes) {
      if (c.to < c.from) seen.add(c.from);
      else expect(seen.has(c.to), `re-entered level ${c.to}`).toBe(false);
    }
    expect(a.changes.length).toBeLessThanOrEqual(2 * 3);
  });

  it('steps up early when the load is far below the budget, then only after a long stable period', () => {
    const a = new AutoQuality(4, 1);
    // 0.5 ms of physics per 16.7 ms: far below the budget at every level.
    const levels = run(a, 60 * 60, () => 0.5);
    expect(a.index).toBe(3);
    // The first step up comes within the probe (a few seconds), a later one waits ≥ 20 s.
    const first = a.changes[0]!,
      second = a.changes[1]!;
    expect(first.atMs).toBeLessThan(8000);
    expect(second.atMs - first.atMs).toBeGreaterThanOrEqual(2000);
    expect(levels[levels.length - 1]).toBe(3);
  });

  it('does not step up after a sudden load moves it down (hysteresis)', () => {
    const a = new AutoQuality(4, 2);
    let t = 0;
    run(a, 60 * 120, (l) => {
      t++;
      return t < 60 * 10 ? [1, 2, 12, 30][l]! : [0.2, 0.4, 1, 3][l]!;
    });
    expect(a.index).toBeLessThan(2);
    expect(a.banned.has(2)).toBe(true);
  });

  it('learns nothing from frames that did not step (paused)', () => {
    const a = new AutoQuality(4, 3);
    for (let i = 0; i < 60 * 30; i++) expect(a.sample(50, 0, 16)).toBeNull();
    expect(a.index).toBe(3);
  });
});
