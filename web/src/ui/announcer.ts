// Polite score announcements for screen readers: the HUD's score itself stays silent (it changes
// too often), and a live region says "Score 45" at most once every few seconds, always the latest
// value, never a backlog. Pure (the caller passes the time), tested in announcer.test.ts.

/** The least time between two announcements, seconds. */
export const ANNOUNCE_SECONDS = 4;

export class ScoreAnnouncer {
  private lastAt = -Infinity;
  private announced = 0;

  /** A fresh round: the score starts at 0 and 0 is not announced. */
  reset(): void {
    this.lastAt = -Infinity;
    this.announced = 0;
  }

  /** What to announce for `score` at `now` (seconds), or null: a changed score, once the last
   * announcement is ANNOUNCE_SECONDS old. */
  next(score: number, now: number): string | null {
    if (score === this.announced || now - this.lastAt < ANNOUNCE_SECONDS) return null;
    this.announced = score;
    this.lastAt = now;
    return `Score ${score}`;
  }
}
