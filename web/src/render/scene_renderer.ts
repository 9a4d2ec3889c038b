// Composes the microscope view from its layers and draws one frame from the latest state.
// Order, bottom to top: the slide and lamp (one screen-space pass), the out-of-focus depth layer
// (parallax), the focal plane in world space (platelets, rigid cells, amoeba bodies, then one
// particle batch for cytoplasm, granules, nuclei, agar and absorption cues), then the on-world
// markers in screen space. The focal plane is multiplied on (transmission), so its order does not
// change the picture; only the swallow cue (swallow_layer.ts) is laid over it, last. Six draw
// calls a frame, plus the markers and a swallow cue when they show.
// In the other imaging modes (optics.ts, docs/optics.md) the focal plane is drawn the same way but
// with the atlas's optical-path-length images, into a render texture, and one full-screen pass
// (optics_pass.ts) makes the picture in place of the slide, the depth layer and the focal plane.
import { Container, isWebGLSupported, RenderTexture } from './pixi';
import { PixiApp } from './pixi_app';
import type { StateBuffer } from '../core/state_buffer';
import { AgarLayer } from './agar_layer';
import { BacteriaLayer } from './bacteria_layer';
import { ChemistryOverlay } from './chemistry_overlay';
import { AmoebaLayer, type RimReport } from './amoeba_layer';
import { buildAtlas, type Atlas } from './atlas';
import type { Camera } from './camera';
import { CueLayer } from './cues';
import { DepthLayer, type Bounds } from './depth_layer';
import { DEFAULT_HINTS, type Hints } from './marker_rules';
import { MarkerLayer } from './markers';
import { DEFAULT_OPTICS, type Optics } from './optics';
import type { OpticsPass } from './optics_pass';
import { ParticleBatch } from './particle_batch';
import { PlateletLayer } from './platelet_layer';
import { RigidCellLayer, type ViewRect } from './rigid_cell_layer';
import { SwallowLayer, type SwallowCueReport } from './swallow_layer';
import { GRAIN_ALPHA, SLIDE_RGB, SlideBackground } from './slide_background';
import { viewResolution, type EarlyView } from './early_view';
import { takeTextureImages, type TextureImages } from './texture_images';
import type { TextureImage } from './texture_source';
import { TransmissionMesh } from './transmission_mesh';

/** The slide's base tone where nothing lies on it: warm, light grey-beige (also the clear colour). */
const SLIDE_COLOUR = (Math.round(SLIDE_RGB[0] * 255) << 16) | (Math.round(SLIDE_RGB[1] * 255) << 8) | Math.round(SLIDE_RGB[2] * 255);

class WebGLUnavailableError extends Error {
  override name = 'WebGLUnavailableError';
}

/** Visual effects the settings can switch (all on by default, reduced motion off). */
export interface Effects {
  /** Soft, blended cytoplasm; off: crisp particle dots. */
  blur: boolean;
  /** The out-of-focus background layer (thesis 3.2.3). */
  depthLayer: boolean;
  /** Film grain over the picture. */
  grain: boolean;
  /** Slows or stops decorative motion: cilia stop beating, vacuoles, cyclosis, nucleus and
   * depth drift freeze, the grain holds still, cues fade without spreading, score numbers do
   * not rise. Physics is unaffected. */
  reducedMotion: boolean;
  /** The chemistry overlay: a faint colour map of attractant 0 (off by default). */
  chemistry: boolean;
  /** The game's feedback drawn in the view (ui/juice.ts decides: off with the effects setting
   * off): the swallow cue and the membrane ripple. Reduced motion turns them off too. */
  juice: boolean;
}

/** What only the imaging modes other than bright field run, in chunks of their own: the atlas's
 * drawing code (atlas_image.ts, for its OPL image; the default seed's first frame does not draw
 * the atlas, its images are baked, texture_images.ts) and the pass that makes their picture. */
interface OpticsCode {
  drawAtlasImage: (typeof import('./atlas_image'))['drawAtlasImage'];
  OpticsPass: typeof OpticsPass;
}

const loadOpticsCode = (): Promise<OpticsCode> =>
  Promise.all([import('./atlas_image'), import('./optics_pass')]).then(([a, p]) => ({ drawAtlasImage: a.drawAtlasImage, OpticsPass: p.OpticsPass }));

const DEFAULT_EFFECTS: Effects = { blur: true, depthLayer: true, grain: true, reducedMotion: false, chemistry: false, juice: true };

export interface RendererOptions {
  host: HTMLElement;
  seed: number;
  /** background.count of the scene: how many out-of-focus objects to draw. */
  backgroundCount: number;
  /** Dish bounds for placing the depth layer before the first state arrives. */
  bounds: Bounds;
  /** Initial effects (default DEFAULT_EFFECTS); change them later with setEffects. */
  effects?: Partial<Effects>;
  /** Initial on-world hints (default: all off); change them later with setHints. */
  hints?: Partial<Hints>;
  /** Initial imaging mode (default bright field); change it later with setOptics. */
  optics?: Optics;
  /** A canvas and context made before PixiJS loaded (early_view.ts), adopted instead of new ones. */
  view?: EarlyView | null;
}

export class SceneRenderer {
  /** GL draw calls issued by the last frame (counted at the context). */
  drawCalls = 0;
  /** CPU milliseconds of the last frame: updating layers from the state, then Pixi's render. */
  updateMs = 0;
  renderMs = 0;
  private readonly atlas: Atlas;
  private readonly world = new Container();
  private readonly slide: SlideBackground;
  private readonly depth: DepthLayer;
  private readonly platelets: PlateletLayer;
  private readonly rigid: RigidCellLayer;
  private readonly amoebas: AmoebaLayer;
  private readonly agar: AgarLayer;
  private readonly bacteria: BacteriaLayer;
  private readonly chemistry = new ChemistryOverlay();
  private readonly cues: CueLayer;
  private readonly swallow: SwallowLayer;
  private readonly batch: ParticleBatch;
  private readonly cytoplasm: ParticleBatch;
  private readonly markers: MarkerLayer;
  private readonly bounds: Bounds = { minX: 0, minY: 0, maxX: 0, maxY: 0 };
  private readonly viewRect: ViewRect = { minX: 0, minY: 0, maxX: 0, maxY: 0 };
  private fx: Effects;
  private readonly seed: number;
  private mode: Optics = DEFAULT_OPTICS;
  /** Made on the first switch away from bright field: the pass and the atlas's OPL image. */
  private pass: OpticsPass | null = null;
  private oplImage: TextureImage | null = null;
  /** Loaded before the first frame when it starts in another mode, else after it (warmUp). */
  private opticsCode: OpticsCode | null;
  private opticsCodeLoad: Promise<void> | null = null;
  /** The mode last asked for: applied once the drawing code is there. */
  private wantedOptics: Optics = DEFAULT_OPTICS;
  /** The atlas's bright-field image, put back on the switch to bright field. */
  private readonly transmissionImage: TextureImage;

  private constructor(
    readonly app: PixiApp,
    options: RendererOptions,
    images: TextureImages,
    opticsCode: OpticsCode | null,
  ) {
    this.fx = { ...DEFAULT_EFFECTS, ...options.effects };
    this.opticsCode = opticsCode;
    this.seed = options.seed;
    this.transmissionImage = images.atlas;
    this.atlas = buildAtlas(images.atlas);
    this.slide = new SlideBackground(options.seed, images);
    this.depth = new DepthLayer(options.backgroundCount, options.bounds, options.seed, this.atlas.blurred);
    this.platelets = new PlateletLayer(this.atlas);
    this.rigid = new RigidCellLayer(this.atlas);
    this.amoebas = new AmoebaLayer(this.atlas);
    this.agar = new AgarLayer(this.atlas);
    this.bacteria = new BacteriaLayer(this.atlas);
    this.cues = new CueLayer(this.atlas);
    this.swallow = new SwallowLayer(this.atlas);
    this.batch = new ParticleBatch(this.atlas.texture);
    this.cytoplasm = new ParticleBatch(this.atlas.texture, true);
    this.cytoplasm.reserve(2048, this.atlas.frames.splat);
    this.batch.reserve(256, this.atlas.frames.coccus);
    this.markers = new MarkerLayer(this.atlas);
    this.markers.setHints({ ...DEFAULT_HINTS, ...options.hints });
    this.world.addChild(this.platelets.view, this.rigid.view, this.amoebas.view, this.cytoplasm.view, this.batch.view, this.swallow.view, this.chemistry.view);
    app.stage.addChild(this.slide.view, this.depth.view, this.world, this.markers.view);
    this.countDrawCalls();
    if (options.optics) this.setOptics(options.optics);
  }

  static async create(options: RendererOptions): Promise<SceneRenderer> {
    const view = options.view;
    if (!isWebGLSupported(false)) {
      throw new WebGLUnavailableError(
        'This browser cannot create a WebGL context, which Phago needs to draw the microscope view. Enable hardware acceleration or WebGL and reload.',
      );
    }
    // The images are drawn (in a worker, texture_images.ts) while the WebGL context starts.
    const images = takeTextureImages(options.seed);
    const opticsCode = options.optics && options.optics !== 'brightfield' ? loadOpticsCode() : null;
    // WebGL only (pixi_renderer.ts): the canvas fallback lacks the blend modes we use.
    const app = new PixiApp();
    await app.init({
      background: SLIDE_COLOUR,
      // Antialiased wherever WebGL works, software rasterisers included (this was
      // isWebGLSupported(true), but Pixi caches the first answer whatever is asked: the check
      // above's). early_view.ts makes its context the same.
      antialias: true,
      // The early canvas at its size, so Pixi neither creates a context nor resizes the buffer.
      ...(view ? { canvas: view.canvas, context: view.context, width: view.width, height: view.height } : {}),
      resizeTo: options.host,
      autoDensity: true,
      resolution: view?.resolution ?? viewResolution(),
      failIfMajorPerformanceCaveat: false,
      // Not Pixi's browser extras (accessibility overlay, DOM pipe, event system, filters): none
      // is used, and their two chunks (about 16 kB gzip) would load before the first frame.
      manageImports: false,
    });
    // A name for assistive technology: the view is one picture (the HUD and panels carry the text).
    app.canvas.setAttribute('role', 'img');
    app.canvas.setAttribute('aria-label', 'Microscope view: your amoeboid cell among red blood cells, agar and paramecia');
    options.host.appendChild(app.canvas);
    return new SceneRenderer(app, options, await images, await opticsCode);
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

  /** Switches effects; fields left out keep their value. Takes effect on the next draw. */
  setEffects(effects: Partial<Effects>): void {
    this.fx = { ...this.fx, ...effects };
  }

  get effects(): Effects {
    return { ...this.fx };
  }

  /** Switches the imaging mode; takes effect on the next draw (`optics` says which is drawn). The
   * first switch away from bright field draws the atlas's OPL image (some tens of ms), once its
   * code is loaded, and compiles the mode's program. */
  setOptics(mode: Optics): void {
    this.wantedOptics = mode;
    if (mode !== 'brightfield' && !this.opticsCode) {
      void this.loadOpticsCode().then(() => this.opticsCode && this.setOptics(this.wantedOptics));
      return;
    }
    if (mode === this.mode) return;
    const wasBright = this.mode === 'brightfield';
    this.mode = mode;
    const stage = this.app.stage;
    if (mode === 'brightfield') {
      stage.removeChildren();
      stage.addChild(this.slide.view, this.depth.view, this.world, this.markers.view);
      this.swapAtlas(this.transmissionImage);
      return;
    }
    const [dust, , grain] = this.slide.textures;
    const code = this.opticsCode!;
    this.pass ??= new code.OpticsPass(this.seed, dust!, grain!);
    this.pass.setMode(mode);
    if (wasBright) {
      this.oplImage ??= code.drawAtlasImage(this.seed, 'opl');
      this.swapAtlas(this.oplImage);
      stage.removeChildren();
      stage.addChild(this.pass.view, this.markers.view);
    }
  }

  get optics(): Optics {
    return this.mode;
  }

  private loadOpticsCode(): Promise<void> {
    return (this.opticsCodeLoad ??= loadOpticsCode().then(
      (code) => void (this.opticsCode = code),
      (e: unknown) => {
        this.opticsCodeLoad = null; // asked for again on the next switch
        console.error('phago: the imaging modes could not load their code', e);
      },
    ));
  }

  /** Puts `image` in the atlas's texture (same layout, so every frame and UV stays). */
  private swapAtlas(image: TextureImage): void {
    const source = this.atlas.texture.source;
    source.resource = image;
    source.update();
  }

  /** Switches the game's on-world hints (thesis 3.3.2); fields left out keep their value.
   * `consumeKeyLabel` is the text shown with the consumption marker (e.g. "hold Q"). */
  setHints(hints: Partial<Hints>): void {
    this.markers.setHints(hints);
  }

  get hints(): Hints {
    return this.markers.current;
  }

  /** Shows "+points" rising and fading from the world point (x, y) (e.g. where something was
   * consumed: event 4's x, y). Works whether or not the other hints are on. */
  /** Green arrows the last frame drew. */
  get arrowsShown(): number {
    return this.markers.arrowsShown;
  }

  /** Red arrows (cells that can eat the player) the last frame drew. */
  get dangersShown(): number {
    return this.markers.dangersShown;
  }

  /** "+N" score popups the last frame drew. */
  get scoresShown(): number {
    return this.markers.scoresShown;
  }

  /** The swallow cues the last frame drew. */
  get swallowCues(): SwallowCueReport[] {
    return this.swallow.drawn.map((c) => ({ ...c }));
  }

  showScoreGain(x: number, y: number, points: number): void {
    this.markers.showScoreGain(x, y, points);
  }

  /** Re-sizes the canvas to its host (an embedded box resizes without a window resize). */
  resize(): void {
    this.app.resize();
  }

  /** Frees the GPU resources, the textures, the canvas (removed from the page) and then the WebGL
   * context itself, which a browser otherwise keeps until the canvas is garbage-collected (and
   * caps at ~16 per page). The shared marker font stays installed for other instances. Call
   * once; the renderer is unusable after. */
  destroy(): void {
    const canvas = this.app.canvas;
    const gl = this.gl();
    const textures = [this.atlas.texture, ...this.slide.textures];
    try {
      this.pass?.destroy();
      if (!this.world.parent) this.world.destroy({ children: true }); // off the stage in the other modes
      this.app.destroy({ removeView: true }, { children: true, texture: false });
      for (const t of textures) t.destroy(true);
    } catch (e) {
      console.warn('phago: renderer destroy', e);
    }
    try {
      gl?.getExtension('WEBGL_lose_context')?.loseContext();
    } catch {
      // already lost
    }
    canvas.remove();
    canvas.width = canvas.height = 0;
  }

  private gl(): WebGL2RenderingContext | null {
    return this.app.renderer.gl ?? null;
  }

  /** The juice effects (swallow cue, membrane ripple) are drawn: on, and no reduced motion. */
  private get juice(): boolean {
    return this.fx.juice && !this.fx.reducedMotion;
  }

  /** Takes the events of one step (the frame loop calls it after every step, since a state keeps
   * only its own step's events and a frame may take several): the cues they start. */
  takeEvents(s: StateBuffer): void {
    this.cues.collect(s, s.time);
    this.swallow.collect(s, this.juice);
    this.amoebas.takeEvents(s, this.juice);
  }

  /** Updates every layer from the state and camera, then renders. `time` is the simulated time
   * (animations freeze with the simulation), `dt` the wall seconds since the last frame. */
  draw(s: StateBuffer, camera: Camera, time: number, dt: number): void {
    const t0 = performance.now();
    const b = this.bounds;
    b.minX = s.boundsMinX;
    b.minY = s.boundsMinY;
    b.maxX = s.boundsMaxX;
    b.maxY = s.boundsMaxY;
    const z = camera.zoom,
      fx = this.fx;
    this.world.scale.set(z, -z); // world y points up
    this.world.position.set(camera.width / 2 - camera.x * z, camera.height / 2 + camera.y * z);
    const v = this.viewRect,
      hw = camera.width / 2 / z,
      hh = camera.height / 2 / z;
    v.minX = camera.x - hw;
    v.maxX = camera.x + hw;
    v.minY = camera.y - hh;
    v.maxY = camera.y + hh;
    const pass = this.mode === 'brightfield' ? null : this.pass;
    // The grain jumps every frame, but a paused view (no wall time passing) holds still.
    const grainMoves = !fx.reducedMotion && dt > 0;
    if (pass) {
      pass.update(camera, b, this.app.renderer.resolution, fx.grain ? GRAIN_ALPHA : 0, grainMoves);
    } else {
      this.slide.update(camera, b, fx.grain, grainMoves);
      this.depth.view.visible = fx.depthLayer;
      if (fx.depthLayer) this.depth.update(camera, dt, !fx.reducedMotion);
    }
    this.platelets.update(s);
    this.rigid.update(s, time, z, v, fx);
    const batch = this.batch,
      cytoplasm = this.cytoplasm;
    batch.begin();
    cytoplasm.begin();
    this.amoebas.update(s, cytoplasm, batch, time, dt, fx);
    this.agar.update(s, batch);
    this.bacteria.update(s, batch);
    this.cues.list.prune(time);
    this.cues.write(batch, time, fx.reducedMotion);
    cytoplasm.end();
    batch.end();
    this.swallow.update(time, this.juice);
    this.chemistry.update(s, fx.chemistry);
    this.markers.update(s, camera, dt, fx.reducedMotion);
    const t1 = performance.now();
    this.drawCalls = 0;
    if (pass) {
      // The focal plane's OPL, then its mipmaps (the phase ring's surround reads them).
      this.app.renderer.render({ container: this.world, target: pass.target, clear: true, clearColor: [1, 1, 1, 1] });
      pass.target.source.updateMipmaps();
    }
    this.app.render();
    this.updateMs = t1 - t0;
    this.renderMs = performance.now() - t1;
  }

  /** What the last frame drew of the amoeba rims (`s`: the state it drew), for the inspection API. */
  rimReport(s: StateBuffer): RimReport {
    const p = this.platelets.rimReport();
    return { ...this.amoebas.rimReport(s), platelets: p.platelets, plateletFolds: p.folded, plateletSharpestTurn: p.sharpestTurn };
  }

  /** Compiles the programs the first frame may not have needed (the particle batches', the
   * transmission mesh's) by drawing one of each into a tiny target off the screen, so their first
   * use later does not stall a frame, and loads the imaging modes' code, so the first O
   * switches at once. The session calls it once the first frame is shown: the first frame itself
   * compiles and uploads only what it draws. */
  warmUp(): void {
    void this.loadOpticsCode();
    const probe = new Container();
    for (const stable of [false, true]) {
      const b = new ParticleBatch(this.atlas.texture, stable);
      b.begin();
      b.next(this.atlas.frames.splat);
      b.end();
      probe.addChild(b.view);
    }
    const mesh = new TransmissionMesh(this.atlas.texture);
    mesh.allocate(3, 3);
    mesh.positions.set([0, 0, 1, 0, 0, 1]);
    mesh.indices.set([0, 1, 2]);
    probe.addChild(mesh.mesh);
    const target = RenderTexture.create({ width: 4, height: 4 });
    const drawCalls = this.drawCalls; // the last frame's count, as stats() reports it
    this.app.renderer.render({ container: probe, target });
    this.drawCalls = drawCalls;
    probe.destroy({ children: true });
    target.destroy(true);
  }

  /** Wraps the context's draw entry points to count calls; costs a counter increment each. */
  private countDrawCalls(): void {
    const gl = this.gl();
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
