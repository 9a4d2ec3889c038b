// The page's session: which mode is played and in which state (menu → playing ⇄ paused → over),
// the world's life (created from the scene and seed, destroyed and re-created for a fresh round),
// the game round's rules, quality levels (fixed or auto), settings, pause on hidden/blur, and
// the renderer's game hints. The frame loop runs the frames; the UI only displays and forwards.
import type { PhagoCore, PhagoWorld } from '../core/phago_core';
import type { StateBuffer } from '../core/state_buffer';
import { InputController } from '../input/input_controller';
import type { KeyCommand } from '../input/key_map';
import { Camera } from '../render/camera';
import { SceneRenderer } from '../render/scene_renderer';
import type { Ui, UiActions } from '../ui/ui';
import type { PauseReason } from '../ui/pause_menu';
import { FrameLoop, type FrameHooks, type FrameTimings } from './frame_loop';
import { GameRound } from './game_rules';
import { AUTO, AutoQuality, findLevel, levelJson, resolveQualityChoice, type QualityDoc, type QualityLevel } from './quality';
import { loadBest, recordBest, saveSettings, type KeyValueStore, type Settings } from './settings';
import { InputLog, type InputLogDoc } from './input_log';
import { stateHash, stateHashValue, takeSnapshot, type AppState, type Snapshot } from './snapshot';
import { markStartup } from './startup_marks';
import * as F from './state_fields';
import { sceneFor, type LaunchParams, type Mode } from './url_params';

/** The initial view: this many world units across the canvas's shorter side. */
const INITIAL_VIEW_SPAN = 55;
/** Amoeba flags (docs/state-buffer.md). */
const FLAG_CONSUMING = 4;
const FLAG_SWALLOWING = 8;

export interface SessionDeps {
  core: PhagoCore;
  qualityDoc: QualityDoc;
  params: LaunchParams;
  ui: Ui;
  host: HTMLElement;
  store: KeyValueStore | null;
  settings: Settings;
  fetchScene(name: string): Promise<string>;
  /** Shows a fatal error (the page stops). */
  fail(error: unknown): void;
  /** Where one-shot and held keys are read: the window on the standalone page, the instance's
   * focusable box when embedded (web/src/embed). */
  keyTarget?: EventTarget;
  /** Receives the session's events (web/src/embed/events.ts documents the payloads). */
  emit?(type: 'score' | 'consume' | 'gameover', detail: object): void;
  /** Whether "New dish" writes the new seed into the page's URL (the standalone page only). */
  updateUrl?: boolean;
}

export type SessionStats = FrameTimings & {
  drawCalls: number;
  quality: string;
  qualityAuto: boolean;
  /** wasm memory in bytes, for leak checks. */
  wasmBytes: number;
};

export class Session implements UiActions {
  readonly camera = new Camera(16);
  mode: Mode;
  state: AppState = 'menu';
  notice: string | null = null;
  private world: PhagoWorld | null = null;
  private loop: FrameLoop | null = null;
  private renderer: SceneRenderer | null = null;
  private input: InputController | null = null;
  private sceneName: string | null = null;
  private sceneText = '';
  private seed: number;
  private round: GameRound | null = null;
  private best = 0;
  private hashAtStart: string | null = null;
  private settings: Settings;
  private qualityChoice: string;
  private level: QualityLevel;
  private auto: AutoQuality | null = null;
  private touchUsed = false;
  private hintsOn = false;
  private moved = false;
  private busy = false;
  private initialZoom = 16;
  private destroyed = false;
  private readonly unlisten: (() => void)[] = [];
  private readonly ui: Ui;
  private readonly d: SessionDeps;

  constructor(deps: SessionDeps) {
    this.d = deps;
    this.ui = deps.ui;
    this.seed = deps.params.seed;
    this.mode = deps.params.mode ?? 'simulation';
    this.settings = { ...deps.settings };
    const q = resolveQualityChoice(deps.params.quality, this.settings.quality, deps.qualityDoc);
    this.qualityChoice = q.choice;
    if (q.notice) {
      this.notice = q.notice;
      this.ui.showNotice(q.notice);
    }
    this.level = findLevel(deps.qualityDoc, q.choice) ?? findLevel(deps.qualityDoc, deps.qualityDoc.default)!;
    if (q.choice === AUTO) this.auto = this.newAuto();
    this.touchUsed = typeof matchMedia === 'function' && matchMedia('(pointer: coarse)').matches;
  }

  // ---- start-up --------------------------------------------------------------------------------

  /** Loads the scene of the first mode, builds the world and the view, starts the frame loop. */
  async boot(progress: (fraction: number, label: string) => void): Promise<void> {
    const { params } = this.d;
    progress(0.8, 'Loading the dish…');
    await this.loadScene(sceneFor(params, params.mode ?? 'game'));
    progress(0.88, 'Building the world…');
    this.world = this.buildWorld(this.seed);
    markStartup('world-created');
    const s = this.world.state();
    progress(0.94, 'Preparing the microscope…');
    this.renderer = await SceneRenderer.create({
      host: this.d.host,
      seed: this.seed,
      backgroundCount: backgroundCount(this.sceneText),
      bounds: { minX: s.boundsMinX, minY: s.boundsMinY, maxX: s.boundsMaxX, maxY: s.boundsMaxY },
    });
    markStartup('renderer-created');
    const r = this.renderer;
    this.camera.setViewport(r.width, r.height);
    this.initialZoom = this.camera.clampZoom(Math.min(r.width, r.height) / INITIAL_VIEW_SPAN);
    this.centreCamera(s);
    const input = (this.input = new InputController(r.canvas, this.d.keyTarget ?? window));
    input.onCommand = (c) => this.command(c);
    input.onTouchSeen = () => this.sawTouch();
    this.loop = new FrameLoop(this.world, input, this.camera, r, this.hooks(), (e) => this.d.fail(e));
    this.applySettings();
    this.listenForAutoPause();
    this.loop.start();
    progress(1, 'Ready');
    if (params.mode) await this.begin(params.mode);
    else this.showMenu();
  }

  private async loadScene(name: string): Promise<void> {
    if (name === this.sceneName) return;
    this.sceneText = await this.d.fetchScene(name);
    this.sceneName = name;
  }

  /** A fresh world from the scene text and `seed`, at the active quality level, stepped to frame 0. */
  private buildWorld(seed: number): PhagoWorld {
    const w = this.d.core.createWorld(this.sceneText, seed);
    w.recorder = new InputLog(this.sceneName ?? '', seed);
    try {
      w.setQuality(levelJson(this.level));
      w.step(0);
      this.hashAtStart = stateHash(w.state());
    } catch (e) {
      w.destroy();
      throw e;
    }
    return w;
  }

  /** Destroys the current world and puts a fresh one from `seed` in its place. */
  private replaceWorld(seed: number): void {
    const fresh = this.buildWorld(seed);
    const old = this.world;
    this.world = fresh;
    this.seed = seed;
    this.loop?.setWorld(fresh);
    old?.destroy();
    this.camera.targetZoom = this.camera.zoom = this.initialZoom;
    this.centreCamera(fresh.state());
  }

  /** Puts the camera over the player before the first step, so the first view rectangle (and so
   * the level of detail) is the same in every fresh round of the same seed. */
  private centreCamera(s: StateBuffer): void {
    const c = this.camera;
    c.targetZoom = c.zoom = this.initialZoom;
    const p = F.playerIndex(s);
    if (p >= 0) c.snap(s.amoebaCentroidX(p), s.amoebaCentroidY(p));
    c.keepInside(s.boundsMinX, s.boundsMinY, s.boundsMaxX, s.boundsMaxY, 6);
  }

  // ---- modes and states --------------------------------------------------------------------------

  showMenu(): void {
    this.state = 'menu';
    this.round = null;
    this.input?.releaseAll();
    this.ui.start.setTimeLimit(this.d.params.timeLimit);
    this.ui.hud.visible = false;
    this.ui.touch.visible = false;
    this.ui.simulationHelp = false;
    this.ui.dialogs.replace(this.ui.start);
    this.applyHints();
  }

  /** Starts `mode` with a fresh world at frame 0 (reusing the current one if it is still fresh). */
  async begin(mode: Mode): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    try {
      const scene = sceneFor(this.d.params, mode);
      if (scene !== this.sceneName) {
        await this.loadScene(scene);
        this.replaceWorld(this.seed);
      } else if (!this.world || this.world.state().frame > 0) {
        this.replaceWorld(this.seed);
      }
      this.mode = mode;
      this.startPlaying();
    } catch (e) {
      this.d.fail(e);
    } finally {
      this.busy = false;
    }
  }

  private startPlaying(): void {
    const mode = this.mode;
    this.round = mode === 'game' ? new GameRound(this.d.params.timeLimit) : null;
    this.best = mode === 'game' ? loadBest(this.d.store, this.sceneName ?? '', this.d.params.timeLimit) : 0;
    this.moved = false;
    const hud = this.ui.hud;
    hud.setMode(mode);
    hud.update(0, this.round?.timeLimit ?? 0, this.best);
    hud.setTip(mode === 'game' ? this.tip(this.loop!.latest) : '');
    hud.visible = true;
    this.ui.touch.visible = this.touchUsed;
    this.ui.simulationHelp = mode === 'simulation' && !this.touchUsed;
    this.ui.dialogs.replace(null);
    this.state = 'playing';
    this.input?.releaseAll();
    this.loop?.resetClock();
    this.applyHints();
  }

  pause(reason: PauseReason = 'user'): void {
    if (this.state !== 'playing') return;
    this.state = 'paused';
    // Rewrite the buffer without stepping: the events of the last call have been read, and a
    // paused world's state (and hash) then holds the physics only, however the steps were grouped.
    this.world?.step(0);
    this.loop?.refresh();
    this.input?.releaseAll();
    this.ui.pause.configure(this.mode, reason);
    this.ui.dialogs.replace(this.ui.pause);
  }

  resume(): void {
    if (this.state !== 'paused') return;
    this.ui.dialogs.replace(null);
    this.state = 'playing';
    this.input?.releaseAll();
    this.loop?.resetClock();
  }

  /** A fresh round (or a fresh sandbox) from the same seed: same seed, same world. */
  restart(): void {
    if (this.busy) return;
    try {
      this.replaceWorld(this.seed);
      this.startPlaying();
    } catch (e) {
      this.d.fail(e);
    }
  }

  /** A fresh round in a new dish: a random seed (a few tries, since a crowded scene may not fit
   * every seed), written into the URL so a reload gives the same dish. */
  newDish(): void {
    if (this.busy) return;
    let lastError: unknown = null;
    for (let attempt = 0; attempt < 8; attempt++) {
      const seed = randomSeed();
      try {
        this.replaceWorld(seed);
        if (this.d.updateUrl) {
          const url = new URL(location.href);
          url.searchParams.set('seed', String(seed));
          history.replaceState(history.state, '', url);
        }
        this.startPlaying();
        return;
      } catch (e) {
        lastError = e;
      }
    }
    this.d.fail(lastError);
  }

  menu(): void {
    this.showMenu();
  }

  choose(mode: Mode): void {
    void this.begin(mode);
  }

  private endRound(): void {
    const round = this.round;
    if (!round || this.state === 'over') return;
    this.state = 'over';
    this.input?.releaseAll();
    const before = this.best;
    this.best = recordBest(this.d.store, this.sceneName ?? '', round.timeLimit, round.score);
    this.ui.hud.update(round.score, 0, this.best);
    this.ui.hud.setTip('');
    this.ui.over.show(round.summary(), this.best, round.score > before, this.seed, this.touchUsed ? 'EAT' : 'Q');
    this.ui.dialogs.replace(this.ui.over);
    this.d.emit?.('gameover', { ...round.summary(), best: this.best, newBest: round.score > before, seed: this.seed, scene: this.sceneName });
  }

  private command(c: KeyCommand): void {
    const dialogs = this.ui.dialogs;
    if (c === 'pause') {
      if (dialogs.top?.sub) dialogs.pop();
      else if (this.state === 'playing') this.pause('user');
      else if (this.state === 'paused') this.resume();
    } else if (c === 'fps') {
      this.changeSettings({ showFps: !this.settings.showFps });
    } else if (c === 'help') {
      if (dialogs.top === this.ui.help) dialogs.pop();
      else {
        if (this.state === 'playing') this.pause('user');
        dialogs.push(this.ui.help);
      }
    }
  }

  private listenForAutoPause(): void {
    // The game pauses itself when the player cannot see it; the sandbox simply runs on (a hidden
    // tab gets no animation frames, so it stops anyway and drops the backlog).
    const hidden = () => {
      if (document.visibilityState === 'hidden' && this.mode === 'game') this.pause('hidden');
    };
    const blur = () => {
      if (this.mode === 'game') this.pause('blur');
    };
    document.addEventListener('visibilitychange', hidden);
    window.addEventListener('blur', blur);
    this.unlisten.push(() => document.removeEventListener('visibilitychange', hidden), () => window.removeEventListener('blur', blur));
  }

  private sawTouch(): void {
    if (this.touchUsed) return;
    this.touchUsed = true;
    if (this.state === 'playing' || this.state === 'paused') this.ui.touch.visible = true;
    this.ui.simulationHelp = false;
    this.applyHints();
  }

  consumeButton(held: boolean): void {
    this.input?.setConsumeButton(held);
  }

  // ---- settings and quality ------------------------------------------------------------------------

  changeSettings(patch: Partial<Settings>): void {
    this.settings = { ...this.settings, ...patch };
    if (patch.quality !== undefined && patch.quality !== null) this.setQualityChoice(patch.quality);
    saveSettings(this.d.store, this.settings);
    this.applySettings();
  }

  private applySettings(): void {
    const s = this.settings;
    this.ui.box.classList.toggle('reduced-motion', s.reducedMotion);
    this.ui.fps.visible = s.showFps;
    this.renderer?.setEffects({ blur: s.effects, depthLayer: s.effects, grain: s.effects, reducedMotion: s.reducedMotion });
    this.ui.settings.update(s, this.d.qualityDoc, this.qualityChoice, this.level.name);
  }

  private setQualityChoice(choice: string): void {
    const doc = this.d.qualityDoc;
    if (choice === AUTO) {
      this.qualityChoice = AUTO;
      this.auto = this.newAuto();
      return;
    }
    const level = findLevel(doc, choice);
    if (!level) return;
    this.qualityChoice = choice;
    this.auto = null;
    this.applyLevel(level);
  }

  private newAuto(): AutoQuality {
    const names = this.d.qualityDoc.levels.map((l) => l.name);
    return new AutoQuality(names.length, Math.max(0, names.indexOf(this.level.name)));
  }

  /** Re-parameterises the running world in place (nothing is lost). */
  private applyLevel(level: QualityLevel): void {
    if (level === this.level) return;
    this.world?.setQuality(levelJson(level));
    this.level = level;
    this.loop?.refresh();
    // A world still at frame 0 (behind the start screen) starts from the re-parameterised state.
    if (this.world && this.world.state().frame === 0) this.hashAtStart = stateHash(this.world.state());
    this.ui.settings.update(this.settings, this.d.qualityDoc, this.qualityChoice, level.name);
  }

  // ---- frames ------------------------------------------------------------------------------------

  private hooks(): FrameHooks {
    return {
      running: () => this.state === 'playing',
      // Score pop-ups finish and the background drifts on behind menus; a paused view holds still.
      ambient: () => this.state !== 'paused',
      stepLimit: (s) => (this.round ? this.round.stepsLeft(s.time, s.timeStep) : Infinity),
      afterStep: (s, steps, stepMs, wallMs) => this.afterStep(s, steps, stepMs, wallMs),
      afterFrame: (s, now) => this.afterFrame(s, now),
    };
  }

  private afterStep(s: StateBuffer, steps: number, stepMs: number, wallMs: number): void {
    if (this.input?.move) this.moved = true;
    if (steps > 0) {
      this.readEvents(s);
      if (this.auto) {
        const next = this.auto.sample(stepMs, steps * s.timeStep * 1000, wallMs);
        if (next !== null) this.applyLevel(this.d.qualityDoc.levels[next]!);
      }
    }
    const round = this.round;
    if (round) {
      this.ui.hud.update(round.score, round.timeLeft(s.time), this.best);
      this.ui.hud.setTip(this.tip(s));
      if (round.isOver(s.time)) this.endRound();
    }
  }

  private afterFrame(s: StateBuffer, now: number): void {
    this.ui.fps.update(
      {
        timings: this.loop!.timings,
        quality: this.level.name,
        auto: this.auto !== null,
        bodies: s.dynamicBodies,
        particles: s.particlesInWorld,
        drawCalls: this.renderer?.drawCalls ?? 0,
      },
      now,
    );
  }

  /** Consumption events of the player's cell score (game) and show their gain. */
  private readEvents(s: StateBuffer): void {
    const p = F.playerIndex(s);
    if (p < 0 || !this.round) return;
    const id = s.amoebaId(p);
    for (let i = 0; i < s.eventCount; i++) {
      if (s.eventType(i) !== F.EVENT_CONSUMED || F.eventCell(s, i) !== id) continue;
      const points = this.round.consume(F.eventKind(s, i), F.eventSize(s, i));
      if (points <= 0) continue;
      this.ui.hud.flashGain(points);
      this.d.emit?.('consume', { kind: F.eventKind(s, i), size: F.eventSize(s, i), points, score: this.round.score, x: s.eventX(i), y: s.eventY(i) });
      this.d.emit?.('score', { score: this.round.score, points });
      this.renderer?.showScoreGain(s.eventX(i), s.eventY(i), points);
    }
  }

  private applyHints(): void {
    // Thesis B.1: the simulation mode has "no hints".
    const on = (this.hintsOn = this.mode === 'game' && this.state !== 'menu');
    this.renderer?.setHints({ absorbableArrows: on, consumeMarker: on, consumeKeyLabel: this.touchUsed ? 'hold EAT' : 'hold Q' });
  }

  /** One short line of advice for a newcomer, from what is happening now. */
  private tip(s: StateBuffer): string {
    const p = F.playerIndex(s);
    if (p < 0) return '';
    const key = this.touchUsed ? 'EAT' : 'Q';
    const flags = s.amoebaFlags(p);
    const agar = F.agarInside(s, p), rigid = F.rigidInside(s, p);
    if (flags & FLAG_CONSUMING && agar + rigid > 0) return `Digesting… keep holding ${key}`;
    if (flags & FLAG_SWALLOWING) return 'Swallowing the cell…';
    if (agar + rigid > 0) {
      const what = [agar > 0 ? `${agar} agar` : '', rigid > 0 ? `${rigid} cell` : ''].filter(Boolean).join(' + ');
      return `${what} inside: hold ${key} to digest for points`;
    }
    if (!this.moved) return this.touchUsed ? 'Touch and hold where your cell should crawl' : 'Hold the mouse button where your cell should crawl';
    if (this.absorbableInView(s)) return 'Green arrow: small enough to swallow. Push into it';
    return 'Push into the dark dots (agar) to swallow them';
  }

  /** Whether a rigid cell the player could absorb now is on screen (with its green arrow). */
  private absorbableInView(s: StateBuffer): boolean {
    const c = this.camera, hw = c.width / 2 / c.zoom, hh = c.height / 2 / c.zoom;
    for (let i = 0; i < s.softBodyCount; i++) {
      if (s.softBodyKind(i) !== F.SOFT_BODY_RIGID_CELL || !(F.softBodyFlags(s, i) & F.SOFT_FLAG_ABSORBABLE)) continue;
      if (Math.abs(s.softBodyKernelX(i) - c.x) < hw && Math.abs(s.softBodyKernelY(i) - c.y) < hh) return true;
    }
    return false;
  }

  // ---- inspection --------------------------------------------------------------------------------

  snapshot(error: string | null): Snapshot {
    const s = this.loop?.latest ?? null;
    const game = this.mode === 'game' && this.state !== 'menu';
    return takeSnapshot({
      state: s,
      camera: this.camera,
      error,
      notice: this.notice,
      mode: this.mode,
      appState: this.state,
      score: this.round?.score ?? 0,
      timeLeft: game && this.round && s ? this.round.timeLeft(s.time) : null,
      timeLimit: game ? this.d.params.timeLimit : null,
      best: game ? this.best : null,
      seed: this.seed,
      scene: this.sceneName,
      hashAtStart: this.hashAtStart,
      quality: this.level.name,
      qualityAuto: this.auto !== null,
      hints: this.hintsOn,
    });
  }

  /** The input log of the current world since it was created (docs/replay.md). */
  inputLog(): InputLogDoc | null {
    const w = this.world;
    if (!w || !(w.recorder instanceof InputLog)) return null;
    return w.recorder.toJSON({ step: w.steps, hash: stateHashValue(w.state()) });
  }

  stats(): SessionStats | null {
    if (!this.loop || !this.renderer) return null;
    return {
      ...this.loop.timings,
      drawCalls: this.renderer.drawCalls,
      quality: this.level.name,
      qualityAuto: this.auto !== null,
      wasmBytes: this.d.core.memoryBytes(),
    };
  }

  /** Stops the frame loop (after a fatal error). */
  stop(): void {
    this.loop?.stop();
  }

  /** Frees everything the session made: the frame loop, input and page listeners, the world in
   * the wasm heap, the renderer (Pixi, its textures, the WebGL context) and the canvas. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.loop?.stop();
    this.loop = null;
    this.input?.dispose();
    this.input = null;
    for (const off of this.unlisten.splice(0)) off();
    try {
      this.world?.destroy();
    } catch {
      // a core that failed mid-step may refuse; its memory goes with the module
    }
    this.world = null;
    const r = this.renderer;
    this.renderer = null;
    if (r) destroyRenderer(r);
    this.round = null;
  }

  get isDestroyed(): boolean {
    return this.destroyed;
  }

  get currentSettings(): Settings {
    return { ...this.settings };
  }

  /** Re-sizes the canvas to its host (an embedded box resizes without a window resize). */
  resizeView(): void {
    (this.renderer?.app as unknown as { resize?: () => void } | undefined)?.resize?.();
  }
}

/** Pixi's destroy (scene, textures, the canvas) and then the WebGL context itself, which a
 * browser otherwise keeps until the canvas is garbage-collected (and caps at ~16 per page). */
function destroyRenderer(r: SceneRenderer): void {
  const canvas = r.canvas;
  const gl = (r.app.renderer as unknown as { gl?: WebGLRenderingContext }).gl ?? null;
  try {
    r.app.destroy({ removeView: true }, { children: true, texture: true, textureSource: true });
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

/** The one field the front end reads from the scene itself (the core validates the rest). */
export function backgroundCount(sceneText: string): number {
  try {
    const scene = JSON.parse(sceneText) as { background?: { count?: unknown } };
    const count = scene.background?.count;
    return typeof count === 'number' && Number.isFinite(count) && count > 0 ? Math.min(500, Math.floor(count)) : 0;
  } catch {
    return 0;
  }
}

function randomSeed(): number {
  const a = new Uint32Array(1);
  crypto.getRandomValues(a);
  return a[0]!;
}
