// mount(element, options) → Promise<PhagoHandle>: the embedding API (docs/embedding.md).
import type { SessionStats } from '../app/session';
import type { Snapshot } from '../app/snapshot';
import { adoptStyles } from '../ui/styles';
import { PhagoApp, defaultAssetsUrl } from './app';
import type { PhagoEventName, PhagoListener } from './events';
import { mergeOptions, mutedOption, opticsOption, validateOptions, type PhagoOptions } from './options';

export interface PhagoHandle {
  /** Stops the physics and shows the pause menu (no-op unless playing). */
  pause(): void;
  /** Continues after pause() (no-op unless paused). */
  resume(): void;
  /** A fresh round from the same seed; with options, a fresh instance state with these options
   * merged over the current ones (same wasm module, new world and renderer). */
  restart(options?: PhagoOptions): Promise<void>;
  /** Mutes (true, the default) or unmutes (false) the sound; the player's setting, like M. */
  mute(muted?: boolean): void;
  /** Switches the imaging mode: "brightfield", "phase", "darkfield" or "dic" (docs/optics.md); the
   * player's setting, like O. Throws EmbedOptionError on another name. */
  setOptics(mode: string): void;
  /** Divides the player's cells on the next step, as Space or the SPLIT button (docs/game.md). */
  split(): void;
  /** The stable JSON snapshot (docs/snapshot.md). */
  snapshot(): Snapshot;
  /** Diagnostic frame timings and wasm memory (not part of the stable snapshot); null before the first frame. */
  stats(): SessionStats | null;
  /** Frees the WebGL context, the world in the wasm heap, the module, every listener and the
   * instance's DOM. The handle is dead afterwards. */
  destroy(): void;
  on<K extends PhagoEventName>(type: K, fn: PhagoListener<K>): PhagoHandle;
  off<K extends PhagoEventName>(type: K, fn: PhagoListener<K>): PhagoHandle;
  readonly element: HTMLElement;
  readonly destroyed: boolean;
}

export interface MountExtras {
  /** Listeners attached before start-up, so `ready` and `error` are not missed. */
  on?: { [K in PhagoEventName]?: PhagoListener<K> };
}

/** Starts Phago inside `element` (which it fills). Rejects, emits `error` and shows the message in
 * the element on a bad option, a missing asset or a browser without WebAssembly / WebGL. */
export function mount(element: HTMLElement, options: PhagoOptions = {}, extras: MountExtras = {}): Promise<PhagoHandle> {
  if (!(element instanceof HTMLElement)) return Promise.reject(new TypeError('mount(element, options): element must be an HTMLElement'));
  let current: PhagoOptions = { ...(options ?? {}) };
  let initialError: unknown;
  let params;
  let muted: boolean | null = null;
  try {
    params = validateOptions(options);
    muted = mutedOption(options);
  } catch (e) {
    initialError = e;
  }
  // The UI's stylesheet, adopted: the standalone page links it instead (main.ts), so its first
  // chunk does not carry it too.
  adoptStyles();
  const app = new PhagoApp(element, {
    params: params ?? { scene: null, seed: 1, mode: null, timeLimit: 90, quality: null, optics: null, experiment: null },
    assetsUrl: new URL(current.assetsUrl ?? defaultAssetsUrl(), document.baseURI).href,
    initialError,
    muted,
  });
  const handle: PhagoHandle = {
    element,
    get destroyed() {
      return app.isDestroyed;
    },
    pause: () => app.running?.pause('user'),
    resume: () => app.running?.resume(),
    async restart(next?: PhagoOptions) {
      if (!next) {
        app.running?.restart();
        return;
      }
      const merged = mergeOptions(current, next);
      const params = validateOptions(merged);
      const m = mutedOption(next);
      await app.relaunch(params);
      current = merged;
      if (m !== null) app.setMuted(m);
    },
    mute: (muted = true) => app.setMuted(muted !== false),
    setOptics(mode: string) {
      const optics = opticsOption(mode);
      app.setOptics(optics);
      current = { ...current, optics }; // a later restart(options) keeps it
    },
    split: () => app.split(),
    snapshot: () => app.snapshot(),
    stats: () => app.stats(),
    destroy: () => app.destroy(),
    on(type, fn) {
      app.events.on(type, fn);
      return handle;
    },
    off(type, fn) {
      app.events.off(type, fn);
      return handle;
    },
  };
  for (const [type, fn] of Object.entries(extras.on ?? {})) if (fn) app.events.on(type as PhagoEventName, fn as never);
  return app.ready.then(() => handle);
}
