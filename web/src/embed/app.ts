// One Phago instance in one element: its own wasm module (and memory), WebGL context, UI, input
// listeners and session. Nothing module-level is shared between instances except the constructed
// stylesheet (ui/styles.ts). mount() (mount.ts) wraps this in the public handle; the standalone
// page (main.ts) uses it directly so it can report an error in its snapshot even when start-up fails.
import { GameSound } from '../audio/game_sound';
import type { InputLogDoc } from '../app/input_log';
import { findLevel, parseQualityDoc, AUTO, type QualityDoc } from '../app/quality';
import type { Session, SessionStats } from '../app/session';
import { browserStore, defaultSettings, loadSettings, type Settings } from '../app/settings';
import { takeSnapshot, type Snapshot } from '../app/snapshot';
import { markStartup } from '../app/startup_marks';
import { sceneFor, type LaunchParams, type Mode } from '../app/url_params';
import { loadPhagoCore, wasmAssetUrl, type PhagoCore } from '../core/phago_core';
import { Camera } from '../render/camera';
import { openEarlyView, type EarlyView } from '../render/early_view';
import { DEFAULT_OPTICS, type Optics } from '../render/optics';
import { prepareTextureImages } from '../render/texture_images';
import type { LabActions } from '../ui/lab_panel';
import { Ui } from '../ui/ui';
import { Emitter } from './events';
import { EmbedOptionError } from './options';

export interface AppConfig {
  params: LaunchParams;
  /** Base URL of scenes/ and quality.json (absolute, ending in "/"). */
  assetsUrl: string;
  /** Keys from the window (standalone page) instead of the focused instance. */
  windowKeys?: boolean;
  updateUrl?: boolean;
  /** A bad ?quality= falls back with a notice (the page) instead of failing (embeds). */
  lenientQuality?: boolean;
  /** An error found before start (a bad URL parameter): shown instead of starting. */
  initialError?: unknown;
  /** A problem found before start that does not stop it (an unknown URL parameter): a notice. */
  notice?: string | null;
  /** Start muted (true) or unmuted (false) whatever the saved setting; null/undefined: the setting. */
  muted?: boolean | null;
}

/** The default base of scenes/ and quality.json: next to the library module, or the site's base. */
export function defaultAssetsUrl(): string {
  // (The folder is cut from the URL by hand: Vite would take new URL('./', import.meta.url) for an asset.)
  if (import.meta.env.MODE === 'lib') return import.meta.url.replace(/[^/?#]*([?#].*)?$/, '');
  return new URL(import.meta.env.BASE_URL, document.baseURI).href;
}

export class PhagoApp {
  readonly events = new Emitter();
  readonly ui: Ui;
  /** The instance's sound: one audio context, kept across relaunches, closed on destroy. */
  readonly sound: GameSound;
  readonly ready: Promise<void>;
  error: string | null = null;
  private session: Session | null = null;
  private core: PhagoCore | null = null;
  private destroyed = false;
  /** Relaunches begun so far; only the newest may finish. */
  private launches = 0;
  private readonly idleCamera = new Camera(16);
  private readonly resize: ResizeObserver | null;
  private readonly offFocus: () => void;
  private SessionClass: typeof Session | null = null;
  /** The first scene, fetched with the core rather than after it (taken once by the session). */
  private firstScene: { name: string; text: Promise<string> } | null = null;
  /** The view's canvas and context made while loading, for the first session's renderer. */
  private earlyView: EarlyView | null = null;
  /** What the start screen was asked for before the session existed (it shows while loading). */
  private early: { choice: { mode: Mode; scene: string | null } | null; settings: Partial<Settings>[] } = { choice: null, settings: [] };

  constructor(
    readonly container: HTMLElement,
    readonly config: AppConfig,
  ) {
    this.ui = new Ui(
      {
        choose: (m) => (this.session ? this.session.choose(m) : void (this.early.choice = { mode: m, scene: null })),
        play: (scene) => (this.session ? this.session.play(scene) : void (this.early.choice = { mode: 'game', scene })),
        resume: () => this.session?.resume(),
        restart: () => this.session?.restart(),
        newDish: () => this.session?.newDish(),
        menu: () => this.session?.menu(),
        pause: () => this.session?.pause('user'),
        changeSettings: (p) => (this.session ? this.session.changeSettings(p) : void this.early.settings.push(p)),
        consumeButton: (h) => this.session?.consumeButton(h),
        splitButton: (h) => this.session?.splitButton(h),
        toggleMute: () => this.session?.toggleMute(),
        lab: forwardLab(() => this.session?.lab ?? null),
      },
      container,
    );
    const box = this.ui.box;
    this.sound = new GameSound(box, config.windowKeys ? [box, window] : [box]);
    // A press on the view focuses the instance, so its keys (Q, Esc, …) reach it and no other.
    const focus = () => box.focus({ preventScroll: true });
    box.addEventListener('pointerdown', focus, true);
    this.offFocus = () => box.removeEventListener('pointerdown', focus, true);
    // Pixi's resizeTo listens to the window only; an embedded box also resizes on its own.
    this.resize = typeof ResizeObserver === 'function' ? new ResizeObserver(() => this.session?.resizeView()) : null;
    this.resize?.observe(box);
    const initial = config.initialError;
    if (config.notice && initial === undefined) this.ui.showNotice(config.notice);
    this.ready =
      initial !== undefined ? Promise.reject(initial instanceof Error ? initial : new Error('invalid launch parameters', { cause: initial })) : this.start();
    this.ready.catch((e) => this.fail(e));
  }

  get running(): Session | null {
    return this.session;
  }

  private fail(e: unknown): void {
    if (this.destroyed) return;
    const first = this.error === null;
    this.error = e instanceof Error ? e.message : String(e);
    this.session?.stop();
    this.ui.showFatal(this.error);
    if (first) {
      console.error(e);
      this.events.emit('error', { message: this.error });
    }
  }

  private async fetchText(name: string, what: string): Promise<string> {
    const url = new URL(name, this.config.assetsUrl).href;
    const res = await fetch(url);
    // Static servers with an SPA fallback answer a missing file with index.html and HTTP 200.
    const html = (res.headers.get('content-type') ?? '').includes('text/html');
    if (!res.ok || html) throw new Error(`${what} not found: ${url} answered ${res.ok ? 'with a web page, not JSON' : `HTTP ${res.status}`}`);
    return res.text();
  }

  private async start(): Promise<void> {
    const { params } = this.config;
    if (!webAssemblyAvailable()) {
      throw new Error(
        'This browser cannot run WebAssembly, which Phago needs for its physics. Use a current version of Chrome, Edge, Firefox or Safari, ' +
          'or turn WebAssembly back on if a security setting disabled it, then reload.',
      );
    }
    // Without a mode the start screen is the first thing shown: painted before anything else
    // starts competing for the main thread, then the rest loads behind it.
    const menuFirst = params.mode === null;
    if (menuFirst) {
      this.ui.loading.hide();
      this.showStartScreen();
      await afterPaint();
      if (this.destroyed) return;
    }
    // Requested in the order they are needed: a browser opens at most six connections to one
    // HTTP/1.1 server, so whatever is asked for first is served first. The session chunk (PixiJS
    // and the renderer, the largest script) comes before the world; the scene and quality.json
    // before the world; the renderer's images (about 1.1 MB of baked PNGs, or drawn in a worker)
    // last, since only the renderer's creation waits for them. (The wasm is preloaded from the head.)
    const sessionModule = import('../app/session_module');
    const scene = sceneFor(params, params.mode ?? 'game'); // the scene Session.boot loads first
    this.firstScene = { name: scene, text: this.fetchText(`scenes/${scene}.json`, `scene "${scene}"`) };
    this.firstScene.text.catch(() => {}); // reported when the session asks for it
    const quality = this.fetchText('quality.json', 'quality levels (quality.json)').then(parseQualityDoc);
    const progress = (f: number, label: string) => {
      if (!menuFirst) this.ui.loading.progress(f, label);
    };
    progress(0.02, 'Loading the physics core…');
    const coreLoaded = loadCore((f) => progress(0.02 + 0.73 * f, 'Loading the physics core…'));
    prepareTextureImages(params.seed);
    // The WebGL context while the rest downloads (the main thread waits for it anyway).
    this.earlyView = openEarlyView(this.ui.view);
    const [core, qualityDoc, { Session }] = await Promise.all([coreLoaded, quality, sessionModule]);
    this.SessionClass = Session;
    if (this.destroyed) return;
    this.core = core;
    checkQuality(params, qualityDoc, !!this.config.lenientQuality);
    progress(0.76, 'Loading the dish…');
    const store = browserStore();
    const prefersReduced = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
    const settings = loadSettings(store, defaultSettings(prefersReduced));
    if (typeof this.config.muted === 'boolean') settings.muted = this.config.muted;
    this.session = this.newSession(core, qualityDoc, params, store, settings);
    this.qualityDoc = qualityDoc;
    await this.session.boot(progress);
    if (this.destroyed) return;
    this.ui.loading.hide();
    for (const patch of this.early.settings) this.session.changeSettings(patch);
    const choice = this.early.choice;
    if (choice?.scene) this.session.play(choice.scene);
    else if (choice) this.session.choose(choice.mode);
    this.emitReady();
  }

  /** The start screen before the session exists; its choice is applied once the session runs. */
  private showStartScreen(): void {
    this.ui.start.setTimeLimit(this.config.params.timeLimit);
    this.ui.hud.visible = false;
    this.ui.touch.visible = false;
    this.ui.dialogs.replace(this.ui.start);
    markStartup('start-screen');
  }

  private qualityDoc: QualityDoc | null = null;

  private newSession(
    core: PhagoCore,
    qualityDoc: QualityDoc,
    params: LaunchParams,
    store: ReturnType<typeof browserStore>,
    settings: ReturnType<typeof loadSettings>,
  ): Session {
    const session: Session = new this.SessionClass!({
      core,
      qualityDoc,
      params,
      store,
      settings,
      ui: this.ui,
      host: this.ui.view,
      fetchScene: (name) => this.takeScene(name),
      // A superseded session's late failure is not this instance's.
      fail: (e) => {
        if (!session.isDestroyed) this.fail(e);
      },
      keyTarget: this.config.windowKeys ? window : this.ui.box,
      updateUrl: !!this.config.updateUrl,
      sound: this.sound,
      emit: (type, detail) => this.events.emit(type, detail as never),
      view: this.earlyView,
      notice: this.config.notice,
    });
    this.earlyView = null;
    return session;
  }

  private takeScene(name: string): Promise<string> {
    const first = this.firstScene;
    this.firstScene = null;
    return first?.name === name ? first.text : this.fetchText(`scenes/${name}.json`, `scene "${name}"`);
  }

  private emitReady(): void {
    const s = this.snapshot();
    this.events.emit('ready', { mode: this.config.params.mode, scene: s.scene, seed: s.seed, quality: s.quality, timeLimit: this.config.params.timeLimit });
  }

  /** A fresh session (new world and renderer, same wasm module) with new launch parameters.
   * Relaunches do not overlap: a later one (or destroy()) supersedes one still booting, which
   * then rejects and leaves nothing behind; the last one wins. A relaunch that succeeds clears
   * the error of one that failed. */
  async relaunch(params: LaunchParams): Promise<void> {
    const launch = ++this.launches;
    const current = () => {
      if (this.destroyed) throw new Error('this Phago instance was destroyed');
      if (launch !== this.launches) throw new Error('this restart was superseded by a later one');
    };
    current();
    await this.ready;
    current();
    const core = this.core!,
      doc = this.qualityDoc!;
    checkQuality(params, doc, !!this.config.lenientQuality);
    const old = this.session!;
    const settings = old.currentSettings;
    old.destroy();
    this.config.params = params;
    this.config.notice = null; // the page's URL is no longer what runs
    this.error = null;
    this.ui.hideFatal();
    this.ui.dialogs.replace(null);
    const session = (this.session = this.newSession(core, doc, params, browserStore(), settings));
    try {
      await session.boot(() => {});
    } catch (e) {
      current();
      this.fail(e);
      throw e;
    }
    current();
    this.emitReady();
  }

  snapshot(): Snapshot {
    const params = this.config.params;
    return this.session
      ? this.session.snapshot(this.error)
      : takeSnapshot({
          state: null,
          camera: this.idleCamera,
          error: this.error,
          notice: this.config.notice ?? null,
          mode: params?.mode ?? 'simulation',
          appState: 'menu',
          score: 0,
          timeLeft: null,
          timeLimit: null,
          best: null,
          seed: params?.seed ?? 1,
          scene: null,
          hashAtStart: null,
          quality: null,
          qualityAuto: false,
          hints: false,
          optics: params?.optics ?? DEFAULT_OPTICS,
        });
  }

  stats(): SessionStats | null {
    return this.session?.stats() ?? null;
  }

  inputLog(): InputLogDoc | null {
    return this.session?.inputLog() ?? null;
  }

  get isDestroyed(): boolean {
    return this.destroyed;
  }

  /** Mutes or unmutes the sound (the same setting as M and the speaker button). */
  /** A split tap: pressed and released, so the next step sees it turn on once. */
  split(): void {
    this.session?.splitButton(true);
    this.session?.splitButton(false);
  }

  setMuted(muted: boolean): void {
    this.config.muted = muted;
    this.session?.changeSettings({ muted });
  }

  /** Switches the imaging mode (the same setting as O and the settings panel). */
  setOptics(optics: Optics): void {
    if (this.session) this.session.changeSettings({ optics });
    else this.early.settings.push({ optics });
  }

  /** Frees the session (world, renderer, WebGL context, canvas, listeners), drops the wasm module
   * and removes the instance's DOM from the container. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.session?.destroy();
    this.session = null;
    this.sound.destroy();
    this.core = null;
    this.qualityDoc = null;
    this.resize?.disconnect();
    this.offFocus();
    this.ui.remove();
    this.events.clear();
  }
}

function checkQuality(params: LaunchParams, doc: QualityDoc, lenient: boolean): void {
  const q = params.quality;
  if (lenient || q === null || q === AUTO || findLevel(doc, q)) return;
  throw new EmbedOptionError(`invalid Phago option quality=${JSON.stringify(q)}: the levels are ${[AUTO, ...doc.levels.map((l) => l.name)].join(', ')}`);
}

/** Resolves once the page has shown its first content (the first contentful paint, reported when
 * it is presented: index.html's start screen) and then one more frame: at once in a hidden tab,
 * where frames do not come, and after a second at most. A wait of one animation frame was not
 * enough on a busy machine: the WebGL context made next starved the presentation of the start
 * screen (software GL shares the display compositor's thread). */
function afterPaint(): Promise<void> {
  if (typeof document !== 'undefined' && document.visibilityState === 'hidden') return Promise.resolve();
  return new Promise((resolve) => {
    let observer: PerformanceObserver | null = null;
    const done = () => {
      clearTimeout(timer);
      observer?.disconnect();
      resolve();
    };
    const timer = setTimeout(done, 1000);
    const nextFrame = () => requestAnimationFrame(() => setTimeout(done, 0));
    try {
      observer = new PerformanceObserver((list) => {
        if (list.getEntriesByName('first-contentful-paint').length > 0) nextFrame();
      });
      observer.observe({ type: 'paint', buffered: true });
    } catch {
      nextFrame();
    }
  });
}

function webAssemblyAvailable(): boolean {
  return typeof WebAssembly === 'object' && typeof WebAssembly.instantiate === 'function' && typeof WebAssembly.Module === 'function';
}

/** Fetches the .wasm, compiling it while it downloads (with download progress), then
 * instantiates a new core (its own module and memory). */
async function loadCore(progress: (f: number) => void): Promise<PhagoCore> {
  const url = wasmAssetUrl();
  if (!url || typeof ReadableStream === 'undefined') return loadPhagoCore();
  const res = await fetch(url);
  if (!res.ok || !res.body) throw new Error(`the physics core (${url}) could not be loaded: HTTP ${res.status}`);
  const total = Number(res.headers.get('content-length') ?? 0);
  let received = 0;
  const counted = res.body.pipeThrough(
    new TransformStream<Uint8Array, Uint8Array>({
      transform(chunk, out) {
        received += chunk.length;
        if (total > 0) progress(Math.min(1, received / total));
        out.enqueue(chunk);
      },
      flush() {
        progress(1);
        markStartup('wasm-fetched');
      },
    }),
  );
  // A Response of our own: servers that send the wasm with another content type still work.
  const streamed = new Response(counted, { headers: { 'content-type': 'application/wasm' } });
  const wasmModule =
    typeof WebAssembly.compileStreaming === 'function' ? await WebAssembly.compileStreaming(streamed) : await WebAssembly.compile(await streamed.arrayBuffer());
  const core = await loadPhagoCore({ wasmModule });
  markStartup('core-ready');
  return core;
}

/** The lab's toolbar actions, forwarded to whichever session runs when they happen. */
function forwardLab(lab: () => LabActions | null): LabActions {
  return {
    tool: (t) => lab()?.tool(t),
    togglePause: () => lab()?.togglePause(),
    step: () => lab()?.step(),
    realTime: (on) => lab()?.realTime(on),
    closeCard: () => lab()?.closeCard(),
    nextObject: () => lab()?.nextObject(),
    trackSelected: () => lab()?.trackSelected(),
    stopTrack: () => lab()?.stopTrack(),
    downloadCsv: () => lab()?.downloadCsv(),
  };
}
