// Absorption and consumption through the real page (issue 3): steering the player into the
// nearest agar raises `absorbed`; holding Q then raises `consumed` and the player's area; a small
// paramecium pushed into is swallowed whole (the thesis's Figure 4.4 situation, screenshotted).
// No particle leaks and nothing enters improperly along the way.
import { expect, test } from '@playwright/test';
import { holdKey, openAt, pastNearestAgar, pastNearestParamecium, snap, steer, until } from './game_helpers';

test.use({ viewport: { width: 640, height: 400 } });

test('steering into the nearest agar raises absorbed; holding Q raises consumed and the player area', async ({ page }) => {
  const s0 = await openAt(page, '/?mode=simulation&scene=test-feed');
  expect(s0.absorbed).toEqual({ agar: 0, rigidCells: 0 });
  expect(s0.consumed).toEqual({ agar: 0, rigidCells: 0 });
  expect(s0.nearestAgar).not.toBeNull();
  const area0 = s0.player!.area;

  const inside = await steer(page, pastNearestAgar, (s) => s.absorbed.agar >= 1, 60_000, 'absorbing agar');
  expect(inside.absorbed.agar).toBeGreaterThanOrEqual(1);
  expect(inside.consumed.agar).toBe(0);
  expect(inside.player!.area, 'absorbing alone does not grow the cell').toBeCloseTo(area0, 3);

  const eaten = await holdKey(page, 'q', (s) => s.consumed.agar >= 1, 45_000, 'consuming');
  const grown = await until(page, (s, a) => s.player!.area > a, area0, 20_000, 'growth after consumption');
  expect(eaten.consumed.agar).toBeGreaterThanOrEqual(1);
  expect(grown.player!.area).toBeGreaterThan(area0);
  expect(grown.absorbed.agar).toBeLessThan(inside.absorbed.agar + 3);
  expect(grown.score, 'the sandbox keeps no score').toBe(0);
  expect(grown.leaked).toBe(0);
  expect(grown.improper).toBe(0);
});

test('a small paramecium pushed into is swallowed whole, then consumed (Figure 4.4 screenshot)', async ({ page }, testInfo) => {
  const s0 = await openAt(page, '/?mode=simulation&scene=test-swallow');
  expect(s0.counts.rigidCells).toBe(1);
  expect(s0.nearestRigidCell?.absorbable, 'the player is large enough for it').toBe(true);
  const area0 = s0.player!.area;

  const inside = await steer(page, pastNearestParamecium, (s) => s.absorbed.rigidCells >= 1, 90_000, 'swallowing the paramecium');
  expect(inside.absorbed.rigidCells).toBe(1);
  expect(inside.improper).toBe(0);
  await page.waitForTimeout(400);
  await page.screenshot({ path: testInfo.outputPath('rigid-cell-inside.png') });

  const eaten = await holdKey(page, 'q', (s) => s.consumed.rigidCells >= 1, 60_000, 'consuming the paramecium');
  expect(eaten.absorbed.rigidCells).toBe(0);
  const grown = await until(page, (s, a) => s.player!.area > a + 5, area0, 20_000, 'growth');
  expect(grown.player!.area).toBeGreaterThan(area0 + 5);
  expect((await snap(page)).leaked).toBe(0);
});
