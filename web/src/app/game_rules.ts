// The rules of a game round (thesis 3.3.2, Appendix B.2), as one small pure module: scoring,
// the clock and the record of what was eaten. docs/game.md documents the same table; the tests in
// game_rules.test.ts pin it.
//
// Score comes only from consuming (the core's "consumed" event, state buffer event type 4): an
// object that is merely absorbed scores nothing. Agar gives a few points; a rigid cell more,
// growing with its size (its full-size area, the event's `size`).

/** Event kinds of the state buffer (docs/state-buffer.md, events `kind`). */
export const KIND_AGAR = 1;
export const KIND_RIGID_CELL = 2;

export const SCORING = {
  /** Points for one consumed agar pellet, whatever its size. */
  agarPoints: 10,
  /** Points for a consumed rigid cell: this base … */
  rigidBasePoints: 20,
  /** … plus this many per square world unit of its full-size area … */
  rigidPointsPerArea: 0.2,
  /** … rounded to a whole multiple of this … */
  rigidRounding: 1,
  /** … and never less than this. */
  rigidMinPoints: 20,
} as const;

/** Points for consuming one object of `kind` with full-size area `size`; 0 for anything else.
 * The table is balanced on measured times (docs/game.md, "Balance"): a pellet takes about 3 s to
 * reach, swallow and digest, a paramecium about 5 s, so going for either scores about the same
 * per second; a bigger paramecium is worth more, but not so much that only paramecia count. */
export function pointsFor(kind: number, size: number): number {
  if (kind === KIND_AGAR) return SCORING.agarPoints;
  if (kind === KIND_RIGID_CELL) {
    const area = Number.isFinite(size) && size > 0 ? size : 0;
    const raw = SCORING.rigidBasePoints + area * SCORING.rigidPointsPerArea;
    return Math.max(SCORING.rigidMinPoints, Math.round(raw / SCORING.rigidRounding) * SCORING.rigidRounding);
  }
  return 0;
}

/** Area of a rigid cell of end-to-end `length` and width `length × aspect` (its initial ellipse,
 * thesis 3.3.1); scenes default to aspect 0.42. */
export function rigidCellArea(length: number, aspect = 0.42): number {
  return (Math.PI / 4) * length * length * aspect;
}

export interface EatenTally {
  count: number;
  points: number;
}

export interface RoundSummary {
  score: number;
  timeLimit: number;
  agar: EatenTally;
  rigidCells: EatenTally & { areas: number[] };
  /** Absorbed but not digested when the clock ran out: it scores nothing (docs/game.md). */
  leftInside: { agar: number; rigidCells: number };
}

/** One round: a time limit in simulated seconds, the score and what was eaten. The clock is the
 * world's simulated time since the round's world was created, so it stands still whenever the
 * physics does (paused, hidden tab) and a slow machine gets the same amount of play. */
export class GameRound {
  score = 0;
  readonly agar: EatenTally = { count: 0, points: 0 };
  readonly rigidCells: EatenTally & { areas: number[] } = { count: 0, points: 0, areas: [] };
  readonly leftInside = { agar: 0, rigidCells: 0 };

  constructor(readonly timeLimit: number) {
    if (!(timeLimit > 0)) throw new RangeError(`a round needs a positive time limit, not ${timeLimit}`);
  }

  timeLeft(simTime: number): number {
    return Math.max(0, this.timeLimit - Math.max(0, simTime));
  }

  isOver(simTime: number): boolean {
    return this.timeLeft(simTime) <= 1e-6;
  }

  /** Whole steps of `timeStep` still to run before the clock reaches zero. */
  stepsLeft(simTime: number, timeStep: number): number {
    if (!(timeStep > 0)) return 0;
    return Math.max(0, Math.ceil(this.timeLeft(simTime) / timeStep - 1e-4));
  }

  /** Records one consumed object and returns the points it gave. */
  consume(kind: number, size: number): number {
    const points = pointsFor(kind, size);
    if (kind === KIND_AGAR) {
      this.agar.count++;
      this.agar.points += points;
    } else if (kind === KIND_RIGID_CELL) {
      this.rigidCells.count++;
      this.rigidCells.points += points;
      this.rigidCells.areas.push(size);
    }
    this.score += points;
    return points;
  }

  /** Records what was still inside, undigested, when the clock ran out. */
  finish(agarInside: number, rigidInside: number): void {
    this.leftInside.agar = agarInside;
    this.leftInside.rigidCells = rigidInside;
  }

  summary(): RoundSummary {
    return {
      score: this.score,
      timeLimit: this.timeLimit,
      agar: { ...this.agar },
      rigidCells: { ...this.rigidCells, areas: [...this.rigidCells.areas] },
      leftInside: { ...this.leftInside },
    };
  }
}

/** An area as every screen writes it: whole square world units, "41 units²". */
export function formatArea(area: number): string {
  return `${Math.round(Number.isFinite(area) ? area : 0)} units²`;
}

/** Time left as the HUD shows it: "1:30", "0:42", and tenths in the last ten seconds ("9.4"). */
export function formatTimeLeft(seconds: number): string {
  const s = Math.max(0, Number.isFinite(seconds) ? seconds : 0);
  if (s < 10) return (Math.floor(s * 10) / 10).toFixed(1);
  const whole = Math.ceil(s - 1e-9);
  return `${Math.floor(whole / 60)}:${String(whole % 60).padStart(2, '0')}`;
}
