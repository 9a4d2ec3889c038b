// Hostile scenes on the real wasm build: a scene that would exhaust memory is refused before
// anything is built, fast, with PHAGO_E_LIMIT naming its biggest part; a refused world never
// harms another world of the same module; deep nesting leaves no heap behind; and an allocation
// that cannot be served aborts the module instead of handing back NULL.
import { beforeAll, expect, it } from 'vitest';
import { HeaderWord } from '../../../web/src/core/state_layout';
import { type CoreModule, createWorld, demoScene, lastError, loadCore } from './load_core';

const LIMIT = -4,
  SCENE = -3;

// The scene: a 5000 x 5000 dish, 230 rigid cells of length 80 made of satellites of
// radius 0.051. It once grew the heap to 2 GiB and wrote through a null pointer.
const HUGE =
  '{"format":"phago-scene","version":1,"dish":{"width":5000,"height":5000},' +
  '"rigidCells":[{"count":230,"length":80,"satelliteRadius":0.051,"satelliteSpacing":0.1}]}';

let m: CoreModule;
beforeAll(async () => {
  m = await loadCore();
});

function hashAfter(world: number, steps: number): number {
  m._phago_world_set_input(world, 20, 5, 1);
  for (let i = 0; i < steps; i++) expect(m._phago_world_step(world, 4)).toBe(0);
  return m.HEAPU32[(m._phago_world_state(world) >>> 2) + HeaderWord.hash]!;
}

it('refuses the 2 GiB scene fast with PHAGO_E_LIMIT naming its biggest part', () => {
  const heap = m.HEAPU8.buffer.byteLength;
  const t0 = performance.now();
  expect(createWorld(m, HUGE)).toBe(LIMIT);
  expect(performance.now() - t0).toBeLessThan(1000); // before: seconds, and a 2 GiB heap
  expect(lastError(m)).toMatch(/^scene: budget: .*more than the 256 MB a world may use; the biggest part is rigidCells\[0\]/);
  expect(m.HEAPU8.buffer.byteLength).toBe(heap);
});

it('a world refused on its budget leaves another world stepping to the control hash', () => {
  const control = createWorld(m, demoScene, 4);
  const expected = hashAfter(control, 10);
  m._phago_world_destroy(control);

  const first = createWorld(m, demoScene, 4);
  expect(first).toBeGreaterThan(0);
  expect(createWorld(m, HUGE)).toBe(LIMIT);
  // A quality change over the budget is refused too, and changes nothing.
  const half = '{"name":"half","particleScale":0.5}';
  const big = createWorld(
    m,
    '{"format":"phago-scene","version":1,"dish":{"width":200,"height":200},' + '"amoebas":[{"radius":25,"cytoplasm":{"particleRadius":0.17}}]}',
  );
  expect(big).toBeGreaterThan(0);
  const n = m.lengthBytesUTF8(half);
  const p = m._malloc(n + 1);
  m.stringToUTF8(half, p, n + 1);
  expect(m._phago_world_set_quality(big, p, n)).toBe(LIMIT);
  m._free(p);
  expect(lastError(m)).toMatch(/^quality: amoebas\[0\]\.cytoplasm\.particleRadius: would create [\d,]+ particles in one cell/);
  m._phago_world_destroy(big);
  expect(hashAfter(first, 10)).toBe(expected);
  m._phago_world_destroy(first);
}, 60_000);

it('refuses 4 MiB of "[" before parsing and keeps the heap', () => {
  const text = '['.repeat(4 << 20);
  const p = m._malloc(text.length + 1);
  const heap = m.HEAPU8.buffer.byteLength;
  m.stringToUTF8(text, p, text.length + 1);
  expect(m._phago_world_create(p, text.length, 1)).toBe(LIMIT);
  m._free(p);
  expect(lastError(m)).toBe('scene: (document): nested deeper than 32 levels');
  expect(m.HEAPU8.buffer.byteLength).toBe(heap);
});

it('refuses a NUL byte instead of ending the text there', () => {
  const text = '{"format":"phago-scene","version":1}\0{"oops"';
  const p = m._malloc(text.length);
  m.HEAPU8.set(new TextEncoder().encode(text), p);
  expect(m._phago_world_create(p, text.length, 1)).toBe(SCENE);
  m._free(p);
  expect(lastError(m)).toBe('scene: (document): contains a NUL byte at offset 36');
});

it('aborts instead of returning NULL when memory cannot grow', () => {
  // ABORTING_MALLOC: no caller (LiquidFun never checks) can continue with a null pointer.
  expect(() => m._malloc(0x7ff00000)).toThrow(/Aborted|abort/i);
});
