// The world's life: the scene it is built from and its seed, creation at a quality level (stepped
// to frame 0, its hash noted), replacement by a fresh world for a new round, and destruction.
import type { PhagoCore, PhagoWorld } from '../core/phago_core';
import { InputLog, type InputLogDoc } from './input_log';
import { levelJson, type QualityLevel } from './quality';
import { stateHash, stateHashValue } from './snapshot';

export class WorldLife {
  private current: PhagoWorld | null = null;
  private name: string | null = null;
  private text = '';
  private startHash: string | null = null;

  constructor(
    private readonly core: PhagoCore,
    private readonly fetchScene: (name: string) => Promise<string>,
    private seedValue: number,
  ) {}

  get world(): PhagoWorld | null {
    return this.current;
  }

  get seed(): number {
    return this.seedValue;
  }

  get sceneName(): string | null {
    return this.name;
  }

  get sceneText(): string {
    return this.text;
  }

  /** The state hash of the current world at frame 0 (after any quality change made there). */
  get hashAtStart(): string | null {
    return this.startHash;
  }

  /** Fetches scene `name` unless it is the current one. */
  async loadScene(name: string): Promise<void> {
    if (name === this.name) return;
    const text = await this.fetchScene(name);
    this.text = text;
    this.name = name;
  }

  /** Destroys the current world (if any) and puts a fresh one from the scene and `seed` at
   * `level` in its place, stepped to frame 0. If building fails, the current world stays. */
  replace(seed: number, level: QualityLevel): PhagoWorld {
    const w = this.core.createWorld(this.text, seed);
    w.recorder = new InputLog(this.name ?? '', seed);
    try {
      w.setQuality(levelJson(level));
      w.step(0);
    } catch (e) {
      w.destroy();
      throw e;
    }
    const old = this.current;
    this.current = w;
    this.seedValue = seed;
    this.startHash = stateHash(w.state());
    old?.destroy();
    return w;
  }

  /** Re-parameterises the running world in place (nothing is lost). */
  setQuality(level: QualityLevel): void {
    const w = this.current;
    if (!w) return;
    w.setQuality(levelJson(level));
    // A world still at frame 0 (behind the start screen) starts from the re-parameterised state.
    if (w.state().frame === 0) this.startHash = stateHash(w.state());
  }

  /** The input log of the current world since it was created (docs/replay.md). */
  inputLog(): InputLogDoc | null {
    const w = this.current;
    if (!w || !(w.recorder instanceof InputLog)) return null;
    return w.recorder.toJSON({ step: w.steps, hash: stateHashValue(w.state()) });
  }

  /** Frees the world in the wasm heap. */
  destroy(): void {
    const w = this.current;
    this.current = null;
    try {
      w?.destroy();
    } catch {
      // a core that failed mid-step may refuse; its memory goes with the module
    }
  }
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
