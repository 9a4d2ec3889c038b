// One frame, one direction: input in → one step(n) call → state buffer out → draw.
import type { PhagoWorld } from '../core/phago_core';
import type { StateBuffer } from '../core/state_buffer';
import type { InputController } from '../input/input_controller';
import type { Camera, Point } from '../render/camera';
import type { SceneRenderer } from '../render/scene_renderer';
import { FixedStepClock } from './fixed_step';

/** CPU time of the last frame's parts, milliseconds (exponential moving averages). */
export interface FrameTimings {
  /** The core's step(n) call (physics). */
  stepMs: number;
  /** Reading the state buffer into the layers (decode, geometry, particles). */
  updateMs: number;
  /** Pixi's render call (scene traversal, batching, GL submission). */
  renderMs: number;
  /** Everything the frame did in JS, from input to render. */
  frameMs: number;
}

/** How much of the dish wall the camera may show beyond the walls' inner faces, world units. */
const WALL_MARGIN = 6;

export class FrameLoop {
  readonly timings: FrameTimings = { stepMs: 0, updateMs: 0, renderMs: 0, frameMs: 0 };
  private readonly clock: FixedStepClock;
  private readonly goal: Point = { x: 0, y: 0 };
  private last = -1;
  private handle = 0;
  private state: StateBuffer;
  private first = true;

  constructor(
    private readonly world: PhagoWorld,
    private readonly input: InputController,
    private readonly camera: Camera,
    private readonly renderer: SceneRenderer,
    private readonly onError: (error: unknown) => void,
  ) {
    this.state = world.state(); // the caller has stepped the world at least once (step(0) is enough)
    this.clock = new FixedStepClock(this.state.timeStep);
  }

  /** The latest decoded state (valid until the next frame's step). */
  get latest(): StateBuffer {
    return this.state;
  }

  start(): void {
    const tick = (now: number) => {
      try {
        this.frame(now);
        this.handle = requestAnimationFrame(tick);
      } catch (e) {
        this.onError(e);
      }
    };
    this.handle = requestAnimationFrame(tick);
  }

  stop(): void {
    cancelAnimationFrame(this.handle);
  }

  private frame(now: number): void {
    const elapsed = this.last < 0 ? 0 : Math.min(1, (now - this.last) / 1000);
    this.last = now;
    const t0 = performance.now();

    // Input in: the cursor is converted every frame, since the camera moves under a still mouse.
    const camera = this.camera;
    camera.setViewport(this.renderer.width, this.renderer.height);
    camera.zoomBy(this.input.takeZoom(elapsed));
    camera.screenToWorld(this.input.screenX, this.input.screenY, this.goal);
    this.world.setInput(this.goal.x, this.goal.y, this.input.buttons);

    this.world.step(this.clock.advance(elapsed));
    const s = (this.state = this.world.state());
    if (s.timeStep > 0) this.clock.timeStep = s.timeStep;
    const t1 = performance.now();

    const p = s.playerIndex;
    if (p >= 0 && p < s.amoebaCount) {
      if (this.first) camera.snap(s.amoebaCentroidX(p), s.amoebaCentroidY(p));
      else camera.follow(s.amoebaCentroidX(p), s.amoebaCentroidY(p), elapsed);
    }
    camera.keepInside(s.boundsMinX, s.boundsMinY, s.boundsMaxX, s.boundsMaxY, WALL_MARGIN);
    this.first = false;
    this.renderer.draw(s, camera, s.time, elapsed);
    const t2 = performance.now();

    const k = 0.05, tm = this.timings;
    tm.stepMs += (t1 - t0 - tm.stepMs) * k;
    tm.updateMs += (this.renderer.updateMs - tm.updateMs) * k;
    tm.renderMs += (this.renderer.renderMs - tm.renderMs) * k;
    tm.frameMs += (t2 - t0 - tm.frameMs) * k;
  }
}
