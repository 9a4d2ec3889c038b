// Bacteria (issue 17) drawn as bright-field rods: the bacillus image stretched to each rod's
// length and width along its axis, in the shared particle batch (multiplied on, like agar). Inside
// a cell they keep drawing at their (shrinking) size; being digested, they pale.
import type { StateBuffer } from '../core/state_buffer';
import { BacteriumWord, Section, Stage } from '../core/state_layout';
import type { Atlas } from './atlas';
import type { ParticleBatch } from './particle_batch';
import { BACILLUS_MARGIN } from './atlas_layout';

export class BacteriaLayer {
  constructor(private readonly atlas: Atlas) {}

  update(s: StateBuffer, batch: ParticleBatch): void {
    const n = s.bacteriumCount;
    if (n === 0) return;
    const f = s.f32,
      u = s.u32;
    const frame = this.atlas.frames.bacillus;
    // The rod spans the image but for its margin: scale so the rod, not the image, has the size.
    const rodW = frame.frame.width - 2 * BACILLUS_MARGIN,
      rodH = frame.frame.height - 2 * BACILLUS_MARGIN;
    for (let i = 0; i < n; i++) {
      const r = s.record(Section.Bacteria, i);
      const p = batch.next(frame);
      p.x = f[r + BacteriumWord.x]!;
      p.y = f[r + BacteriumWord.y]!;
      p.rotation = f[r + BacteriumWord.angle]!;
      p.scaleX = f[r + BacteriumWord.length]! / rodW;
      p.scaleY = f[r + BacteriumWord.width]! / rodH;
      p.color = u[r + BacteriumWord.stage] === Stage.Consuming ? 0xb0ffffff : 0xffffffff;
    }
  }
}
