// The rules of the absorption cues (cues.ts draws them): which events make one, how each spreads
// and fades, and how long it lives. Pure, tested in cues.test.ts.
import { EventType, ObjectKind } from '../core/state_layout';

type CueKind = 'ripple' | 'puff';

export interface Cue {
  kind: CueKind;
  x: number;
  y: number;
  /** Radius of the object it concerns, world units (from the event's full-size area). */
  radius: number;
  start: number;
  duration: number;
}

/** Lifetimes, seconds of simulated time. */
export const RIPPLE_SECONDS = 0.9;
export const PUFF_SECONDS = 1.8;
/** At most this many cues live at once (a burst of events must not flood the batch). */
export const MAX_CUES = 64;

/** The cue an event asks for, or null: absorption started → ripple, consumed → puff. */
export function cueForEvent(type: number, kind: number, size: number, x: number, y: number, time: number): Cue | null {
  if (kind === ObjectKind.Particle) return null;
  const area = size > 0 ? size : kind === ObjectKind.RigidCell ? 20 : 1;
  const radius = Math.sqrt(area / Math.PI);
  if (type === EventType.AbsorptionStarted) return { kind: 'ripple', x, y, radius, start: time, duration: RIPPLE_SECONDS };
  if (type === EventType.Consumed) return { kind: 'puff', x, y, radius, start: time, duration: PUFF_SECONDS };
  return null;
}

/** How a cue looks at `progress` (0 … 1): its radius in world units and its opacity. With reduced
 * motion it does not spread, it only fades. */
export function cueShape(cue: Cue, progress: number, reducedMotion: boolean): { radius: number; alpha: number } {
  const p = Math.min(1, Math.max(0, progress));
  const grow = reducedMotion ? 0.5 : 1 - (1 - p) * (1 - p); // ease out
  if (cue.kind === 'ripple') {
    const r0 = cue.radius + 0.3,
      r1 = cue.radius * 1.6 + 1.6;
    const alpha = 0.5 * (1 - p) * Math.min(1, p * 8 + 0.2);
    return { radius: r0 + (r1 - r0) * grow, alpha };
  }
  const r0 = cue.radius * 0.5 + 0.3,
    r1 = cue.radius * 1.5 + 0.8;
  const alpha = 0.6 * (1 - p) ** 1.2 * Math.min(1, p * 6 + 0.3);
  return { radius: r0 + (r1 - r0) * grow, alpha };
}

export class CueList {
  readonly cues: Cue[] = [];

  add(cue: Cue): void {
    if (this.cues.length >= MAX_CUES) this.cues.shift();
    this.cues.push(cue);
  }

  /** Drops finished cues, and all of them when time went backwards (a new world). */
  prune(time: number): void {
    let w = 0;
    for (const c of this.cues) {
      if (time >= c.start && time < c.start + c.duration) this.cues[w++] = c;
    }
    this.cues.length = w;
  }
}
