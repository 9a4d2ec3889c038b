// A session recorded as a page records it (inputs and views per frame, steps grouped into
// frames of varying size, a quality change) replays in Node to the same final state hash.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, it } from 'vitest';
import { HeaderWord } from '../../../web/src/core/state_layout';
import { createWorld, demoScene, loadCore } from './load_core';
// @ts-expect-error: a plain ES module script without type declarations
import { replay } from '../../../scripts/replay.mjs';

const quality = JSON.parse(readFileSync(fileURLToPath(new URL('../../../public/quality.json', import.meta.url)), 'utf8'));

it('a recorded session replays to the same hash', async () => {
  const m = await loadCore();
  const w = createWorld(m, demoScene, 5);
  const entries: unknown[][] = [];
  const header = () => m._phago_world_state(w) >>> 2;
  const stepNow = () => m.HEAPU32[header() + HeaderWord.frame]!;
  const f = Math.fround;
  const level = quality.levels[1];
  const setQuality = (l: object) => {
    const text = JSON.stringify(l),
      n = m.lengthBytesUTF8(text),
      p = m._malloc(n + 1);
    m.stringToUTF8(text, p, n + 1);
    expect(m._phago_world_set_quality(w, p, n)).toBe(0);
    m._free(p);
    entries.push(['q', stepNow(), l]);
  };
  setQuality(level);
  let seed = 7;
  const rand = () => (seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32;
  for (let frame = 0; frame < 150; frame++) {
    if (frame === 90) setQuality(quality.levels[2]);
    const x = f(rand() * 120 - 60),
      y = f(rand() * 80 - 40),
      buttons = rand() < 0.8 ? 1 : 3;
    m._phago_world_set_input(w, x, y, buttons);
    entries.push(['i', stepNow(), x, y, buttons]);
    const vx = f(rand() * 40 - 20),
      vy = f(rand() * 20 - 10);
    m._phago_world_set_view(w, vx, vy, 42.5, 26.5);
    entries.push(['v', stepNow(), vx, vy, 42.5, 26.5]);
    m._phago_world_step(w, Math.floor(rand() * 4)); // 0..3 steps a frame, as a real frame loop
  }
  m._phago_world_step(w, 0); // as a recorder ends: the hash without the last call's events
  const final = { step: stepNow(), hash: m.HEAPU32[header() + HeaderWord.hash]! };
  m._phago_world_destroy(w);
  expect(final.step).toBeGreaterThan(150);
  const log = { format: 'phago-input-log', version: 1, scene: 'demo', seed: 5, entries, final };
  const replayed = await replay(log);
  expect({ step: replayed.step, hash: replayed.hash }).toEqual(final);
  // And it is not trivially equal: another seed ends elsewhere.
  expect((await replay({ ...log, seed: 6 })).hash).not.toBe(final.hash);
}, 120_000);
