// The rules of a round: the scoring table of docs/game.md, the clock, the record of what was eaten.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { formatArea, formatTimeLeft, GameRound, KIND_AGAR, KIND_RIGID_CELL, pointsFor, rigidCellArea, SCORING } from './game_rules';

describe('scoring (docs/game.md)', () => {
  it('gives 10 points for agar, whatever its size', () => {
    expect(pointsFor(KIND_AGAR, 0.6)).toBe(10);
    expect(pointsFor(KIND_AGAR, 1.8)).toBe(10);
    expect(SCORING.agarPoints).toBe(10);
  });

  it('gives rigid cells 20 plus 0.2 per unit of area, rounded, at least 20', () => {
    // The table in docs/game.md (length → points, aspect 0.42).
    const table: [number, number][] = [
      [7, 23],
      [8, 24],
      [10, 27],
      [12, 30],
      [14, 33],
      [15, 35],
      [16, 37],
      [18, 41],
    ];
    for (const [length, points] of table) expect(pointsFor(KIND_RIGID_CELL, rigidCellArea(length)), `length ${length}`).toBe(points);
    expect(pointsFor(KIND_RIGID_CELL, 1)).toBe(20);
    expect(pointsFor(KIND_RIGID_CELL, NaN)).toBe(20);
  });

  it('keeps the measured balance: whichever food a bot goes for first, it scores about as much per second', () => {
    // docs/game.md, "Balance": what the seeded bot (scripts/bench/balance.mjs, dishes 1000 and
    // 1001, 60 s each, the game dish at 8 units/s, agarYield 8) ate per round going for agar, for
    // the smallest or for the largest paramecium it could swallow.
    const measured = {
      agar: { agar: 17, rigidAreas: [21.6, 19, 42.9] },
      small: { agar: 8, rigidAreas: [21.6, 55.3, 18.6, 89.3, 23.7, 19, 20, 22.8, 27.4] },
      large: { agar: 8, rigidAreas: [58.5, 54.4, 99, 89.3, 55.3, 61.9, 94.8, 86.1, 51.9, 22.8] },
    };
    const dishes = 2;
    const score = (m: { agar: number; rigidAreas: number[] }) =>
      m.agar * pointsFor(KIND_AGAR, 1) + m.rigidAreas.reduce((sum, a) => sum + pointsFor(KIND_RIGID_CELL, a), 0) / dishes;
    const scores = Object.values(measured).map(score);
    expect(Math.max(...scores) / Math.min(...scores)).toBeLessThan(1.3);
    // Bigger prey is worth more, but not everything: the largest paramecium is worth less than
    // twice the smallest, and any paramecium more than two pellets.
    expect(pointsFor(KIND_RIGID_CELL, rigidCellArea(18))).toBeGreaterThan(pointsFor(KIND_RIGID_CELL, rigidCellArea(7)));
    expect(pointsFor(KIND_RIGID_CELL, rigidCellArea(18))).toBeLessThan(2 * pointsFor(KIND_RIGID_CELL, rigidCellArea(7)));
    expect(pointsFor(KIND_RIGID_CELL, rigidCellArea(7))).toBeGreaterThan(2 * pointsFor(KIND_AGAR, 1));
  });

  it('grows the cell about as much per point from a pellet as from the paramecia a new cell can swallow', () => {
    // docs/game.md, "Growth": a consumed object adds its area of cytoplasm (absorption.growth 1),
    // a pellet agarYield times its area. The game dish's pellets (radius 0.45–0.75, 0.6 on
    // average) must grow the cell per point within the range of paramecia 7–10 long; with a yield
    // of 1 a pellet grew it by 1.2 units², 0.5 % of its area, and the bots saw nothing.
    const game = JSON.parse(readFileSync(new URL('../../../public/scenes/game.json', import.meta.url), 'utf8'));
    const pellet = Math.PI * 0.6 * 0.6;
    expect(game.agar[0].radius).toEqual([0.45, 0.75]);
    const perPoint = (grown: number, points: number) => grown / points;
    const agar = perPoint((game.absorption.agarYield ?? 1) * pellet, pointsFor(KIND_AGAR, pellet));
    const small = perPoint(rigidCellArea(7), pointsFor(KIND_RIGID_CELL, rigidCellArea(7)));
    const larger = perPoint(rigidCellArea(10), pointsFor(KIND_RIGID_CELL, rigidCellArea(10)));
    expect(agar).toBeGreaterThan(small);
    expect(agar).toBeLessThan(larger);
  });

  it('gives nothing for anything else (particles, unknown kinds): absorbing alone never scores', () => {
    expect(pointsFor(3, 1)).toBe(0);
    expect(pointsFor(0, 100)).toBe(0);
  });
});

describe('a round', () => {
  it('counts down in simulated seconds and ends at zero', () => {
    const r = new GameRound(90);
    expect(r.timeLeft(0)).toBe(90);
    expect(r.timeLeft(30.5)).toBeCloseTo(59.5, 9);
    expect(r.isOver(89.99)).toBe(false);
    expect(r.isOver(90)).toBe(true);
    expect(r.timeLeft(120)).toBe(0);
  });

  it('never lets the world run past the limit: the steps left cover the time left', () => {
    const r = new GameRound(2);
    expect(r.stepsLeft(0, 1 / 60)).toBe(120);
    expect(r.stepsLeft(119 / 60, 1 / 60)).toBe(1);
    expect(r.stepsLeft(2, 1 / 60)).toBe(0);
    expect(r.stepsLeft(0, 1 / 120)).toBe(240);
  });

  it('adds up the score and what was eaten', () => {
    const r = new GameRound(90);
    expect(r.consume(KIND_AGAR, 1)).toBe(10);
    r.consume(KIND_AGAR, 1.2);
    expect(r.consume(KIND_RIGID_CELL, rigidCellArea(10))).toBe(27);
    r.consume(3, 1);
    expect(r.score).toBe(47);
    const s = r.summary();
    expect(s.agar).toEqual({ count: 2, points: 20 });
    expect(s.rigidCells.count).toBe(1);
    expect(s.rigidCells.points).toBe(27);
    expect(s.rigidCells.areas[0]).toBeCloseTo(rigidCellArea(10), 9);
  });

  it('records what was left inside, undigested, at the end: it scores nothing', () => {
    const r = new GameRound(90);
    r.consume(KIND_AGAR, 1);
    expect(r.summary().leftInside).toEqual({ agar: 0, rigidCells: 0 });
    r.finish(1, 1);
    const s = r.summary();
    expect(s.leftInside).toEqual({ agar: 1, rigidCells: 1 });
    expect(s.score).toBe(10);
  });

  it('writes an area one way everywhere: whole units²', () => {
    expect(formatArea(rigidCellArea(8))).toBe('21 units²');
    expect(formatArea(41.4)).toBe('41 units²');
    expect(formatArea(Number.NaN)).toBe('0 units²');
  });

  it('refuses a non-positive time limit', () => {
    expect(() => new GameRound(0)).toThrow();
  });
});

describe('the time-left display', () => {
  it('shows minutes and seconds, then tenths in the last ten seconds', () => {
    expect(formatTimeLeft(90)).toBe('1:30');
    expect(formatTimeLeft(89.2)).toBe('1:30');
    expect(formatTimeLeft(60)).toBe('1:00');
    expect(formatTimeLeft(10.01)).toBe('0:11');
    expect(formatTimeLeft(9.96)).toBe('9.9');
    expect(formatTimeLeft(0.04)).toBe('0.0');
    expect(formatTimeLeft(-3)).toBe('0.0');
  });
});
