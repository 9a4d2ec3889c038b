// A ParticleContainer of small multiplied sprites of the focal plane that all sample the atlas,
// so each batch is one draw call. Layers fill it in order each frame with `next()`; the container's
// children change only when the total count does (Pixi then re-uploads once).
//
// Two kinds: a fully dynamic batch (nucleus lobes, agar, cues: slots change role, size and turn),
// and a "stable" batch for the cytoplasm (splats and granules, most of all sprites) where a slot's
// texture, size and rotation only change when its particle does: only positions and colours go to
// the GPU each frame, and the rest once when a slot's key changes (`markChanged`).
import { Particle, ParticleContainer, type Texture } from './pixi';

export class ParticleBatch {
  readonly view: ParticleContainer;
  private readonly pool: Particle[] = [];
  private used = 0;
  private changed = false;
  /** Stable batches: a key per slot (e.g. the particle id); a new key re-uploads the static part. */
  private keys = new Float64Array(0);

  constructor(
    texture: Texture,
    readonly stable = false,
  ) {
    this.view = new ParticleContainer({
      texture,
      dynamicProperties: stable
        ? { vertex: false, position: true, rotation: false, uvs: false, color: true }
        : { vertex: true, position: true, rotation: true, uvs: true, color: true },
    });
    this.view.blendMode = 'multiply';
  }

  /** Stable batches: records the slot's key (what decides its size and texture) and reports
   * whether it changed since the last frame; the static part is then uploaded again. */
  keyed(key: number): boolean {
    const i = this.used - 1;
    if (i >= this.keys.length) {
      const k = new Float64Array(Math.max(64, this.keys.length * 2));
      k.set(this.keys);
      k.fill(NaN, this.keys.length);
      this.keys = k;
    }
    if (this.keys[i] === key) return false;
    this.keys[i] = key;
    this.changed = true;
    return true;
  }

  /** Forces the static part to upload again (e.g. a style change). */
  markChanged(): void {
    this.changed = true;
    this.keys.fill(NaN);
  }

  /** Creates pooled particles ahead of the first frames (a pool grows in the frame otherwise). */
  reserve(count: number, texture: Texture): void {
    while (this.pool.length < count) this.pool.push(new Particle({ texture, anchorX: 0.5, anchorY: 0.5 }));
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
    if (kids.length !== this.used) {
      kids.length = 0;
      for (let i = 0; i < this.used; i++) kids.push(this.pool[i]!);
      this.changed = true;
    }
    if (this.changed) this.view.update();
    this.changed = false;
  }
}
