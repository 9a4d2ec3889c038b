// Composes the microscope view from its layers and draws one frame from the latest state.
// Order, bottom to top: slide (screen space), out-of-focus depth layer (parallax), the focal plane
// in world space (platelets, agar, amoebas, dish walls), then the lamp's vignette multiplied over.
import { Application, Container, isWebGLSupported } from 'pixi.js';
import type { StateBuffer } from '../core/state_buffer';
import { AgarLayer } from './agar_layer';
import { AmoebaLayer } from './amoeba_layer';
import type { Camera } from './camera';
import { DepthLayer, type Bounds } from './depth_layer';
import { DishWalls } from './dish_walls';
import { PlateletLayer } from './platelet_layer';
import { SlideBackground } from './slide_background';

/** The slide's base tone where nothing lies on it: warm, light grey-beige. */
const SLIDE_COLOUR = 0xe4dfd2;

export class WebGLUnavailableError extends Error {
  override name = 'WebGLUnavailableError';
}

export interface RendererOptions {
  host: HTMLElement;
  seed: number;
  /** background.count of the scene: how many out-of-focus objects to draw. */
  backgroundCount: number;
  /** Dish bounds for placing the depth layer before the first state arrives. */
  bounds: Bounds;
}

export class SceneRenderer {
  /** GL draw calls issued by the last frame (counted at the context). */
  drawCalls = 0;
  /** CPU milliseconds of the last frame: updating layers from the state, then Pixi's render. */
  updateMs = 0;
  renderMs = 0;
  private readonly world = new Container();
  private readonly slide: SlideBackground;
  private readonly depth: DepthLayer;
  private readonly walls = new DishWalls();
  private readonly platelets: PlateletLayer;
  private readonly agar = new AgarLayer();
  private readonly amoebas = new AmoebaLayer();
  private readonly bounds: Bounds = { minX: 0, minY: 0, maxX: 0, maxY: 0 };

  private constructor(readonly app: Application, options: RendererOptions) {
    this.slide = new SlideBackground(options.seed);
    this.depth = new DepthLayer(options.backgroundCount, options.bounds, options.seed);
    this.platelets = new PlateletLayer(options.seed);
    this.world.addChild(this.platelets.view, this.agar.view, this.amoebas.view, this.walls.view);
    app.stage.addChild(this.slide.view, this.depth.view, this.world, this.slide.lamp);
    this.countDrawCalls();
  }

  static async create(options: RendererOptions): Promise<SceneRenderer> {
    if (!isWebGLSupported(false)) {
      throw new WebGLUnavailableError('This browser cannot create a WebGL context, which Phago needs to draw the microscope view. Enable hardware acceleration or WebGL and reload.');
    }
    const app = new Application();
    await app.init({
      preference: ['webgl'] as unknown as 'webgl', // WebGL only: the canvas fallback lacks the blend modes we use
      background: SLIDE_COLOUR,
      // MSAA only on a real GPU: a software rasteriser (a "major performance caveat") pays dearly.
      antialias: isWebGLSupported(true),
      resizeTo: options.host,
      autoDensity: true,
      resolution: Math.min(2, window.devicePixelRatio || 1),
      autoStart: false, // the frame loop renders after each step
      failIfMajorPerformanceCaveat: false,
    });
    options.host.appendChild(app.canvas);
    return new SceneRenderer(app, options);
  }

  get canvas(): HTMLCanvasElement {
    return this.app.canvas;
  }

  /** Size of the view in CSS pixels. */
  get width(): number {
    return this.app.screen.width;
  }

  get height(): number {
    return this.app.screen.height;
  }

  /** Updates every layer from the state and camera, then renders. */
  draw(s: StateBuffer, camera: Camera, time: number, dt: number): void {
    const t0 = performance.now();
    const b = this.bounds;
    b.minX = s.boundsMinX;
    b.minY = s.boundsMinY;
    b.maxX = s.boundsMaxX;
    b.maxY = s.boundsMaxY;
    const z = camera.zoom;
    this.world.scale.set(z, -z); // world y points up
    this.world.position.set(camera.width / 2 - camera.x * z, camera.height / 2 + camera.y * z);
    this.slide.update(camera);
    this.depth.update(camera, dt);
    this.walls.update(b);
    this.platelets.update(s);
    this.agar.update(s);
    this.amoebas.update(s, z, time, dt);
    const t1 = performance.now();
    this.drawCalls = 0;
    this.app.render();
    this.updateMs = t1 - t0;
    this.renderMs = performance.now() - t1;
  }

  /** Wraps the context's draw entry points to count calls; costs a counter increment each. */
  private countDrawCalls(): void {
    const gl = (this.app.renderer as unknown as { gl?: WebGL2RenderingContext }).gl;
    if (!gl) return;
    for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced'] as const) {
      const original = gl[name].bind(gl) as (...args: unknown[]) => void;
      (gl as unknown as Record<string, unknown>)[name] = (...args: unknown[]) => {
        this.drawCalls++;
        original(...args);
      };
    }
  }
}
