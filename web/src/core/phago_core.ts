// The one typed layer over the Emscripten module (wasm/include/phago.h). Nothing else in the
// front end touches `_phago_*`, the heap or wasm pointers.
import { StateBuffer } from './state_buffer';

/** Input button bits (PHAGO_BUTTON_*). */
export const Buttons = { MOVE: 1, CONSUME: 2, SPLIT: 4 } as const;

/** The most steps one phago_world_step call accepts (PHAGO_MAX_STEPS_PER_CALL). */
export const MAX_STEPS_PER_CALL = 16;

const STATUS_NAMES: Record<number, string> = {
  [-1]: 'invalid argument',
  [-2]: 'unknown handle',
  [-3]: 'scene error',
  [-4]: 'limit exceeded',
  [-5]: 'internal error',
};

/** What the glue exports (PHAGO_EXPORTS in wasm/CMakeLists.txt lists them). */
interface PhagoModule {
  _phago_api_version(): number;
  _phago_world_create(json: number, length: number, seed: number): number;
  _phago_world_destroy(world: number): number;
  _phago_world_set_input(world: number, goalX: number, goalY: number, buttons: number): number;
  _phago_world_step(world: number, steps: number): number;
  _phago_world_state(world: number): number;
  _phago_world_set_quality(world: number, json: number, length: number): number;
  _phago_world_set_view(world: number, x: number, y: number, halfWidth: number, halfHeight: number): number;
  _phago_last_error(): number;
  _malloc(bytes: number): number;
  _free(pointer: number): void;
  HEAPU8: Uint8Array;
  HEAPU32: Uint32Array;
  UTF8ToString(pointer: number): string;
  stringToUTF8(text: string, pointer: number, maxBytes: number): void;
  lengthBytesUTF8(text: string): number;
}
/** Emscripten's hook for instantiating the module yourself (e.g. from a module compiled while it
 * downloaded): call `done` with the instance; the return value is ignored when async. */
export type InstantiateWasm = (imports: WebAssembly.Imports, done: (instance: WebAssembly.Instance, module: WebAssembly.Module) => void) => object;
type ModuleFactory = (options: { wasmBinary?: Uint8Array; instantiateWasm?: InstantiateWasm }) => Promise<PhagoModule>;

/** A failed core call: `status` is the negative PHAGO_E_* code, the message phago_last_error(). */
export class PhagoError extends Error {
  override name = 'PhagoError';
  constructor(
    readonly status: number,
    message: string,
  ) {
    super(message);
  }
}

// A glob, not a static import: the glue is a build product, so type-checking and a clear
// "not built" error must work before it exists; Vite still bundles it and its .wasm asset.
const glue = import.meta.glob<{ default: ModuleFactory }>('./generated/phago_core.js');

export interface LoadOptions {
  /** The .wasm bytes, for Node (the glue is built for the web and would fetch a URL), or fetched
   * by the page itself to show download progress. */
  wasmBinary?: Uint8Array;
  /** Or a module already compiled (the page compiles it while it downloads). */
  wasmModule?: WebAssembly.Module;
}

// The URL of the .wasm asset (hashed by Vite), so the page can fetch it with progress.
const wasmUrls = import.meta.glob<string>('./generated/phago_core.wasm', { query: '?url', import: 'default', eager: true });

/** Where the page can fetch the core's .wasm bytes, or null before the core is built. */
export function wasmAssetUrl(): string | null {
  return wasmUrls['./generated/phago_core.wasm'] ?? null;
}

export async function loadPhagoCore(options: LoadOptions = {}): Promise<PhagoCore> {
  const load = glue['./generated/phago_core.js'];
  if (!load) throw new Error('the wasm core is not built: run `bash scripts/build-wasm.sh`');
  const factory = (await load()).default;
  const compiled = options.wasmModule;
  if (!compiled) return new PhagoCore(await factory(options.wasmBinary ? { wasmBinary: options.wasmBinary } : {}));
  // The glue waits for `done` forever if instantiation fails: race it against the failure.
  let failed: (e: unknown) => void = () => {};
  const failure = new Promise<never>((_, reject) => (failed = reject));
  const instantiateWasm: InstantiateWasm = (imports, done) => {
    WebAssembly.instantiate(compiled, imports).then((i) => done(i, compiled), failed);
    return {};
  };
  const module = await Promise.race([factory({ instantiateWasm }), failure]);
  return new PhagoCore(module);
}

export class PhagoCore {
  constructor(private readonly module: PhagoModule) {}

  get apiVersion(): number {
    return this.module._phago_api_version() >>> 0;
  }

  /** The module's memory in bytes: wasm memory only grows, so a leak across world restarts
   * shows as growth. */
  memoryBytes(): number {
    return this.module.HEAPU8.buffer.byteLength;
  }

  /** Builds a world from scene JSON text; throws a PhagoError naming the bad field. */
  createWorld(sceneJson: string, seed: number): PhagoWorld {
    const m = this.module;
    const length = m.lengthBytesUTF8(sceneJson);
    const pointer = m._malloc(length + 1);
    if (pointer === 0) throw new PhagoError(-4, 'out of wasm memory for the scene text');
    let handle: number;
    try {
      m.stringToUTF8(sceneJson, pointer, length + 1);
      handle = m._phago_world_create(pointer, length, seed >>> 0);
    } finally {
      m._free(pointer);
    }
    check(m, handle, 'phago_world_create');
    return new PhagoWorld(m, handle);
  }
}

/** Receives every input-like call made on a world, after it succeeded (docs/replay.md): the
 * kind ("i" input, "v" view, "q" quality), the world's step count when it was made, and the
 * arguments as passed (numbers rounded to float32 as the core receives them). */
export interface CallRecorder {
  record(kind: 'i' | 'v' | 'q', step: number, args: unknown[]): void;
}

export class PhagoWorld {
  private readonly decoder: StateBuffer;
  private destroyed = false;
  /** Fixed steps taken since the world was created (equals state header word 4). */
  steps = 0;
  /** Set to record the calls that determine the world's future (an input log). */
  recorder: CallRecorder | null = null;

  constructor(
    private readonly module: PhagoModule,
    readonly handle: number,
  ) {
    this.decoder = new StateBuffer({
      // Growth replaces the ArrayBuffer; the glue refreshes HEAPU32 when it does.
      memory: () => module.HEAPU32.buffer as ArrayBuffer,
      address: () => module._phago_world_state(this.handle),
    });
  }

  setInput(goalX: number, goalY: number, buttons: number): void {
    check(this.module, this.module._phago_world_set_input(this.live(), goalX, goalY, buttons >>> 0), 'phago_world_set_input');
    this.recorder?.record('i', this.steps, [Math.fround(goalX), Math.fround(goalY), buttons >>> 0]);
  }

  /** Advances `steps` fixed steps (0..MAX_STEPS_PER_CALL); 0 only rewrites the state buffer. */
  step(steps: number): void {
    check(this.module, this.module._phago_world_step(this.live(), steps | 0), 'phago_world_step');
    this.steps += steps | 0;
  }

  /** Re-parameterises the running world with one level of public/quality.json: the
   * level object as JSON text. Objects are kept; an invalid level changes nothing and throws a
   * PhagoError naming the field. */
  setQuality(levelJson: string): void {
    const m = this.module;
    const length = m.lengthBytesUTF8(levelJson);
    const pointer = m._malloc(length + 1);
    if (pointer === 0) throw new PhagoError(-4, 'out of wasm memory for the quality level');
    let status: number;
    try {
      m.stringToUTF8(levelJson, pointer, length + 1);
      status = m._phago_world_set_quality(this.live(), pointer, length);
    } finally {
      m._free(pointer);
    }
    check(m, status, 'phago_world_set_quality');
    this.recorder?.record('q', this.steps, [JSON.parse(levelJson)]);
  }

  /** The camera's view rectangle in world units (centre and half extents), for the core's level
   * of detail. */
  setView(x: number, y: number, halfWidth: number, halfHeight: number): void {
    const m = this.module;
    check(m, m._phago_world_set_view(this.live(), x, y, halfWidth, halfHeight), 'phago_world_set_view');
    this.recorder?.record('v', this.steps, [Math.fround(x), Math.fround(y), Math.fround(halfWidth), Math.fround(halfHeight)]);
  }

  /** The decoded state of the last step; valid until the next step or destroy. */
  state(): StateBuffer {
    this.live();
    return this.decoder.sync();
  }

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    check(this.module, this.module._phago_world_destroy(this.handle), 'phago_world_destroy');
  }

  private live(): number {
    if (this.destroyed) throw new PhagoError(-2, 'the world was destroyed');
    return this.handle;
  }
}

function check(m: PhagoModule, status: number, call: string): void {
  if (status >= 0) return;
  const detail = m.UTF8ToString(m._phago_last_error());
  throw new PhagoError(status, `${call}: ${detail || STATUS_NAMES[status] || `status ${status}`}`);
}
