// Same scene, same seed, same inputs: the same world. A session played in the page (mouse crawl,
// Q held, the camera's view rectangles, the quality level) is recorded as an input log
// (window.phago.inputLog(), docs/replay.md); replayed headless in Node on the same wasm build by
// scripts/replay.mjs, one step at a time, it ends on the page's state hash.
import { expect, test } from '@playwright/test';
import { holdKey, openAt, pastNearestAgar, snap, steer, until } from './game_helpers';
// @ts-expect-error: a plain ES module script without type declarations
import { replay } from '../../scripts/replay.mjs';

test.use({ viewport: { width: 480, height: 300 } });

interface Log {
  scene: string;
  seed: number;
  entries: [string, number, ...unknown[]][];
  final: { step: number; hash: number };
}

test('a session played in the page replays in Node to the same state hash', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=test-feed&seed=5&quality=medium');
  await steer(page, pastNearestAgar, (s) => s.time > 1.5, 60_000, 'crawling');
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
  expect(await replay(log)).toMatchObject({ step: log.final.step, hash: log.final.hash });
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
  expect(await replay(log)).toMatchObject({ step: log.final.step, hash: log.final.hash });
});
