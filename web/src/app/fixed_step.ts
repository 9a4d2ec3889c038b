// Fixed-step accumulator: real time in, whole physics steps out. The core always advances by its
// own fixed time step (state header word 6: the scene's step divided by the quality level's
// substeps); rendering shows the latest state.
//
// The per-frame cap is in seconds of simulated time, not in steps: a level with two substeps has
// half the time step and so gets twice the steps per frame, and both simulate the same time.

/** At most this much simulated time per rendered frame (5 steps of the scenes' 1/60 s); a slow
 * machine runs the world slower than real time, and a stalled tab drops its backlog instead of
 * spiralling. */
export const MAX_SIM_SECONDS_PER_FRAME = 5 / 60;

export class FixedStepClock {
  private accumulator = 0;

  constructor(
    public timeStep: number,
    readonly maxSeconds = MAX_SIM_SECONDS_PER_FRAME,
  ) {}

  /** The most steps one frame may run at the current time step. */
  get maxSteps(): number {
    return this.timeStep > 0 ? Math.max(1, Math.round(this.maxSeconds / this.timeStep)) : 0;
  }

  /** Adds `elapsed` seconds and returns how many steps to run now (at most `limit`, e.g. the
   * steps left in a game round). */
  advance(elapsed: number, limit = Infinity): number {
    if (!(this.timeStep > 0)) return 0;
    if (Number.isFinite(elapsed) && elapsed > 0) this.accumulator += elapsed;
    let steps = Math.floor(this.accumulator / this.timeStep);
    this.accumulator -= steps * this.timeStep;
    const cap = this.maxSteps;
    if (steps > cap) {
      steps = cap;
      this.accumulator = 0; // drop the rest
    }
    if (steps > limit) {
      steps = Math.max(0, Math.floor(limit));
      this.accumulator = 0;
    }
    return steps;
  }

  /** Forgets accumulated time (after a pause, so the world does not jump ahead). */
  reset(): void {
    this.accumulator = 0;
  }
}
