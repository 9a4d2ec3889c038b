// One frame, one direction: input in → view rectangle → the frame's steps → state buffer out → draw.
// The loop itself knows nothing of menus or rounds: the session tells it through FrameHooks whether
// the physics runs this frame and how many steps it may take, and hears about every step.
//
// Determinism (docs/replay.md): everything the core is given is a function of the player's input
// and the step number, never of frame timing. The camera, whose view rectangle and cursor goal go
// to the core, moves once per physics step by the fixed time step, not per frame by wall time, and
// the loop steps one step per call so each step gets the inputs of its own camera. Two loads of
// the same seed at 10 fps and at 60 fps make the same calls at the same steps.
import type { PhagoWorld } from '../core/phago_core';
import type { StateBuffer } from '../core/state_buffer';
import type { InputController } from '../input/input_controller';
import { goalAhead } from '../input/key_steer';
import type { Camera, Point } from '../render/camera';
import type { SceneRenderer } from '../render/scene_renderer';
import { FixedStepClock } from './fixed_step';
import { playerCells } from './state_fields';
import { markStartup } from './startup_marks';

/** World units of the grid the level-of-detail view snaps to. */
const VIEW_GRID = 16;

/** CPU time of the frame's parts, milliseconds (exponential moving averages), and frame facts. */
export interface FrameTimings {
  /** The core's step(n) calls of a frame (physics), frames without steps included. */
  stepMs: number;
  /** Reading the state buffer into the layers (decode, geometry, particles). */
  updateMs: number;
  /** Pixi's render call (scene traversal, batching, GL submission). */
  renderMs: number;
  /** Everything the frame did in JS, from input to render. */
  frameMs: number;
  /** Physics ms divided by the steps of that frame, over frames that stepped. */
  stepMsPerStep: number;
  /** Steps per frame, over frames that stepped. */
  stepsPerFrame: number;
  /** Frames per second (from the time between animation frames). */
  fps: number;
  /** performance.now() at the first drawn frame, or null before it. */
  firstFrameMs: number | null;
}

export interface FrameHooks {
  /** Whether the physics runs this frame (false in menus, while paused, after a round). */
  running(): boolean;
  /** Whether the picture's own animation (drifting background) continues while the physics is
   * stopped; true behind the start screen, false when paused. */
  ambient(): boolean;
  /** The most steps this frame may take, e.g. the steps left before a round's clock reaches 0. */
  stepLimit(state: StateBuffer): number;
  /** Simulated seconds per wall second: 1, or less for the lab's real time (docs/lab.md). */
  timeScale(): number;
  /** After every single step: the state holding that step's events (the loop steps one step per
   * call, and a call's state keeps only its own events). */
  stepped(state: StateBuffer): void;
  /** After every running frame, with the state of its last step (`steps` of them, maybe 0). */
  afterStep(state: StateBuffer, steps: number, stepMs: number, wallMs: number): void;
  /** After every drawn frame, running or not. */
  afterFrame(state: StateBuffer, now: number): void;
}

/** How much of the dish wall the camera may show beyond the walls' inner faces, world units. */
const WALL_MARGIN = 6;
/** Moving-average weight of the newest frame. */
const EMA = 0.05;

export class FrameLoop {
  readonly timings: FrameTimings = {
    stepMs: 0,
    updateMs: 0,
    renderMs: 0,
    frameMs: 0,
    stepMsPerStep: 0,
    stepsPerFrame: 0,
    fps: 0,
    firstFrameMs: null,
  };
  private readonly clock: FixedStepClock;
  private readonly goal: Point = { x: 0, y: 0 };
  /** The previous frame's timestamp (null before the first frame). */
  private last: number | null = null;
  private handle = 0;
  private state: StateBuffer;
  private first = true;
  private running = false;
  private steppedFrames = 0;

  constructor(
    private world: PhagoWorld,
    private readonly input: InputController,
    private readonly camera: Camera,
    private readonly renderer: SceneRenderer,
    private readonly hooks: FrameHooks,
    private readonly onError: (error: unknown) => void,
  ) {
    this.state = world.state(); // the caller has stepped the world at least once (step(0) is enough)
    this.clock = new FixedStepClock(this.state.timeStep);
  }

  /** The latest decoded state (valid until the next frame's step). */
  get latest(): StateBuffer {
    return this.state;
  }

  get currentWorld(): PhagoWorld {
    return this.world;
  }

  /** Swaps in a new world (a restart); the camera jumps to its player on the next frame. */
  setWorld(world: PhagoWorld): void {
    this.world = world;
    this.state = world.state();
    this.clock.timeStep = this.state.timeStep;
    this.clock.reset();
    this.first = true;
  }

  /** Re-reads the state after a call that rewrote it outside a frame (a quality change). */
  refresh(): void {
    this.state = this.world.state();
    if (this.state.timeStep > 0) this.clock.timeStep = this.state.timeStep;
    this.clock.reset();
  }

  /** Forgets accumulated real time, so a resumed world does not jump ahead. */
  resetClock(): void {
    this.clock.reset();
  }

  /** One physics step outside the frames (the lab's single step while paused): the same input,
   * step and camera as a frame's step; the next frame draws it. */
  stepOnce(): StateBuffer {
    this.feedCore(this.world);
    this.world.step(1);
    this.state = this.world.state();
    this.followPlayer(this.state, this.state.timeStep);
    this.hooks.stepped(this.state);
    return this.state;
  }

  start(): void {
    if (this.running) return;
    this.running = true;
    const tick = (now: number) => {
      if (!this.running) return;
      try {
        this.frame(now);
        this.handle = requestAnimationFrame(tick);
      } catch (e) {
        this.running = false;
        this.onError(e);
      }
    };
    this.handle = requestAnimationFrame(tick);
  }

  stop(): void {
    this.running = false;
    cancelAnimationFrame(this.handle);
  }

  /** Input in, before each step: the cursor's goal (the camera moves under a still mouse) and the
   * view rectangle for the core's level of detail, both from the camera of this step. */
  private feedCore(world: PhagoWorld): void {
    const camera = this.camera,
      s = this.state;
    // Direction keys without a held pointer: a goal ahead of the cell, from the last state.
    const steer = this.input.pointerHeld ? null : this.input.steer,
      p = s.playerIndex;
    if (steer && p >= 0 && p < s.amoebaCount) goalAhead(s.amoebaCentroidX(p), s.amoebaCentroidY(p), s.amoebaArea(p), steer, this.goal);
    else camera.screenToWorld(this.input.screenX, this.input.screenY, this.goal);
    world.setInput(this.goal.x, this.goal.y, this.input.buttons);
    // Snapped outwards to a coarse grid, the view changes only when the camera has really moved,
    // which keeps the detail decisions (and the input log) from churning as the camera eases.
    const g = VIEW_GRID;
    world.setView(
      Math.round(camera.x / g) * g,
      Math.round(camera.y / g) * g,
      (Math.ceil(camera.width / 2 / camera.zoom / g) + 0.5) * g,
      (Math.ceil(camera.height / 2 / camera.zoom / g) + 0.5) * g,
    );
  }

  /** Moves the camera toward the player by `dt` seconds of simulated time (snaps on the first
   * frame of a world), then keeps it over the dish. */
  private followPlayer(s: StateBuffer, dt: number): void {
    // After a division the camera frames all the player's cells: it follows the middle of their
    // centroids and zooms out, if it must, until all of them fit (issue 16).
    const cells = playerCells(s);
    if (cells.length > 0) {
      let minX = Infinity,
        minY = Infinity,
        maxX = -Infinity,
        maxY = -Infinity;
      for (const i of cells) {
        const r = Math.sqrt(s.amoebaArea(i) / Math.PI) * 1.6; // the cell and a margin around it
        minX = Math.min(minX, s.amoebaCentroidX(i) - r);
        maxX = Math.max(maxX, s.amoebaCentroidX(i) + r);
        minY = Math.min(minY, s.amoebaCentroidY(i) - r);
        maxY = Math.max(maxY, s.amoebaCentroidY(i) + r);
      }
      const x = cells.length === 1 ? s.amoebaCentroidX(cells[0]!) : (minX + maxX) / 2,
        y = cells.length === 1 ? s.amoebaCentroidY(cells[0]!) : (minY + maxY) / 2;
      if (cells.length > 1) this.camera.fit(maxX - minX, maxY - minY);
      if (this.first) this.camera.snap(x, y);
      else this.camera.follow(x, y, dt);
    }
    this.camera.keepInside(s.boundsMinX, s.boundsMinY, s.boundsMaxX, s.boundsMaxY, WALL_MARGIN);
    this.first = false;
  }

  private frame(now: number): void {
    // A timestamp before the last one (a clock jump) counts as no time: a negative interval would
    // run the camera's easing backwards into NaN.
    const wallMs = this.last === null ? 0 : Math.max(0, now - this.last);
    const elapsed = Math.min(1, wallMs / 1000);
    this.last = now;
    const t0 = performance.now();
    const camera = this.camera;
    const world = this.world;
    const running = this.hooks.running();
    camera.setViewport(this.renderer.width, this.renderer.height);

    let steps = 0;
    const zoom = this.input.takeZoom(elapsed);
    if (this.first) this.followPlayer(this.state, 0);
    if (running) {
      camera.zoomBy(zoom);
      steps = this.clock.advance(elapsed * this.hooks.timeScale(), this.hooks.stepLimit(this.state));
      for (let i = 0; i < steps; i++) {
        this.feedCore(world);
        world.step(1);
        this.state = world.state();
        this.followPlayer(this.state, this.state.timeStep);
        this.hooks.stepped(this.state);
      }
    } else {
      this.clock.reset();
    }
    const s = (this.state = world.state());
    if (s.timeStep > 0) this.clock.timeStep = s.timeStep;
    const t1 = performance.now();
    if (running) this.hooks.afterStep(s, steps, t1 - t0, wallMs);
    const dt = running || this.hooks.ambient() ? elapsed : 0;
    this.renderer.draw(s, camera, s.time, dt);
    const t2 = performance.now();

    const tm = this.timings;
    if (tm.firstFrameMs === null) {
      tm.firstFrameMs = t2;
      markStartup('first-frame');
    }
    tm.stepMs += (t1 - t0 - tm.stepMs) * EMA;
    if (steps > 0) {
      // The first stepped frames seed the averages, so early readings are not dragged toward 0.
      const k = this.steppedFrames < 10 ? 1 / (this.steppedFrames + 1) : EMA;
      tm.stepMsPerStep += ((t1 - t0) / steps - tm.stepMsPerStep) * k;
      tm.stepsPerFrame += (steps - tm.stepsPerFrame) * k;
      this.steppedFrames++;
    }
    tm.updateMs += (this.renderer.updateMs - tm.updateMs) * EMA;
    tm.renderMs += (this.renderer.renderMs - tm.renderMs) * EMA;
    tm.frameMs += (t2 - t0 - tm.frameMs) * EMA;
    if (wallMs > 0) tm.fps += (1000 / wallMs - tm.fps) * (tm.fps === 0 ? 1 : 0.1);
    this.hooks.afterFrame(s, t2);
  }
}
