// The background depth layer (thesis 3.2.3): out-of-focus objects below the focal plane, purely
// visual (no physics), drifting at random and never colliding. They move with parallax: slower
// than the camera, as if farther away. One ParticleContainer (one draw call), blended normally,
// each tinted by the lamp's vignette where it shows (the slide pass applies the vignette to
// everything multiplied; see slide_background.ts).
import { Container, Particle, ParticleContainer, type Texture } from './pixi';
import type { Camera } from './camera';
import { createRng, gauss, range, type Rng } from './rng';
import { vignetteAt } from './slide_background';

/** How much of the camera's motion the layer follows (1 = moves with the slide). */
const PARALLAX = 0.65;
/** Apparent size relative to in-focus objects at the same zoom. */
const DEPTH_SCALE = 0.9;
/** Drift: mean speed in world units per second and how fast its direction decorrelates. */
const DRIFT_SPEED = 0.35;
const DRIFT_RELAX = 0.25;

interface Drifter {
  particle: Particle;
  x: number;
  y: number;
  vx: number;
  vy: number;
  spin: number;
  alpha: number;
  half: number;
}

export interface Bounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export class DepthLayer {
  readonly view = new Container();
  private readonly particles: ParticleContainer;
  private readonly drifters: Drifter[] = [];
  private readonly rng: Rng;

  constructor(count: number, bounds: Bounds, seed: number, textures: Texture[]) {
    this.rng = createRng(seed ^ 0xdee9);
    this.particles = new ParticleContainer({
      texture: textures[0]!,
      dynamicProperties: { vertex: false, position: true, rotation: true, uvs: false, color: true },
    });
    this.view.addChild(this.particles);
    const rng = this.rng;
    const w = bounds.maxX - bounds.minX,
      h = bounds.maxY - bounds.minY;
    for (let i = 0; i < count; i++) {
      const kind = Math.floor(rng() * textures.length);
      const texture = textures[kind]!;
      // Defocused red cells (the first three textures) look like bigger red cells; others vary.
      const size = kind < 3 ? range(rng, 11, 16) : range(rng, 6, 18);
      const particle = new Particle({ texture, anchorX: 0.5, anchorY: 0.5 });
      particle.scaleX = particle.scaleY = size / texture.frame.width;
      const x = bounds.minX + rng() * w,
        y = bounds.minY + rng() * h;
      particle.rotation = rng() * Math.PI * 2;
      const alpha = range(rng, 0.3, 0.8);
      this.particles.addParticle(particle);
      this.drifters.push({ particle, x, y, vx: gauss(rng) * DRIFT_SPEED, vy: gauss(rng) * DRIFT_SPEED, spin: gauss(rng) * 0.05, alpha, half: size / 2 });
    }
  }

  update(camera: Camera, dt: number, motion: boolean): void {
    const rng = this.rng;
    const s = camera.zoom * DEPTH_SCALE;
    this.view.scale.set(s, -s);
    const ox = camera.width / 2 - camera.x * PARALLAX * s,
      oy = camera.height / 2 + camera.y * PARALLAX * s;
    this.view.position.set(ox, oy);
    // Ornstein-Uhlenbeck velocities: smooth, aimless wandering with a steady mean speed.
    const step = motion ? dt : 0;
    const sigma = DRIFT_SPEED * Math.sqrt(2 * DRIFT_RELAX * step);
    const invW = 1 / camera.width,
      invH = 1 / camera.height;
    for (const d of this.drifters) {
      if (step > 0) {
        d.vx += -d.vx * DRIFT_RELAX * step + sigma * gauss(rng);
        d.vy += -d.vy * DRIFT_RELAX * step + sigma * gauss(rng);
        d.x += d.vx * step;
        d.y += d.vy * step;
        d.particle.rotation += d.spin * step;
      }
      const p = d.particle;
      p.x = d.x;
      p.y = d.y;
      // Lit by the lamp where it shows: the vignette as a grey tint (premultiplied by alpha).
      const v = vignetteAt((ox + d.x * s) * invW, (oy - d.y * s) * invH);
      const g = Math.round(v * 255);
      p.color = (g | (g << 8) | (g << 16) | (Math.round(d.alpha * 255) << 24)) >>> 0;
    }
  }
}
