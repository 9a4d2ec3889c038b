// 200 create/step/destroy cycles of the demo world on the real wasm build leave the heap where
// it started: after the first cycles have sized the heap, it neither grows nor creeps.
import { beforeAll, expect, it } from 'vitest';
import { type CoreModule, createWorld, demoScene, loadCore } from './load_core';

let m: CoreModule;
beforeAll(async () => {
  m = await loadCore();
});

// The address a fresh small allocation gets: it climbs if freed memory is not reused.
function probe(): number {
  const p = m._malloc(64);
  m._free(p);
  return p;
}

function cycle(seed: number) {
  const w = createWorld(m, demoScene, seed);
  expect(w).toBeGreaterThan(0);
  m._phago_world_set_input(w, 10, 0, 1);
  m._phago_world_step(w, 4);
  expect(m._phago_world_destroy(w)).toBe(0);
}

it('200 create/step/destroy cycles of the demo world leak nothing', () => {
  for (let i = 0; i < 5; i++) cycle(i);
  const heap = m.HEAPU8.buffer.byteLength;
  const address = probe();
  for (let i = 0; i < 200; i++) cycle(i % 7);
  expect(m.HEAPU8.buffer.byteLength).toBe(heap);
  expect(probe()).toBe(address);
}, 120_000);
