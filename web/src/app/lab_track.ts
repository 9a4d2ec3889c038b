// A tracked object's path (the lab's Track tool, docs/lab.md): one sample per drawn frame that
// stepped, in world units and simulated seconds as the state buffer gives them; the lab converts
// to micrometres and to the organisms' time only when it shows or exports them.

export interface TrackSample {
  /** Simulated seconds (state header `time`). */
  t: number;
  x: number;
  y: number;
}

/** At most this many samples are kept (about 28 minutes of simulated time at 60 frames a second);
 * the oldest go first. */
export const MAX_TRACK_SAMPLES = 100_000;

export class Track {
  readonly samples: TrackSample[] = [];

  constructor(
    /** The object's id (stable for its life). */
    readonly id: number,
    readonly name: string,
  ) {}

  /** Adds a sample unless one of the same simulated time is already the last. */
  add(t: number, x: number, y: number): void {
    const last = this.samples[this.samples.length - 1];
    if (last && last.t === t) return;
    this.samples.push({ t, x, y });
    if (this.samples.length > MAX_TRACK_SAMPLES) this.samples.splice(0, this.samples.length - MAX_TRACK_SAMPLES);
  }
}

/** Speed in micrometres per minute of the organisms' time over the samples since simulated time
 * `since`. The path is read every `spacing` simulated seconds, so the wobble of a centroid from
 * frame to frame does not add length. null with fewer than two readings. */
export function pathSpeed(samples: readonly TrackSample[], micrometresPerUnit: number, timeFactor: number, since = -Infinity, spacing = 0.5): number | null {
  let first: TrackSample | null = null,
    prev: TrackSample | null = null,
    length = 0;
  for (const s of samples) {
    if (s.t < since) continue;
    if (!first) {
      first = prev = s;
      continue;
    }
    if (s.t - prev!.t < spacing) continue;
    length += Math.hypot(s.x - prev!.x, s.y - prev!.y);
    prev = s;
  }
  if (!first || !prev || prev === first) return null;
  const seconds = (prev.t - first.t) * timeFactor;
  return ((length * micrometresPerUnit) / seconds) * 60;
}

/** The track as CSV: a header, then one row per sample, time in seconds of the organisms' time
 * since the first sample (simulated seconds × the time factor), x and y in micrometres (y up, as
 * in the world). */
export function trackCsv(samples: readonly TrackSample[], micrometresPerUnit: number, timeFactor: number): string {
  const t0 = samples[0]?.t ?? 0;
  const rows = ['time_s,x_um,y_um'];
  for (const s of samples) rows.push(`${fmt((s.t - t0) * timeFactor)},${fmt(s.x * micrometresPerUnit)},${fmt(s.y * micrometresPerUnit)}`);
  return rows.join('\n') + '\n';
}

/** Four decimals at most (0.1 nm, far below what the lab shows), never an exponent. */
function fmt(v: number): string {
  return String(Number(v.toFixed(4)));
}
