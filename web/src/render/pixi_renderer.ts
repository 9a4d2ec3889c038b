// PixiJS v8's WebGL renderer built with only the systems and render pipes this view uses, so the
// rest is not in the first frame's JavaScript. Pixi's own WebGLRenderer registers every system and
// pipe it ships (masks, extraction, graphics, the deprecated GC wrappers, its banner), and
// Application picks it through autoDetectRenderer, which also brings the WebGPU and Canvas
// renderers' chunks and Application's ticker. What the stage holds: containers, sprites, meshes
// with our own shaders, particle containers, a render texture target, the normal and multiply
// blend modes; no masks, filters, graphics or text. Each list keeps the order Pixi's extension
// registry gives the full renderer (priority, then registration), so the systems run in the same
// order as before; a renderable whose pipe is not listed fails loudly rather than drawing wrongly.
import { GlBatchAdaptor } from 'pixi.js/lib/rendering/batcher/gl/GlBatchAdaptor';
import { BatcherPipe } from 'pixi.js/lib/rendering/batcher/shared/BatcherPipe';
import { ColorMaskPipe } from 'pixi.js/lib/rendering/mask/color/ColorMaskPipe';
import { GlBufferSystem } from 'pixi.js/lib/rendering/renderers/gl/buffer/GlBufferSystem';
import { GlContextSystem } from 'pixi.js/lib/rendering/renderers/gl/context/GlContextSystem';
import { GlGeometrySystem } from 'pixi.js/lib/rendering/renderers/gl/geometry/GlGeometrySystem';
import { GlBackBufferSystem } from 'pixi.js/lib/rendering/renderers/gl/GlBackBufferSystem';
import { GlColorMaskSystem } from 'pixi.js/lib/rendering/renderers/gl/GlColorMaskSystem';
import { GlEncoderSystem } from 'pixi.js/lib/rendering/renderers/gl/GlEncoderSystem';
import { GlLimitsSystem } from 'pixi.js/lib/rendering/renderers/gl/GlLimitsSystem';
import { GlUboSystem } from 'pixi.js/lib/rendering/renderers/gl/GlUboSystem';
import { GlRenderTargetSystem } from 'pixi.js/lib/rendering/renderers/gl/renderTarget/GlRenderTargetSystem';
import { GlShaderSystem } from 'pixi.js/lib/rendering/renderers/gl/shader/GlShaderSystem';
import { GlUniformGroupSystem } from 'pixi.js/lib/rendering/renderers/gl/shader/GlUniformGroupSystem';
import { GlStateSystem } from 'pixi.js/lib/rendering/renderers/gl/state/GlStateSystem';
import { GlTextureSystem } from 'pixi.js/lib/rendering/renderers/gl/texture/GlTextureSystem';
import type { WebGLOptions, WebGLPipes } from 'pixi.js/lib/rendering/renderers/gl/WebGLRenderer';
import { BackgroundSystem } from 'pixi.js/lib/rendering/renderers/shared/background/BackgroundSystem';
import { BlendModePipe } from 'pixi.js/lib/rendering/renderers/shared/blendModes/BlendModePipe';
import { GCSystem } from 'pixi.js/lib/rendering/renderers/shared/GCSystem';
import { GlobalUniformSystem } from 'pixi.js/lib/rendering/renderers/shared/renderTarget/GlobalUniformSystem';
import { SchedulerSystem } from 'pixi.js/lib/rendering/renderers/shared/SchedulerSystem';
import { AbstractRenderer } from 'pixi.js/lib/rendering/renderers/shared/system/AbstractRenderer';
import { ViewSystem } from 'pixi.js/lib/rendering/renderers/shared/view/ViewSystem';
import { RendererType } from 'pixi.js/lib/rendering/renderers/types';
import { RenderGroupPipe } from 'pixi.js/lib/scene/container/RenderGroupPipe';
import { RenderGroupSystem } from 'pixi.js/lib/scene/container/RenderGroupSystem';
import { GlMeshAdaptor } from 'pixi.js/lib/scene/mesh/gl/GlMeshAdaptor';
import { MeshPipe } from 'pixi.js/lib/scene/mesh/shared/MeshPipe';
import { GlParticleContainerPipe } from 'pixi.js/lib/scene/particle-container/gl/GlParticleContainerPipe';
import { SpritePipe } from 'pixi.js/lib/scene/sprite/SpritePipe';
import { RendererInitHook } from 'pixi.js/lib/utils/global/globalHooks';

/** A system, pipe or adaptor class with the name Pixi gives it (its `extension.name`). */
type Named = { extension: { name: string } } & (abstract new (...args: never[]) => unknown);
const named = (list: Named[]) => list.map((value) => ({ name: value.extension.name, value }) as { name: string; value: never });

/** Left out of Pixi's list: hello (the console banner, off by default), textureGC and
 * renderableGC (deprecated wrappers of gc that do nothing at their defaults), textureGenerator and
 * extract (render-to-texture and to-canvas, unused) and stencil (masks only). initHook, last,
 * hands the renderer to Pixi's devtools. */
const SYSTEMS: Named[] = [
  GlBackBufferSystem,
  BackgroundSystem,
  ViewSystem,
  GCSystem,
  SchedulerSystem,
  GlobalUniformSystem,
  RenderGroupSystem,
  GlUboSystem,
  GlContextSystem,
  GlLimitsSystem,
  GlBufferSystem,
  GlTextureSystem,
  GlRenderTargetSystem,
  GlGeometrySystem,
  GlUniformGroupSystem,
  GlShaderSystem,
  GlEncoderSystem,
  GlStateSystem,
  GlColorMaskSystem,
  RendererInitHook,
];

/** Left out: the alpha and stencil mask pipes and the custom render pipe (no masks, no
 * RenderContainer). The colour mask pipe stays: every render group starts its build with it. */
const PIPES: Named[] = [MeshPipe, GlParticleContainerPipe, BlendModePipe, BatcherPipe, SpritePipe, RenderGroupPipe, ColorMaskPipe];

/** Left out: the graphics adaptor. */
const ADAPTORS: Named[] = [GlBatchAdaptor, GlMeshAdaptor];

export class PixiRenderer extends AbstractRenderer<WebGLPipes, WebGLOptions> {
  declare readonly gl: WebGL2RenderingContext;

  constructor() {
    super({ name: 'webgl', type: RendererType.WEBGL, systems: named(SYSTEMS), renderPipes: named(PIPES), renderPipeAdaptors: named(ADAPTORS) });
  }
}
