// Draws the swallow cue (swallow_rules.ts) from the state buffer's events of the player's cells:
// one small batch over the focal plane, blended normally rather than multiplied, so the ring's
// bright line can lighten what lies under it. In the other imaging modes it goes into the OPL
// render target with the rest of the focal plane, so the pass images it as it does any object.
// Hidden (no draw call) while no cue lives; nothing at all with the juice effects off.
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag } from '../core/state_layout';
import type { Atlas } from './atlas';
import { VESICLE_RING } from './atlas_layout';
import { white } from './colour';
import { ParticleBatch } from './particle_batch';
import { swallowCueFor, SwallowCues, swallowShape } from './swallow_rules';

/** A cue the last frame drew (window.phago.snapshot().swallowCues). */
export interface SwallowCueReport {
  x: number;
  y: number;
  /** The ring's radius, world units. */
  radius: number;
  alpha: number;
}

export class SwallowLayer {
  private readonly batch: ParticleBatch;
  private readonly list = new SwallowCues();
  private lastFrame = -1;
  private readonly ids = new Set<number>();
  /** The cues the last frame drew. */
  readonly drawn: SwallowCueReport[] = [];

  constructor(private readonly atlas: Atlas) {
    this.batch = new ParticleBatch(atlas.texture);
    this.batch.view.blendMode = 'normal';
    this.batch.view.visible = false;
  }

  get view() {
    return this.batch.view;
  }

  /** Takes one step's swallows (the loop calls it after every step: a state keeps only its own
   * step's events); with `on` false (effects off or reduced motion) none start. */
  collect(s: StateBuffer, on: boolean): void {
    if (!on || s.frame === this.lastFrame || s.eventCount === 0) return;
    this.lastFrame = s.frame;
    this.ids.clear();
    for (let a = 0; a < s.amoebaCount; a++) if (s.amoebaFlags(a) & AmoebaFlag.Player) this.ids.add(s.amoebaId(a));
    for (let i = 0; i < s.eventCount; i++) {
      if (!this.ids.has(s.eventCell(i))) continue;
      const cue = swallowCueFor(s.eventType(i), s.eventKind(i), s.eventSize(i), s.eventX(i), s.eventY(i), s.time);
      if (cue) this.list.add(cue);
    }
  }

  /** Draws the live cues at simulated `time`; with `on` false it drops them and draws nothing. */
  update(time: number, on: boolean): void {
    this.list.prune(time);
    if (!on) this.list.clear();
    const batch = this.batch,
      tex = this.atlas.frames.vesicle,
      half = tex.frame.width / 2;
    this.drawn.length = 0;
    batch.begin();
    for (const c of this.list.cues) {
      const shape = swallowShape(c, time);
      if (!shape || shape.alpha <= 0.004) continue;
      const p = batch.next(tex);
      p.x = c.x;
      p.y = c.y;
      p.scaleX = p.scaleY = shape.radius / (VESICLE_RING * half);
      p.color = white(shape.alpha);
      this.drawn.push({ x: c.x, y: c.y, radius: shape.radius, alpha: shape.alpha });
    }
    batch.end();
    batch.view.visible = batch.count > 0;
  }
}
