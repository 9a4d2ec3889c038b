// Loads the real Emscripten build of the core in Node (the same bytes the page runs).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const generated = fileURLToPath(new URL('../../../web/src/core/generated/', import.meta.url));

export interface CoreModule {
  HEAPU8: Uint8Array;
  HEAPU32: Uint32Array;
  HEAPF32: Float32Array;
  _malloc(n: number): number;
  _free(p: number): void;
  _phago_api_version(): number;
  _phago_world_create(ptr: number, len: number, seed: number): number;
  _phago_world_destroy(w: number): number;
  _phago_world_set_input(w: number, x: number, y: number, buttons: number): number;
  _phago_world_step(w: number, steps: number): number;
  _phago_world_set_quality(w: number, ptr: number, len: number): number;
  _phago_world_set_view(w: number, x: number, y: number, hw: number, hh: number): number;
  _phago_world_state(w: number): number;
  _phago_last_error(): number;
  UTF8ToString(p: number): string;
  stringToUTF8(s: string, p: number, max: number): void;
  lengthBytesUTF8(s: string): number;
}

export async function loadCore(): Promise<CoreModule> {
  const { default: create } = await import(/* @vite-ignore */ `${generated}phago_core.js`);
  return create({ wasmBinary: readFileSync(`${generated}phago_core.wasm`) });
}

export function createWorld(m: CoreModule, scene: string, seed = 1): number {
  const n = m.lengthBytesUTF8(scene);
  const p = m._malloc(n + 1);
  m.stringToUTF8(scene, p, n + 1);
  try {
    return m._phago_world_create(p, n, seed);
  } finally {
    m._free(p);
  }
}

export function lastError(m: CoreModule): string {
  return m.UTF8ToString(m._phago_last_error());
}

export const demoScene = readFileSync(fileURLToPath(new URL('../../../public/scenes/demo.json', import.meta.url)), 'utf8');
