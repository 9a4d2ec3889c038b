// The flat C API on the real wasm build: every function refuses bad arguments with a status
// and a message, and a world survives them.
import { beforeAll, describe, expect, it } from 'vitest';
import { AmoebaWord, HeaderWord, SECTION_TABLE, STATE_MAGIC, Section, SoftBodyWord, TABLE_ENTRY_WORDS, TableEntry } from '../../../web/src/core/state_layout';
import { type CoreModule, createWorld, demoScene, lastError, loadCore } from './load_core';

// Where the native build puts platelet 0 of the demo scene with seed 1 (scene_test.cpp).
const FIRST_PLATELET_SEED_1 = [Math.fround(-66.8835907), Math.fround(24.2650375)];
const OK = 0,
  INVALID = -1,
  UNKNOWN = -2,
  SCENE = -3,
  LIMIT = -4;
const MOVE = 1;

let m: CoreModule;
beforeAll(async () => {
  m = await loadCore();
});

function header(world: number) {
  const base = m._phago_world_state(world) >>> 2;
  return { magic: m.HEAPU32[base + HeaderWord.magic], frame: m.HEAPU32[base + HeaderWord.frame], outside: m.HEAPU32[base + HeaderWord.leaked], base };
}

/** Absolute word of record `i` of `section` in the buffer at word `base`. */
function recordWord(base: number, section: Section, i: number): number {
  const e = base + SECTION_TABLE + section * TABLE_ENTRY_WORDS;
  return base + m.HEAPU32[e + TableEntry.offset]! + i * m.HEAPU32[e + TableEntry.stride]!;
}

describe('phago C API in wasm', () => {
  it('reports its version and builds the demo world', () => {
    expect(m._phago_api_version()).toBe(2);
    const w = createWorld(m, demoScene, 3);
    expect(w).toBeGreaterThan(0);
    expect(header(w).magic).toBe(STATE_MAGIC);
    expect(m._phago_world_destroy(w)).toBe(OK);
  });

  it('steps the world and crawls the player without leaking', () => {
    const w = createWorld(m, demoScene, 3);
    const playerX = () => {
      const h = header(w).base;
      return m.HEAPF32[recordWord(h, Section.Amoebas, m.HEAPU32[h + HeaderWord.playerIndex]!) + AmoebaWord.centroidX]!;
    };
    const x0 = playerX();
    expect(m._phago_world_set_input(w, x0 + 40, 0, MOVE)).toBe(OK);
    for (let i = 0; i < 60; i++) expect(m._phago_world_step(w, 4)).toBe(OK);
    expect(header(w).frame).toBe(240);
    expect(header(w).outside).toBe(0);
    expect(playerX()).toBeGreaterThan(x0 + 5);
    m._phago_world_destroy(w);
  });

  it('rejects NaN, infinite, huge and unknown inputs with a message', () => {
    const w = createWorld(m, demoScene, 3);
    expect(m._phago_world_set_input(w, NaN, 0, MOVE)).toBe(INVALID);
    expect(lastError(m)).toBe('goal must be finite');
    expect(m._phago_world_set_input(w, 0, Infinity, MOVE)).toBe(INVALID);
    expect(m._phago_world_set_input(w, 1e9, 0, MOVE)).toBe(INVALID);
    expect(m._phago_world_set_input(w, 0, 0, 64)).toBe(INVALID);
    expect(lastError(m)).toMatch(/unknown button bits/);
    expect(m._phago_world_step(w, -1)).toBe(INVALID);
    expect(m._phago_world_step(w, 17)).toBe(INVALID);
    expect(lastError(m)).toBe('steps must be between 0 and 16');
    expect(m._phago_world_step(w, 1)).toBe(OK); // the world is intact
    expect(header(w).frame).toBe(1);
    m._phago_world_destroy(w);
  });

  it('refuses unknown and destroyed handles', () => {
    const w = createWorld(m, demoScene, 3);
    expect(m._phago_world_destroy(w)).toBe(OK);
    for (const h of [w, 0, -5, 99999]) {
      expect(m._phago_world_step(h, 1)).toBe(UNKNOWN);
      expect(m._phago_world_set_input(h, 0, 0, 0)).toBe(UNKNOWN);
      expect(m._phago_world_state(h)).toBe(0);
      expect(m._phago_world_destroy(h)).toBe(UNKNOWN);
    }
    expect(lastError(m)).toMatch(/unknown world handle/);
  });

  it('refuses invalid scenes naming the field, and absurd counts as a limit', () => {
    expect(createWorld(m, '{"format":"phago-scene","version":1,"platelets":[{"count":-3}]}')).toBe(SCENE);
    expect(lastError(m)).toBe('scene: platelets[0].count: must be an integer between 0 and 5000');
    expect(createWorld(m, '{"format":"phago-scene","version":1,"platelets":[{"count":1000000}]}')).toBe(LIMIT);
    expect(createWorld(m, 'not json')).toBe(SCENE);
    expect(lastError(m)).toBe('scene: (document): not valid JSON');
    expect(m._phago_world_create(0, 10, 1)).toBe(INVALID);
  });

  it('gives the same state for the same seed and input', () => {
    const run = (seed: number) => {
      const w = createWorld(m, demoScene, seed);
      m._phago_world_set_input(w, 0, 10, MOVE);
      for (let i = 0; i < 30; i++) m._phago_world_step(w, 2);
      const h = header(w).base;
      const words = Array.from(m.HEAPU32.subarray(h, h + m.HEAPU32[h + HeaderWord.totalWords]!));
      m._phago_world_destroy(w);
      return words;
    };
    expect(run(11)).toEqual(run(11));
    expect(run(11)).not.toEqual(run(12));
  });
});

describe('the wasm build and the native build', () => {
  it('place the demo world identically (no compiler-dependent evaluation order)', () => {
    // Platelet centres of seed 1, as the native build places them (wasm/tests/scene_test.cpp
    // checks the same numbers natively): both builds must make the same world from a seed.
    const w = createWorld(m, demoScene, 1);
    const b = m._phago_world_state(w) >>> 2;
    const rec = recordWord(b, Section.SoftBodies, 0); // the first soft body: platelet 0
    const kernel = [m.HEAPF32[rec + SoftBodyWord.kernelX]!, m.HEAPF32[rec + SoftBodyWord.kernelY]!];
    m._phago_world_destroy(w);
    expect(kernel).toEqual(FIRST_PLATELET_SEED_1);
  });
});
