// The session's pieces that talk to the real core, in Node on the real wasm build: the page's
// state hash equals the core's own (header word 51), the snapshot reads the absorption fields of
// a real buffer, and an input log recorded through PhagoWorld replays to the same hash.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { Buttons, loadPhagoCore, type PhagoCore } from '../core/phago_core';
import { Camera } from '../render/camera';
import { InputLog } from './input_log';
import { levelJson, parseQualityDoc } from './quality';
import { stateHash, stateHashValue, takeSnapshot } from './snapshot';

const root = new URL('../../../', import.meta.url);
const read = (path: string) => readFileSync(fileURLToPath(new URL(path, root)), 'utf8');
const feed = read('tests/scenes/test-feed.json');
const quality = parseQualityDoc(read('public/quality.json'));

let core: PhagoCore;
beforeAll(async () => {
  core = await loadPhagoCore({ wasmBinary: readFileSync(fileURLToPath(new URL('web/src/core/generated/phago_core.wasm', root))) });
});

describe('the page and the core agree', () => {
  it('stateHash equals the hash the core writes into header word 51', () => {
    const w = core.createWorld(feed, 3);
    try {
      w.step(5);
      const s = w.state();
      const coreHash = s.hash;
      expect(coreHash).not.toBe(0);
      expect(stateHashValue(s)).toBe(coreHash);
      expect(stateHash(s)).toMatch(/^[0-9a-f]{8}$/);
    } finally {
      w.destroy();
    }
  });

  it('the same seed gives the same hash at frame 0 and after the same steps; another seed another', () => {
    const run = (seed: number) => {
      const w = core.createWorld(feed, seed);
      try {
        w.setQuality(levelJson(quality.levels[2]!));
        w.step(0);
        const h0 = stateHash(w.state());
        w.setInput(10, 0, Buttons.MOVE);
        w.step(16);
        return [h0, stateHash(w.state())];
      } finally {
        w.destroy();
      }
    };
    expect(run(5)).toEqual(run(5));
    expect(run(5)[0]).not.toBe(run(6)[0]);
  });

  it('the snapshot reads absorption from a real buffer: agar goes inside, Q consumes it, the area grows', () => {
    const w = core.createWorld(feed, 1);
    try {
      w.step(0);
      const camera = new Camera(10);
      const snap = () =>
        takeSnapshot({
          state: w.state(),
          camera,
          error: null,
          notice: null,
          mode: 'simulation',
          appState: 'playing',
          score: 0,
          timeLeft: null,
          timeLimit: null,
          best: null,
          seed: 1,
          scene: 'test-feed',
          hashAtStart: null,
          quality: 'high',
          qualityAuto: false,
          hints: false,
          optics: 'brightfield',
        });
      const s0 = snap();
      expect(s0.counts.rigidCells).toBe(2);
      expect(s0.nearestAgar!.distance).toBeLessThan(15);
      let s = s0;
      for (let i = 0; i < 60 && s.absorbed.agar === 0; i++) {
        w.setInput(40, 0, Buttons.MOVE);
        w.step(10);
        s = snap();
      }
      expect(s.absorbed.agar).toBeGreaterThan(0);
      for (let i = 0; i < 60 && s.consumed.agar === 0; i++) {
        w.setInput(40, 0, Buttons.CONSUME);
        w.step(10);
        s = snap();
      }
      expect(s.consumed.agar).toBeGreaterThan(0);
      expect(s.player!.area).toBeGreaterThan(s0.player!.area);
      expect(s.improper).toBe(0);
      expect(s.leaked).toBe(0);
    } finally {
      w.destroy();
    }
  });

  it('an input log recorded through PhagoWorld replays to the same hash', () => {
    const log = new InputLog('test-feed', 9);
    const w = core.createWorld(feed, 9);
    w.recorder = log;
    let expected: number;
    try {
      w.setQuality(levelJson(quality.levels[1]!));
      w.step(0);
      for (let f = 0; f < 30; f++) {
        w.setInput(-5 + f * 0.3, f % 7, f < 20 ? Buttons.MOVE : Buttons.CONSUME);
        w.setView(-20 + f * 0.1, 0, 30, 20);
        w.step(1 + (f % 3));
      }
      expected = stateHashValue(w.state());
    } finally {
      w.destroy();
    }
    const doc = log.toJSON({ step: w.steps, hash: expected });
    expect(doc.entries[0]![0]).toBe('q');
    // Replay the way docs/replay.md says: entries of step s, then one step.
    const r = core.createWorld(feed, doc.seed);
    try {
      let next = 0;
      for (let step = 0; ; step++) {
        while (next < doc.entries.length && doc.entries[next]![1] === step) {
          const [kind, , ...a] = doc.entries[next++]!;
          if (kind === 'i') r.setInput(a[0] as number, a[1] as number, a[2] as number);
          else if (kind === 'v') r.setView(a[0] as number, a[1] as number, a[2] as number, a[3] as number);
          else r.setQuality(JSON.stringify(a[0]));
        }
        if (step === doc.final.step) break;
        r.step(1);
      }
      r.step(0);
      expect(stateHashValue(r.state())).toBe(expected);
    } finally {
      r.destroy();
    }
  });
});
