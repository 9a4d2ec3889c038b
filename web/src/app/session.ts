// The page's session: which mode is played and in which state (menu → playing ⇄ paused → over),
// and the renderer's game hints. Its parts: the world's life (world_life.ts), the round and its
// score and tips (round.ts), the lab's tools (lab_mode.ts), the settings (session_settings.ts),
// the quality level (quality_control.ts) and pausing when the page is hidden (auto_pause.ts). The frame loop runs the frames; the UI only displays and forwards.
// The instance's sound (web/src/audio) hears every running frame here, and only reads it.
import type { GameSound } from '../audio/game_sound';
import type { AudioState } from '../audio/sound_engine';
import type { PhagoCore } from '../core/phago_core';
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag, EventType, Remodel } from '../core/state_layout';
import { InputController } from '../input/input_controller';
import type { KeyCommand } from '../input/key_map';
import { Camera } from '../render/camera';
import type { EarlyView } from '../render/early_view';
import { nextOptics } from '../render/optics';
import { SceneRenderer } from '../render/scene_renderer';
import type { LabActions } from '../ui/lab_panel';
import type { Ui, UiActions } from '../ui/ui';
import { swallowVibration } from '../ui/juice';
import { touchFirst } from '../ui/start_screen_view';
import type { PauseReason } from '../ui/pause_menu';
import { applySettings } from './apply_settings';
import { listenForAutoPause } from './auto_pause';
import { FrameLoop, type FrameHooks, type FrameTimings } from './frame_loop';
import { LabMode } from './lab_mode';
import { readMicroscope, type Microscope } from './microscope';
import type { InputLogDoc } from './input_log';
import type { QualityDoc, QualityLevel } from './quality';
import { QualityControl } from './quality_control';
import { sceneProgress } from './challenge';
import { Round, type TipInputs } from './round';
import { saveSettings, type KeyValueStore, type Settings } from './settings';
import { takeSnapshot, type AppState, type MicroscopeReport, type Snapshot } from './snapshot';
import { markStartup } from './startup_marks';
import { sceneSplitRules, splitRefusal } from './split_hint';
import * as F from './state_fields';
import { sceneFor, type LaunchParams, type Mode } from './url_params';
import { WorldLife, backgroundCount } from './world_life';

/** The initial view: this many world units across the canvas's shorter side. */
const INITIAL_VIEW_SPAN = 55;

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
  /** The instance's sound (it outlives a relaunch's session: one audio context per instance). */
  sound?: GameSound;
  /** The view's canvas and context if the page made them while loading (the first session only). */
  view?: EarlyView | null;
  /** A problem of the page's launch that does not stop it (an unknown URL parameter), or null. */
  notice?: string | null;
}

export type SessionStats = FrameTimings & {
  drawCalls: number;
  quality: string;
  qualityAuto: boolean;
  /** wasm memory in bytes, for leak checks. */
  wasmBytes: number;
  /** The audio context: 'none' before the first gesture, 'unavailable' without Web Audio. */
  audio: AudioState;
  muted: boolean;
  /** Sounds scheduled since the instance began, by cue (and 'digest' tones started). */
  sounds: Record<string, number>;
};

export class Session implements UiActions {
  readonly camera = new Camera(16);
  mode: Mode;
  state: AppState = 'menu';
  private readonly life: WorldLife;
  private readonly quality: QualityControl;
  private loop: FrameLoop | null = null;
  private renderer: SceneRenderer | null = null;
  private input: InputController | null = null;
  private round: Round | null = null;
  private settings: Settings;
  private touchUsed = false;
  private hintsOn = false;
  private busy = false;
  private initialZoom = 16;
  private destroyed = false;
  /** Whether the renderer's remaining programs were compiled (once, after the first frame). */
  private warmed = false;
  private readonly unlisten: (() => void)[] = [];
  private readonly ui: Ui;
  private readonly d: SessionDeps;
  /** The lab's tools while the lab mode runs (docs/lab.md). */
  private readonly labMode: LabMode;
  /** What the lab's toolbar and card do (UiActions.lab forwards here). */
  readonly lab: LabActions;
  /** The current scene's microscope block, and the scene text it was read from. */
  private scope: { text: string; microscope: Microscope } | null = null;

  constructor(deps: SessionDeps) {
    this.d = deps;
    this.ui = deps.ui;
    this.mode = deps.params.mode ?? 'simulation';
    this.settings = { ...deps.settings };
    // ?optics= (or the embed option) picks the imaging mode over the remembered one.
    if (deps.params.optics) this.settings.optics = deps.params.optics;
    this.life = new WorldLife(deps.core, (name) => deps.fetchScene(name), deps.params.seed);
    this.quality = new QualityControl(deps.qualityDoc, deps.params.quality, this.settings.quality, (level) => this.applyLevel(level));
    if (this.notice) this.ui.showNotice(this.notice);
    this.touchUsed = touchFirst();
    this.labMode = new LabMode({
      ui: this.ui,
      camera: this.camera,
      playing: () => this.state === 'playing',
      paused: () => this.state === 'paused',
      inLab: () => !this.destroyed && this.mode === 'lab' && this.state !== 'menu',
      holdStill: () => this.holdStill(),
      resume: () => this.resume(),
      loop: () => this.loop,
      canvas: () => this.renderer?.canvas ?? null,
      input: () => this.input,
      microscope: () => this.microscope(),
      experiment: deps.params.experiment,
      seed: () => this.life.seed,
    });
    this.lab = this.labMode.actions;
  }

  /** What the notice line says of the launch: an unknown URL parameter, an unknown ?quality=. */
  get notice(): string | null {
    return [this.d.notice, this.quality.notice].filter(Boolean).join(' ') || null;
  }

  // ---- start-up --------------------------------------------------------------------------------

  /** Loads the scene of the first mode, builds the world and the view, starts the frame loop. */
  async boot(progress: (fraction: number, label: string) => void): Promise<void> {
    const { params } = this.d;
    const life = this.life;
    progress(0.8, 'Loading the dish…');
    await life.loadScene(sceneFor(params, params.mode ?? 'game'));
    // After every await: a session destroyed meanwhile (a later restart, the page's destroy())
    // stops here and leaves nothing behind.
    if (this.destroyed) return;
    progress(0.88, 'Building the world…');
    const world = life.replace(life.seed, this.quality.level);
    const s = world.state();
    markStartup('world-created');
    progress(0.94, 'Preparing the microscope…');
    const r = await SceneRenderer.create({
      host: this.d.host,
      seed: life.seed,
      backgroundCount: backgroundCount(life.sceneText),
      bounds: { minX: s.boundsMinX, minY: s.boundsMinY, maxX: s.boundsMaxX, maxY: s.boundsMaxY },
      optics: this.settings.optics,
      view: this.d.view,
    });
    if (this.destroyed) {
      r.destroy();
      return;
    }
    markStartup('renderer-created');
    this.renderer = r;
    this.camera.setViewport(r.width, r.height);
    this.initialZoom = this.camera.clampZoom(Math.min(r.width, r.height) / INITIAL_VIEW_SPAN);
    this.centreCamera(s);
    const input = (this.input = new InputController(r.canvas, this.d.keyTarget ?? window));
    input.onCommand = (c) => this.command(c);
    input.onTouchSeen = () => this.sawTouch();
    input.onSplitPress = () => this.explainSplit();
    this.loop = new FrameLoop(world, input, this.camera, r, this.hooks(), (e) => this.d.fail(e));
    this.applySettings();
    this.unlisten.push(
      listenForAutoPause((reason) => {
        // The game pauses itself when the player cannot see it; the sandbox simply runs on (a
        // hidden tab gets no animation frames, so it stops anyway and drops the backlog).
        if (this.mode === 'game') this.pause(reason);
      }),
    );
    this.loop.start();
    progress(1, 'Ready');
    if (params.mode) await this.begin(params.mode);
    else this.showMenu();
  }

  /** Destroys the current world and puts a fresh one from `seed` in its place. */
  private replaceWorld(seed: number): void {
    const fresh = this.life.replace(seed, this.quality.level);
    this.loop?.setWorld(fresh);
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
    this.labMode.end();
    this.ui.scaleBar.visible = false;
    this.input?.releaseAll();
    this.ui.start.setTimeLimit(this.d.params.timeLimit);
    this.ui.start.setTouch(this.touchUsed);
    const store = this.d.store;
    this.ui.start.setProgress(sceneProgress(store));
    this.ui.hud.visible = false;
    delete this.ui.root.dataset.mode;
    this.ui.touch.visible = false;
    this.ui.simulationHelp = false;
    this.d.sound?.setPlaying(false);
    this.ui.dialogs.replace(this.ui.start);
    this.applyHints();
  }

  /** Starts `mode` in `scene` (by default the mode's, sceneFor) with a fresh world at frame 0
   * (reusing the current one if it is still fresh). */
  async begin(mode: Mode, scene = sceneFor(this.d.params, mode)): Promise<void> {
    if (this.busy || !this.loop) return;
    this.busy = true;
    try {
      const life = this.life;
      if (scene !== life.sceneName) {
        await life.loadScene(scene);
        if (this.destroyed) return;
        this.replaceWorld(life.seed);
      } else if (!life.world || life.world.state().frame > 0) {
        this.replaceWorld(life.seed);
      }
      this.mode = mode;
      this.startPlaying();
    } catch (e) {
      if (!this.destroyed) this.d.fail(e);
    } finally {
      this.busy = false;
    }
  }

  private startPlaying(): void {
    const mode = this.mode;
    const hud = this.ui.hud;
    this.round = null;
    if (mode === 'game') {
      const renderer = this.renderer;
      this.round = new Round(this.d.params.timeLimit, this.life.sceneName ?? '', this.d.store, {
        hud,
        showGain: (x, y, points) => renderer?.showScoreGain(x, y, points),
        emit: (type, detail) => this.d.emit?.(type, detail),
      });
      this.round.showStart(this.loop!.latest, this.tipInputs());
    } else {
      hud.update(0, 0, 0);
      hud.setTip('');
    }
    hud.setMode(mode);
    hud.visible = true;
    this.ui.root.dataset.mode = mode;
    this.ui.touch.visible = this.touchUsed;
    this.ui.simulationHelp = mode === 'simulation' && !this.touchUsed;
    this.ui.scaleBar.visible = true;
    this.labMode.end();
    if (mode === 'lab') void this.labMode.start();
    this.ui.dialogs.replace(null);
    this.state = 'playing';
    this.d.sound?.reset();
    this.d.sound?.setPlaying(true);
    this.input?.releaseAll();
    this.loop?.resetClock();
    this.applyHints();
  }

  /** The lab's own pause: the world holds still with the tools in reach (no pause menu). */
  private holdStill(): void {
    if (!this.halt()) return;
    this.labMode.refresh();
  }

  /** Stops a playing world (false if it was not playing): both pauses start here. */
  private halt(): boolean {
    if (this.state !== 'playing') return false;
    this.state = 'paused';
    this.d.sound?.setPlaying(false);
    // Rewrite the buffer without stepping: the events of the last call have been read, and a
    // paused world's state (and hash) then holds the physics only, however the steps were grouped.
    this.life.world?.step(0);
    this.loop?.refresh();
    this.input?.releaseAll();
    return true;
  }

  /** The current scene's microscope block (scale, time-lapse, names). */
  private microscope(): Microscope {
    const text = this.life.sceneText;
    if (this.scope?.text !== text) this.scope = { text, microscope: readMicroscope(text) };
    return this.scope.microscope;
  }

  pause(reason: PauseReason = 'user'): void {
    if (!this.halt()) return;
    this.ui.pause.configure(this.mode, reason);
    this.ui.dialogs.replace(this.ui.pause);
  }

  resume(): void {
    if (this.state !== 'paused') return;
    this.ui.dialogs.replace(null);
    this.labMode.refresh();
    this.state = 'playing';
    this.d.sound?.setPlaying(true);
    this.input?.releaseAll();
    this.loop?.resetClock();
  }

  /** A fresh round (or a fresh sandbox) from the same seed: same seed, same world. */
  restart(): void {
    if (this.busy || !this.loop) return;
    try {
      this.replaceWorld(this.life.seed);
      this.startPlaying();
    } catch (e) {
      this.d.fail(e);
    }
  }

  /** A fresh round in a new dish: a random seed (a few tries, since a crowded scene may not fit
   * every seed), written into the URL so a reload gives the same dish. */
  newDish(): void {
    if (this.busy || !this.loop) return;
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

  /** A game round in `scene`: Chase or Survival from the start screen (issue 17). */
  play(scene: string): void {
    void this.begin('game', scene);
  }

  private endRound(round: Round): void {
    if (this.state === 'over') return;
    this.state = 'over';
    this.d.sound?.setPlaying(false);
    this.input?.releaseAll();
    // What is still inside scores nothing: the results panel says so (docs/game.md), and the
    // on-world markers ("hold Q") go with the round.
    const result = round.finish(this.loop!.latest);
    this.applyHints();
    const seed = this.life.seed;
    this.ui.over.show(result, result.best, result.newBest, seed, this.touchUsed ? 'EAT' : 'Q');
    this.ui.dialogs.replace(this.ui.over);
    this.d.emit?.('gameover', { ...result, seed, scene: this.life.sceneName });
  }

  private command(c: KeyCommand): void {
    const dialogs = this.ui.dialogs;
    if (c === 'pause') {
      if (dialogs.top?.sub) dialogs.pop();
      else if (this.state === 'playing') this.pause('user');
      else if (this.state === 'paused') this.resume();
    } else if (c === 'fps') {
      this.changeSettings({ showFps: !this.settings.showFps });
    } else if (c === 'mute') {
      this.toggleMute();
    } else if (c === 'optics') {
      this.changeSettings({ optics: nextOptics(this.settings.optics) });
    } else if (c === 'chemistry') {
      this.changeSettings({ chemistry: !this.settings.chemistry });
      // On a slide without a chemical field the overlay draws nothing: say so, not a dead key.
      const s = this.loop?.latest;
      if (this.settings.chemistry && s && s.chemistryColumns === 0)
        this.showHint(
          'Chemistry overlay on, but this slide has no chemical field: it shows where bacteria release an attractant (Chase, Survival, ?scene=bacteria).',
        );
    } else if (c === 'help') {
      if (this.ui.helpShown) dialogs.pop();
      else {
        if (this.state === 'playing') this.pause('user');
        this.ui.openHelp();
      }
    }
  }

  /** A split pressed that will divide nothing (too small, a paramecium inside, swallowing, the
   * cell cap, a full dish): says why on the tip line. */
  private explainSplit(): void {
    const s = this.loop?.latest;
    if (!s || this.state !== 'playing') return;
    const taken = AmoebaFlag.BeingEngulfed | AmoebaFlag.Engulfed;
    const cells = F.playerCells(s).map((i) => {
      const flags = s.amoebaFlags(i);
      return {
        area: s.amoebaArea(i),
        canDivide: (flags & AmoebaFlag.CanDivide) !== 0,
        remodelling: s.amoebaRemodel(i) !== Remodel.None,
        holdsParamecium: s.amoebaRigidInside(i) > 0,
        frozen: (flags & AmoebaFlag.Frozen) !== 0 && (flags & taken) === 0,
      };
    });
    const hint = splitRefusal(cells, s.amoebaCount, sceneSplitRules(this.life.sceneText));
    if (hint) this.showHint(hint);
  }

  /** A hint for a key that did nothing: on the tip line, or in the lab in its own hint line under
   * the toolbar (the tip line's place there is the guide's). */
  private showHint(text: string): void {
    const lab = this.ui.lab.current;
    if (this.ui.root.dataset.mode === 'lab' && lab) lab.flashHint(text);
    else this.ui.hud.showHint(text);
  }

  private sawTouch(): void {
    if (this.touchUsed) return;
    this.touchUsed = true;
    if (this.state === 'playing' || this.state === 'paused') this.ui.touch.visible = true;
    this.ui.simulationHelp = false;
    this.ui.start.setTouch(true);
    this.applyHints();
  }

  /** The SPLIT button or the embedding API's split(): divides the player's cells on the next step. */
  splitButton(held: boolean): void {
    this.input?.setSplitButton(held);
  }

  consumeButton(held: boolean): void {
    this.input?.setConsumeButton(held);
  }

  toggleMute(): void {
    this.changeSettings({ muted: !this.settings.muted });
  }

  // ---- settings and quality ------------------------------------------------------------------------

  changeSettings(patch: Partial<Settings>): void {
    this.settings = { ...this.settings, ...patch };
    if (patch.quality !== undefined && patch.quality !== null) this.quality.choose(patch.quality);
    saveSettings(this.d.store, this.settings);
    this.applySettings();
  }

  private applySettings(): void {
    applySettings(this.settings, {
      ui: this.ui,
      renderer: this.renderer,
      sound: this.d.sound,
      qualityDoc: this.d.qualityDoc,
      qualityChoice: this.quality.choice,
      qualityLevel: this.quality.level.name,
    });
  }

  /** Re-parameterises the running world at `level` (QualityControl decides when). */
  private applyLevel(level: QualityLevel): void {
    this.life.setQuality(level);
    this.loop?.refresh();
    this.ui.showSettings(this.settings, this.d.qualityDoc, this.quality.choice, level.name);
  }

  // ---- frames ------------------------------------------------------------------------------------

  private hooks(): FrameHooks {
    return {
      running: () => this.state === 'playing',
      // Score pop-ups finish and the background drifts on behind menus; a paused view holds still.
      ambient: () => this.state !== 'paused',
      stepLimit: (s) => (this.round ? this.round.stepLimit(s) : Infinity),
      timeScale: () => this.labMode.timeScale,
      stepped: (s) => {
        this.round?.readEvents(s);
        this.d.sound?.step(s);
        this.vibrateOnSwallow(s);
      },
      afterStep: (s, steps, stepMs, wallMs) => this.afterStep(s, steps, stepMs, wallMs),
      afterFrame: (s, now) => this.afterFrame(s, now),
    };
  }

  /** A short vibration when the player's cell swallows something, if the setting asks for it
   * (off by default) and the device can (the Vibration API). */
  private vibrateOnSwallow(s: StateBuffer): void {
    const ms = swallowVibration(this.settings, typeof navigator !== 'undefined' && typeof navigator.vibrate === 'function');
    const p = F.playerIndex(s);
    if (ms <= 0 || p < 0) return;
    const id = s.amoebaId(p);
    for (let i = 0; i < s.eventCount; i++) {
      if (s.eventType(i) === EventType.Absorbed && s.eventCell(i) === id) {
        navigator.vibrate(ms);
        return;
      }
    }
  }

  private afterStep(s: StateBuffer, steps: number, stepMs: number, wallMs: number): void {
    const p = F.playerIndex(s);
    this.ui.touch.ready = p >= 0 && s.amoebaAgarInside(p) + s.amoebaRigidInside(p) > 0;
    const cells = F.playerCells(s);
    this.ui.hud.setCells(cells.length);
    this.ui.touch.splitReady = cells.some((i) => (s.amoebaFlags(i) & AmoebaFlag.CanDivide) !== 0);
    const round = this.round;
    if (round && this.input?.move) round.noteMove();
    if (steps > 0) this.quality.sample(stepMs, steps * s.timeStep * 1000, wallMs);
    if (steps > 0) this.labMode.sample(s);
    this.d.sound?.frame(s, round ? round.timeLeft(s) : null);
    if (round) {
      round.show(s, this.tipInputs(), steps * s.timeStep);
      if (round.isOver(s)) this.endRound(round);
    }
  }

  private afterFrame(s: StateBuffer, now: number): void {
    if (!this.warmed) {
      // After the first frame is shown (a task after this animation frame), not before it.
      this.warmed = true;
      setTimeout(() => this.renderer?.warmUp(), 0);
    }
    const m = this.microscope();
    this.ui.scaleBar.update(this.camera.zoom, m.micrometresPerUnit, this.labMode.timeLine(m));
    this.labMode.refresh();
    this.ui.fps.update(
      {
        timings: this.loop!.timings,
        quality: this.quality.level.name,
        auto: this.quality.isAuto,
        bodies: s.dynamicBodies,
        particles: s.particlesInWorld,
        drawCalls: this.renderer?.drawCalls ?? 0,
      },
      now,
    );
  }

  private applyHints(): void {
    // Thesis B.1: the simulation mode has "no hints".
    const on = (this.hintsOn = this.mode === 'game' && this.state !== 'menu' && this.state !== 'over');
    this.renderer?.setHints({
      absorbableArrows: on,
      consumeMarker: on,
      consumeKeyLabel: this.touchUsed ? 'hold EAT' : 'hold Q',
      dangerMarkers: on,
    });
  }

  private tipInputs(): TipInputs {
    return { touch: this.touchUsed, eatHeld: this.input?.consume ?? false, arrowsOnScreen: this.renderer?.arrowsShown ?? 0 };
  }

  // ---- inspection --------------------------------------------------------------------------------

  snapshot(error: string | null): Snapshot {
    const s = this.loop?.latest ?? null;
    const game = this.mode === 'game' && this.state !== 'menu';
    const round = this.round;
    return takeSnapshot({
      state: s,
      camera: this.camera,
      error,
      notice: this.notice,
      mode: this.mode,
      appState: this.state,
      score: round?.score ?? 0,
      timeLeft: game && round && s ? round.timeLeft(s) : null,
      dangerMarkers: this.renderer?.dangersShown ?? 0,
      swallowCues: this.renderer?.swallowCues ?? [],
      scorePopups: this.renderer?.scoresShown ?? 0,
      timeLimit: game ? this.d.params.timeLimit : null,
      best: game ? (round?.best ?? 0) : null,
      seed: this.life.seed,
      scene: this.life.sceneName,
      hashAtStart: this.life.hashAtStart,
      quality: this.quality.level.name,
      qualityAuto: this.quality.isAuto,
      hints: this.hintsOn,
      rims: s && this.renderer ? this.renderer.rimReport(s) : null,
      optics: this.renderer?.optics ?? this.settings.optics,
      microscope: this.life.sceneText ? this.microscopeReport() : null,
      lab: this.labMode.snapshot(),
      prey: game && round && s ? round.prey(s) : null,
      record: game ? (round?.record ?? null) : null,
    });
  }

  private microscopeReport(): MicroscopeReport {
    const m = this.microscope();
    return { micrometresPerUnit: m.micrometresPerUnit, timeFactor: m.timeFactor, scaleBar: this.ui.scaleBar.current };
  }

  /** The input log of the current world since it was created (docs/replay.md). */
  inputLog(): InputLogDoc | null {
    return this.life.inputLog();
  }

  stats(): SessionStats | null {
    if (!this.loop || !this.renderer) return null;
    return {
      ...this.loop.timings,
      drawCalls: this.renderer.drawCalls,
      quality: this.quality.level.name,
      qualityAuto: this.quality.isAuto,
      wasmBytes: this.d.core.memoryBytes(),
      audio: this.d.sound?.state ?? 'unavailable',
      muted: this.settings.muted,
      sounds: { ...this.d.sound?.played },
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
    this.d.sound?.setPlaying(false);
    this.loop?.stop();
    this.loop = null;
    this.input?.dispose();
    this.input = null;
    for (const off of this.unlisten.splice(0)) off();
    this.life.destroy();
    this.renderer?.destroy();
    this.renderer = null;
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
    this.renderer?.resize();
  }
}

function randomSeed(): number {
  const a = new Uint32Array(1);
  crypto.getRandomValues(a);
  return a[0]!;
}
