// Agar pellets drawn as bacteria (cocci): tiny crisp dark dots, some as pairs, in the shared
// particle batch. Absorbed and consumed pellets keep drawing inside the cell at their (shrinking)
// radius.
import type { StateBuffer } from '../core/state_buffer';
import { AgarWord, Section, Stage } from '../core/state_layout';
import type { Atlas } from './atlas';
import type { ParticleBatch } from './particle_batch';
import { hash01 } from './rng';
import { COCCUS_DOT_FRACTION } from './atlas_layout';

/** Share of agar drawn as a diplococcus (a pair of dots). */
const PAIR_SHARE = 0.35;

export class AgarLayer {
  constructor(private readonly atlas: Atlas) {}

  update(s: StateBuffer, batch: ParticleBatch): void {
    const n = s.agarCount;
    const f = s.f32,
      u = s.u32;
    const single = this.atlas.frames.coccus,
      pair = this.atlas.frames.diplococcus;
    const texSize = single.frame.width;
    for (let i = 0; i < n; i++) {
      const r = s.record(Section.Agar, i);
      const id = u[r + AgarWord.id]!;
      const p = batch.next(hash01(id) < PAIR_SHARE ? pair : single);
      p.x = f[r + AgarWord.x]!;
      p.y = f[r + AgarWord.y]!;
      p.rotation = hash01(id * 31 + 7) * Math.PI * 2;
      // The single dot's radius is its fraction of half the cell; match it to the physical radius.
      p.scaleX = p.scaleY = (f[r + AgarWord.radius]! * 2) / (texSize * COCCUS_DOT_FRACTION);
      // Being digested, a coccus pales.
      p.color = u[r + AgarWord.stage] === Stage.Consuming ? 0xb0ffffff : 0xffffffff;
    }
  }
}
