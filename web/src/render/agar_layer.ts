// Agar pellets drawn as bacteria (cocci): tiny crisp dark dots, some as pairs. One draw call.
import { Particle, ParticleContainer } from 'pixi.js';
import { Section, type StateBuffer } from '../core/state_buffer';
import { hash01 } from './rng';
import { resizeParticles } from './particle_pool';
import { coccusAtlas } from './textures';

/** Share of agar drawn as a diplococcus (a pair of dots). */
const PAIR_SHARE = 0.35;

export class AgarLayer {
  readonly view: ParticleContainer;
  private readonly atlas = coccusAtlas();
  private readonly pool: Particle[] = [];

  constructor() {
    // Records may reorder when pellets are eaten, so every property is refreshed each frame.
    this.view = new ParticleContainer({
      dynamicProperties: { vertex: true, position: true, rotation: true, uvs: true, color: false },
    });
    this.view.blendMode = 'multiply';
  }

  update(s: StateBuffer): void {
    const n = s.agarCount;
    resizeParticles(this.view, this.pool, n, () => new Particle({ texture: this.atlas.single, anchorX: 0.5, anchorY: 0.5 }));
    const f = s.f32, u = s.u32;
    const texSize = this.atlas.single.frame.width;
    for (let i = 0; i < n; i++) {
      const r = s.record(Section.Agar, i);
      const id = u[r + 3]!;
      const p = this.pool[i]!;
      p.x = f[r]!;
      p.y = f[r + 1]!;
      p.texture = hash01(id) < PAIR_SHARE ? this.atlas.pair : this.atlas.single;
      p.rotation = hash01(id * 31 + 7) * Math.PI * 2;
      // The single dot's radius is dotFraction of half the cell; match it to the physical radius.
      p.scaleX = p.scaleY = (f[r + 2]! * 2) / (texSize * this.atlas.dotFraction);
    }
  }
}
