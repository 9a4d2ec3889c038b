// Short visual cues of absorption, from the state buffer's events (docs/state-buffer.md):
// when absorption starts (event 2) a faint ripple ring spreads from where it happens, like the
// disturbance of the membrane; when an object is consumed (event 4) a soft, cloudy puff dissolves
// where it was. Both are multiplied on like everything in the focal plane, low in contrast, and
// timed in simulated seconds (they freeze with the simulation). Rules in cue_rules.ts.
import type { StateBuffer } from '../core/state_buffer';
import type { Atlas } from './atlas';
import { rgba } from './colour';
import { cueForEvent, cueShape, CueList } from './cue_rules';
import type { ParticleBatch } from './particle_batch';
import { EventType } from '../core/state_layout';

const RIPPLE_TINT = rgba(0.5, 0.54, 0.6, 1);
const PUFF_TINT = rgba(0.7, 0.68, 0.64, 1);

export class CueLayer {
  readonly list = new CueList();
  private lastFrame = -1;

  constructor(private readonly atlas: Atlas) {}

  /** Takes the new events of this state (once per physics step call) and prunes old cues. */
  collect(s: StateBuffer, time: number): void {
    this.list.prune(time);
    if (s.frame === this.lastFrame) return;
    this.lastFrame = s.frame;
    for (let i = 0; i < s.eventCount; i++) {
      const type = s.eventType(i);
      if (type !== EventType.AbsorptionStarted && type !== EventType.Consumed) continue;
      const cue = cueForEvent(type, s.eventKind(i), s.eventSize(i), s.eventX(i), s.eventY(i), time);
      if (cue) this.list.add(cue);
    }
  }

  write(batch: ParticleBatch, time: number, reducedMotion: boolean): void {
    const ring = this.atlas.frames.ring,
      puff = this.atlas.frames.puff;
    for (const c of this.list.cues) {
      const shape = cueShape(c, (time - c.start) / c.duration, reducedMotion);
      if (shape.alpha <= 0.004) continue;
      const tex = c.kind === 'ripple' ? ring : puff;
      const p = batch.next(tex);
      p.x = c.x;
      p.y = c.y;
      // The ring texture's ring sits at 0.8 of its half width.
      const half = tex.frame.width / 2;
      p.scaleX = p.scaleY = (c.kind === 'ripple' ? shape.radius / 0.8 : shape.radius) / half;
      p.color = ((c.kind === 'ripple' ? RIPPLE_TINT : PUFF_TINT) & 0xffffff) | (Math.round(shape.alpha * 255) << 24);
      p.color >>>= 0;
    }
  }
}
