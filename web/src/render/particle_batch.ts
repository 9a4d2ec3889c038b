// One ParticleContainer for every small multiplied sprite of the focal plane: cytoplasm splats,
// granules and nucleus lobes of the amoebas, agar cocci and the absorption cues. They all sample
// the atlas, so the whole lot is one draw call. Layers fill it in order each frame with `next()`;
// the container's children change only when the total count does (Pixi then re-uploads once).
import { Particle, ParticleContainer, type Texture } from 'pixi.js';

export class ParticleBatch {
  readonly view: ParticleContainer;
  private readonly pool: Particle[] = [];
  private used = 0;

  constructor(texture: Texture) {
    // Slots change role from frame to frame (counts shift), so every property is dynamic.
    this.view = new ParticleContainer({
      texture,
      dynamicProperties: { vertex: true, position: true, rotation: true, uvs: true, color: true },
    });
    this.view.blendMode = 'multiply';
  }

  /** Particles written this frame so far. */
  get count(): number {
    return this.used;
  }

  begin(): void {
    this.used = 0;
  }

  /** The next slot, with its texture set and rotation cleared; the caller sets the rest. */
  next(texture: Texture): Particle {
    let p = this.pool[this.used];
    if (!p) {
      p = new Particle({ texture, anchorX: 0.5, anchorY: 0.5 });
      this.pool.push(p);
    } else if (p.texture !== texture) {
      p.texture = texture;
    }
    p.rotation = 0;
    this.used++;
    return p;
  }

  end(): void {
    const kids = this.view.particleChildren;
    if (kids.length === this.used) return;
    kids.length = 0;
    for (let i = 0; i < this.used; i++) kids.push(this.pool[i]!);
    this.view.update();
  }
}
