// The lean renderer (pixi_renderer.ts) against PixiJS's own WebGLRenderer: the same systems, render
// pipes and adaptors, the same classes in the same order (which sets the order its runners call
// them), but for those it leaves out on purpose.
import { expect, test, vi } from 'vitest';
import { extensions } from 'pixi.js/lib/extensions/Extensions';
import { MeshPipe } from 'pixi.js/lib/scene/mesh/shared/MeshPipe';
import type { RendererConfig } from 'pixi.js/lib/rendering/renderers/shared/system/AbstractRenderer';
import { GlParticleContainerPipe } from 'pixi.js/lib/scene/particle-container/gl/GlParticleContainerPipe';

/** The lists a renderer was built from (AbstractRenderer keeps them, protected). */
const configOf = (renderer: object) => (renderer as { config: RendererConfig }).config;

const LEFT_OUT = {
  systems: ['renderableGC', 'textureGC', 'textureGenerator', 'extract', 'stencil', 'hello'],
  renderPipes: ['alphaMask', 'stencilMask', 'customRender'],
  renderPipeAdaptors: ['graphics'],
};

test("lists Pixi's WebGL systems, pipes and adaptors in Pixi's order, less the ones it leaves out", async () => {
  // In the page the scene's Mesh and ParticleContainer modules register their pipes before Pixi's
  // renderer module loads; so here.
  extensions.add(MeshPipe, GlParticleContainerPipe);
  // Pixi's texture system asks whether the browser is Safari when its module loads: Node 20 has no navigator.
  vi.stubGlobal('navigator', { userAgent: 'Node' });
  const { WebGLRenderer } = await import('pixi.js/lib/rendering/renderers/gl/WebGLRenderer');
  const { PixiRenderer } = await import('./pixi_renderer');
  const full = configOf(new WebGLRenderer());
  const lean = configOf(new PixiRenderer());
  for (const list of ['systems', 'renderPipes', 'renderPipeAdaptors'] as const) {
    const kept = full[list].filter((e) => !LEFT_OUT[list].includes(e.name));
    expect(lean[list].map((e) => e.name)).toEqual(kept.map((e) => e.name));
    lean[list].forEach((e, i) => expect(e.value, e.name).toBe(kept[i]!.value));
  }
});
