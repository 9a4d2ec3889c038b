// Same scene, same seed, same inputs: the same world. A session played in the page (mouse crawl,
// Q held, the camera's view rectangles, the quality level) is recorded as an input log
// (window.phago.inputLog(), docs/replay.md); replayed headless in Node on the same wasm build, one
// step at a time, it ends on the page's state hash.
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { HeaderWord } from '../../web/src/core/state_layout';
import { holdKey, openAt, pastTarget, snap, steer, until } from './game_helpers';

test.use({ viewport: { width: 480, height: 300 } });

interface Log {
  scene: string;
  seed: number;
  entries: [string, number, ...unknown[]][];
  final: { step: number; hash: number };
}

/** docs/replay.md: apply the entries of step s, then step once, for s = 0 … final.step − 1, then
 * the entries of final.step. Ends with step(0), as the page does when it pauses, so the events of
 * the last call (which depend on how steps were grouped into calls) are not part of the hash. */
async function replay(log: Log): Promise<{ step: number; hash: number }> {
  const gen = new URL('../../web/src/core/generated/', import.meta.url);
  const { default: create } = await import(new URL('phago_core.js', gen).href);
  const m = await create({ wasmBinary: readFileSync(new URL('phago_core.wasm', gen)) });
  const withString = (text: string, f: (p: number, n: number) => number) => {
    const n = m.lengthBytesUTF8(text),
      p = m._malloc(n + 1);
    m.stringToUTF8(text, p, n + 1);
    try {
      return f(p, n);
    } finally {
      m._free(p);
    }
  };
  const scene = readFileSync(new URL(`../scenes/${log.scene}.json`, import.meta.url), 'utf8');
  const w = withString(scene, (p, n) => m._phago_world_create(p, n, log.seed >>> 0));
  expect(w).toBeGreaterThan(0);
  let next = 0;
  for (let step = 0; ; step++) {
    while (next < log.entries.length && log.entries[next]![1] === step) {
      const [kind, , ...a] = log.entries[next++]!;
      const rc =
        kind === 'i'
          ? m._phago_world_set_input(w, a[0], a[1], a[2])
          : kind === 'v'
            ? m._phago_world_set_view(w, a[0], a[1], a[2], a[3])
            : withString(JSON.stringify(a[0]), (p, n) => m._phago_world_set_quality(w, p, n));
      expect(rc, `${kind} at step ${step}`).toBe(0);
    }
    if (step === log.final.step) break;
    m._phago_world_step(w, 1);
  }
  m._phago_world_step(w, 0);
  const b = m._phago_world_state(w) >>> 2;
  const out = { step: m.HEAPU32[b + HeaderWord.frame] as number, hash: m.HEAPU32[b + HeaderWord.hash] as number };
  m._phago_world_destroy(w);
  return out;
}

test('a session played in the page replays in Node to the same state hash', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=test-feed&seed=5&quality=medium');
  await steer(
    page,
    (s) => (s.nearestAgar ? pastTarget(s, s.nearestAgar.x, s.nearestAgar.y) : null),
    (s) => s.time > 1.5,
    60_000,
    'crawling',
  );
  await holdKey(page, 'q', (s) => s.time > 2.2, 30_000, 'holding Q');
  await page.keyboard.press('Escape');
  await until(page, (s) => s.state === 'paused', null, 10_000, 'paused');
  const { log, s } = await page.evaluate(() => {
    const w = window as unknown as { phago: { inputLog(): unknown; snapshot(): { frame: number; hash: string } } };
    return { log: w.phago.inputLog() as Log, s: w.phago.snapshot() };
  });
  expect(log.scene).toBe('test-feed');
  expect(log.seed).toBe(5);
  expect(log.final.step).toBe(s.frame);
  expect(log.final.hash.toString(16).padStart(8, '0')).toBe(s.hash);
  expect([...new Set(log.entries.map((e) => e[0]))].sort()).toEqual(['i', 'q', 'v']);
  expect(await replay(log)).toEqual({ step: log.final.step, hash: log.final.hash });
  expect((await snap(page)).error).toBeNull();
});

test('a session steered with the arrow keys logs its goals and replays in Node to the same state hash', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=test-feed&seed=5&quality=medium');
  const before = await snap(page);
  await page.keyboard.down('ArrowRight');
  await page.keyboard.down('ArrowUp');
  await until(page, (s) => s.time > 1.5, null, 60_000, 'crawling up-right');
  await page.keyboard.up('ArrowUp');
  await page.keyboard.up('ArrowRight');
  await page.keyboard.press('Escape');
  await until(page, (s) => s.state === 'paused', null, 10_000, 'paused');
  const { log, s } = await page.evaluate(() => {
    const w = window as unknown as { phago: { inputLog(): unknown; snapshot(): { frame: number; hash: string; player: { x: number; y: number } } } };
    return { log: w.phago.inputLog() as Log, s: w.phago.snapshot() };
  });
  expect(s.player.x - before.player!.x, 'crawled right').toBeGreaterThan(1);
  expect(s.player.y - before.player!.y, 'crawled up').toBeGreaterThan(1);
  // The keys' goals went through set_input with MOVE held, up and to the right of the cell.
  const moves = log.entries.filter((e) => e[0] === 'i' && ((e[4] as number) & 1) === 1);
  expect(moves.length).toBeGreaterThan(0);
  // Frames may pass between the two key presses: the first goals can be straight right, level
  // with the cell; none points left or down, and with both keys held they point up.
  for (const [, , gx, gy] of moves) {
    expect(gx as number).toBeGreaterThan(before.player!.x);
    expect(gy as number).toBeGreaterThan(before.player!.y - 0.5);
  }
  expect(moves.some(([, , , gy]) => (gy as number) > before.player!.y + 1)).toBe(true);
  expect(await replay(log)).toEqual({ step: log.final.step, hash: log.final.hash });
});
