// The background depth layer (thesis 3.2.3): out-of-focus objects below the focal plane, purely
// visual (no physics), drifting at random and never colliding. They move with parallax: slower
// than the camera, as if farther away. One batched draw call.
import { Container, Sprite, type Texture } from 'pixi.js';
import type { Camera } from './camera';
import { createRng, gauss, range, type Rng } from './rng';
import { blurredObjects } from './textures';

/** How much of the camera's motion the layer follows (1 = moves with the slide). */
const PARALLAX = 0.65;
/** Apparent size relative to in-focus objects at the same zoom. */
const DEPTH_SCALE = 0.9;
/** Drift: mean speed in world units per second and how fast its direction decorrelates. */
const DRIFT_SPEED = 0.35;
const DRIFT_RELAX = 0.25;

interface Drifter {
  sprite: Sprite;
  vx: number;
  vy: number;
  spin: number;
}

export interface Bounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export class DepthLayer {
  readonly view = new Container();
  private readonly drifters: Drifter[] = [];
  private readonly rng: Rng;

  constructor(count: number, bounds: Bounds, seed: number) {
    this.rng = createRng(seed ^ 0xdee9);
    const textures: Texture[] = blurredObjects(seed);
    const rng = this.rng;
    const w = bounds.maxX - bounds.minX, h = bounds.maxY - bounds.minY;
    for (let i = 0; i < count; i++) {
      const kind = Math.floor(rng() * textures.length);
      const sprite = new Sprite(textures[kind]!);
      sprite.anchor.set(0.5);
      // Defocused red cells (the first three textures) look like bigger red cells; others vary.
      const size = kind < 3 ? range(rng, 11, 16) : range(rng, 6, 18);
      sprite.width = sprite.height = size;
      sprite.position.set(bounds.minX + rng() * w, bounds.minY + rng() * h);
      sprite.rotation = rng() * Math.PI * 2;
      sprite.alpha = range(rng, 0.3, 0.8);
      this.view.addChild(sprite);
      this.drifters.push({ sprite, vx: gauss(rng) * DRIFT_SPEED, vy: gauss(rng) * DRIFT_SPEED, spin: gauss(rng) * 0.05 });
    }
  }

  update(camera: Camera, dt: number): void {
    const rng = this.rng;
    // Ornstein-Uhlenbeck velocities: smooth, aimless wandering with a steady mean speed.
    const sigma = DRIFT_SPEED * Math.sqrt(2 * DRIFT_RELAX * dt);
    for (const d of this.drifters) {
      d.vx += -d.vx * DRIFT_RELAX * dt + sigma * gauss(rng);
      d.vy += -d.vy * DRIFT_RELAX * dt + sigma * gauss(rng);
      d.sprite.x += d.vx * dt;
      d.sprite.y += d.vy * dt;
      d.sprite.rotation += d.spin * dt;
    }
    const s = camera.zoom * DEPTH_SCALE;
    this.view.scale.set(s, -s);
    this.view.position.set(camera.width / 2 - camera.x * PARALLAX * s, camera.height / 2 + camera.y * PARALLAX * s);
  }
}
