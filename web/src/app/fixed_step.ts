// Fixed-step accumulator: real time in, whole physics steps out. The core always advances by its
// own fixed time step (state header word 6); rendering shows the latest state.

/** At most this many steps per frame; a stalled tab drops the backlog instead of spiralling. */
export const MAX_STEPS_PER_FRAME = 5;

export class FixedStepClock {
  private accumulator = 0;

  constructor(public timeStep: number, readonly maxSteps = MAX_STEPS_PER_FRAME) {}

  /** Adds `elapsed` seconds and returns how many steps to run now. */
  advance(elapsed: number): number {
    if (!(this.timeStep > 0)) return 0;
    if (Number.isFinite(elapsed) && elapsed > 0) this.accumulator += elapsed;
    let steps = Math.floor(this.accumulator / this.timeStep);
    this.accumulator -= steps * this.timeStep;
    if (steps > this.maxSteps) {
      steps = this.maxSteps;
      this.accumulator = 0; // drop the rest
    }
    return steps;
  }
}
