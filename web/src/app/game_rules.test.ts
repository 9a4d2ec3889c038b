// The rules of a round: the scoring table of docs/game.md, the clock, the record of what was eaten.
import { describe, expect, it } from 'vitest';
import { formatArea, formatTimeLeft, GameRound, KIND_AGAR, KIND_RIGID_CELL, pointsFor, rigidCellArea, SCORING } from './game_rules';

describe('scoring (docs/game.md)', () => {
  it('gives a few points for agar, whatever its size', () => {
    expect(pointsFor(KIND_AGAR, 0.6)).toBe(5);
    expect(pointsFor(KIND_AGAR, 1.8)).toBe(5);
    expect(SCORING.agarPoints).toBe(5);
  });

  it('gives rigid cells many more, scaled by their size: 2 per unit of area, to a multiple of 5, at least 25', () => {
    // The table in docs/game.md (length → area → points, aspect 0.42).
    const table: [number, number][] = [
      [7, 30],
      [8, 40],
      [10, 65],
      [12, 95],
      [14, 130],
      [16, 170],
      [18, 215],
    ];
    for (const [length, points] of table) expect(pointsFor(KIND_RIGID_CELL, rigidCellArea(length)), `length ${length}`).toBe(points);
    expect(pointsFor(KIND_RIGID_CELL, 1)).toBe(25);
    expect(pointsFor(KIND_RIGID_CELL, NaN)).toBe(25);
    // The smallest paramecium is worth several agar pellets.
    expect(pointsFor(KIND_RIGID_CELL, rigidCellArea(7))).toBeGreaterThan(5 * pointsFor(KIND_AGAR, 1));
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
    expect(r.consume(KIND_AGAR, 1)).toBe(5);
    r.consume(KIND_AGAR, 1.2);
    expect(r.consume(KIND_RIGID_CELL, rigidCellArea(10))).toBe(65);
    r.consume(3, 1);
    expect(r.score).toBe(75);
    const s = r.summary();
    expect(s.agar).toEqual({ count: 2, points: 10 });
    expect(s.rigidCells.count).toBe(1);
    expect(s.rigidCells.points).toBe(65);
    expect(s.rigidCells.areas[0]).toBeCloseTo(rigidCellArea(10), 9);
  });

  it('records what was left inside, undigested, at the end: it scores nothing', () => {
    const r = new GameRound(90);
    r.consume(KIND_AGAR, 1);
    expect(r.summary().leftInside).toEqual({ agar: 0, rigidCells: 0 });
    r.finish(1, 1);
    const s = r.summary();
    expect(s.leftInside).toEqual({ agar: 1, rigidCells: 1 });
    expect(s.score).toBe(5);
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
