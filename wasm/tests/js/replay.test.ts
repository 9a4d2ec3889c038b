// A session recorded as a page records it (inputs and views per frame, steps grouped into
// frames of varying size, a quality change) replays in Node to the same final state hash.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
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

it('a corrupt, hand-edited or foreign log is refused before any step, naming what is wrong', async () => {
  const golden = JSON.parse(readFileSync(fileURLToPath(new URL('../../../tests/golden/low-demo.json', import.meta.url)), 'utf8'));
  const { final, entries } = golden as { final: { step: number; hash: number }; entries: unknown[][] };
  const bad: [string, object, RegExp][] = [
    ['another format', { ...golden, format: 'phago-scene' }, /not a phago-input-log version 1/],
    ['a later version', { ...golden, version: 2 }, /not a phago-input-log version 1/],
    ['no scene', { ...golden, scene: undefined }, /bad scene name/],
    ['a seed that is not one', { ...golden, seed: 'abc' }, /log\.seed must be an integer/],
    ['a negative seed', { ...golden, seed: -1 }, /log\.seed must be an integer/],
    ['no entries', { ...golden, entries: undefined }, /log\.entries must be a list/],
    ['entries out of order', { ...golden, entries: [...entries].reverse() }, /log\.entries\[1\]: step \d+ must be a whole step from/],
    [
      'an entry after the end',
      { ...golden, entries: [...entries, ['i', final.step + 1, 0, 0, 1]] },
      /must be a whole step from .* to \d+ \(log\.final\.step\)/,
    ],
    ['an input that is not numbers', { ...golden, entries: [['i', 0, 'x', null, 1], ...entries] }, /log\.entries\[0\]: an "i" entry carries 3 finite numbers/],
    ['a view short of a number', { ...golden, entries: [['v', 0, 1, 2, 3], ...entries] }, /an "v" entry carries 4 finite numbers/],
    ['an unknown entry', { ...golden, entries: [['z', 0], ...entries] }, /unknown entry \["z",0\]/],
    ['a hash that is not one', { ...golden, final: { ...final, hash: 'deadbeef' } }, /log\.final\.hash must be a 32-bit unsigned integer/],
  ];
  for (const [what, log, message] of bad) await expect(replay(log), what).rejects.toThrow(message);
  // The log itself passes, and replays to its hash.
  expect((await replay(golden)).hash).toBe(final.hash);
}, 60_000);

it('scripts/replay.mjs answers a file that is not a log with one line and exit code 2, not a stack trace', () => {
  const dir = mkdtempSync(join(tmpdir(), 'phago-replay-'));
  const script = fileURLToPath(new URL('../../../scripts/replay.mjs', import.meta.url));
  const run = (file: string) => spawnSync(process.execPath, [script, file], { encoding: 'utf8' });
  writeFileSync(join(dir, 'truncated.json'), '{"format": "phago-input-log", "version": 1, "entr');
  writeFileSync(join(dir, 'scene.json'), JSON.stringify({ format: 'phago-scene', version: 1 }));
  for (const [file, message] of [
    ['truncated.json', /truncated\.json: .*JSON/],
    ['scene.json', /scene\.json: not a phago-input-log version 1$/],
    ['missing.json', /missing\.json: ENOENT/],
  ] as const) {
    const r = run(join(dir, file));
    expect(r.status, `${file}: ${r.stderr}`).toBe(2);
    expect(r.stderr.trim().split('\n'), file).toHaveLength(1);
    expect(r.stderr.trim()).toMatch(message);
  }
});
