// Keeps a ParticleContainer holding exactly `count` pooled particles; only a count change
// touches the container (Pixi then rebuilds its buffers once).
import type { Particle, ParticleContainer } from 'pixi.js';

export function resizeParticles(view: ParticleContainer, pool: Particle[], count: number, make: () => Particle): void {
  const kids = view.particleChildren;
  if (kids.length === count) return;
  while (pool.length < count) pool.push(make());
  kids.length = 0;
  for (let i = 0; i < count; i++) kids.push(pool[i]!);
  view.update();
}
