// The true-scale scenes' organisms move at their cited speeds (docs/lab.md "Speeds"), measured on
// the real wasm build as the lab's Track tool measures them: the path read every half simulated
// second (lab_track.ts pathSpeed), in µm per minute of the organisms' time at the scene's factor.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { AmoebaWord, HeaderWord, SECTION_TABLE, Section, SoftBodyWord, TABLE_ENTRY_WORDS, TableEntry } from '../../../web/src/core/state_layout';
import { pathSpeed, type TrackSample } from '../../../web/src/app/lab_track';
import { readMicroscope } from '../../../web/src/app/microscope';
import { type CoreModule, createWorld, loadCore } from './load_core';

const MOVE = 1;
let m: CoreModule;
beforeAll(async () => {
  m = await loadCore();
});

function scene(name: string): string {
  return readFileSync(new URL(`../../../public/scenes/${name}.json`, import.meta.url), 'utf8');
}

/** Absolute word of field `word` of record `i` of `section`. */
function field(w: number, section: Section, i: number, word: number): number {
  const base = m._phago_world_state(w) >>> 2;
  const e = base + SECTION_TABLE + section * TABLE_ENTRY_WORDS;
  return base + m.HEAPU32[e + TableEntry.offset]! + i * m.HEAPU32[e + TableEntry.stride]! + word;
}

/** Absolute word of header field `word`. */
function header(w: number, word: number): number {
  return (m._phago_world_state(w) >>> 2) + word;
}

describe('speeds at the stated time-lapse', () => {
  it('blood film: the neutrophil crawls 15 µm a minute (cited 10–20) within 10 %', () => {
    const text = scene('blood-film');
    const scope = readMicroscope(text);
    const w = createWorld(m, text, 1);
    expect(w).toBeGreaterThan(0);
    const samples: TrackSample[] = [];
    const player = () => m.HEAPU32[header(w, HeaderWord.playerIndex)]! | 0;
    for (let i = 0; i < 60 * 20; i++) {
      m._phago_world_set_input(w, 70, 0, MOVE);
      m._phago_world_step(w, 1);
      const p = player();
      samples.push({
        t: m.HEAPF32[header(w, HeaderWord.time)]!,
        x: m.HEAPF32[field(w, Section.Amoebas, p, AmoebaWord.centroidX)]!,
        y: m.HEAPF32[field(w, Section.Amoebas, p, AmoebaWord.centroidY)]!,
      });
    }
    m._phago_world_destroy(w);
    // From 2 s on: the cell first turns and sets off.
    const v = pathSpeed(samples, scope.micrometresPerUnit, scope.timeFactor, 2)!;
    console.log(`neutrophil: ${v.toFixed(2)} µm/min at ×${scope.timeFactor}`);
    expect(Math.abs(v - 15) / 15).toBeLessThan(0.1);
  }, 120_000);

  it('pond drop: paramecia swim 1 mm a second within 10 %', () => {
    const text = scene('pond-drop');
    const scope = readMicroscope(text);
    const w = createWorld(m, text, 1);
    expect(w).toBeGreaterThan(0);
    // The whole drop in view, so no paramecium sleeps.
    m._phago_world_set_view(w, 0, 0, 100, 100);
    const tracks = new Map<number, TrackSample[]>();
    for (let i = 0; i < 60 * 10; i++) {
      m._phago_world_step(w, 1);
      const t = m.HEAPF32[header(w, HeaderWord.time)]!;
      const base = m._phago_world_state(w) >>> 2;
      const n = m.HEAPU32[base + SECTION_TABLE + Section.SoftBodies * TABLE_ENTRY_WORDS + TableEntry.count]!;
      for (let k = 0; k < n; k++) {
        const id = m.HEAPU32[field(w, Section.SoftBodies, k, SoftBodyWord.id)]!;
        if (!tracks.has(id)) tracks.set(id, []);
        tracks.get(id)!.push({
          t,
          x: m.HEAPF32[field(w, Section.SoftBodies, k, SoftBodyWord.kernelX)]!,
          y: m.HEAPF32[field(w, Section.SoftBodies, k, SoftBodyWord.kernelY)]!,
        });
      }
    }
    m._phago_world_destroy(w);
    const speeds = [...tracks.values()].map((s) => pathSpeed(s, scope.micrometresPerUnit, scope.timeFactor, 1)! / 60);
    const mean = speeds.reduce((a, b) => a + b, 0) / speeds.length;
    console.log(`paramecia: ${speeds.map((v) => v.toFixed(0)).join(', ')} µm/s, mean ${mean.toFixed(0)} at ×${scope.timeFactor}`);
    expect(speeds.length).toBe(8);
    expect(Math.abs(mean - 1000) / 1000).toBeLessThan(0.1);
  }, 120_000);
});
