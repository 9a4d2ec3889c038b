// The consumption marker (an amber chevron, docs/game.md) goes over the paramecium the player has
// swallowed: the renderer finds it by the soft body's `owner` field (docs/state-buffer.md), and
// shows none before or once it is eaten, with the key label above it. Amber and white pixels are
// counted in Node from the screenshots (tests/e2e/png.ts).
import { expect, test } from '@playwright/test';
import { holdKey, openAt, pastNearestParamecium, steer, until } from './game_helpers';
import { saturatedPixels } from './png';

test.use({ viewport: { width: 640, height: 400 } });

test('the consumption marker goes over the paramecium the player swallowed, found by its owner field, with the key label above it', async ({
  page,
}, testInfo) => {
  const picture = (name: string) => page.locator('#view canvas').screenshot({ path: testInfo.outputPath(name) });
  const s0 = await openAt(page, '/?mode=game&scene=test-swallow&timeLimit=300');
  expect(s0.hints).toBe(true);
  const before = await picture('before.png');
  expect(saturatedPixels(before, 'amber'), 'no marker before anything is inside').toBeLessThan(5);
  expect(saturatedPixels(before, 'white'), 'no key label before anything is inside').toBeLessThan(5);
  const inside = await steer(page, pastNearestParamecium, (s) => s.absorbed.rigidCells >= 1, 90_000, 'swallowing the paramecium');
  expect(inside.absorbed.rigidCells).toBe(1);
  await page.waitForTimeout(400);
  const marker = await picture('marker.png');
  expect(saturatedPixels(marker, 'amber'), 'the amber chevron over the swallowed cell').toBeGreaterThan(30);
  // The key label ("hold Q", marker_text.ts) above it: white text, which nothing else on the slide is.
  expect(saturatedPixels(marker, 'white'), 'the key label over the chevron').toBeGreaterThan(40);
  // Eaten: the marker goes; the grown cytoplasm (generation 1) is drawn in its own tint (grown.png).
  const eaten = await holdKey(page, 'q', (s) => s.consumed.rigidCells >= 1, 60_000, 'consuming the paramecium');
  await until(page, (s, a) => s.player!.area > a + 5, inside.player!.area, 20_000, 'growth');
  expect(eaten.absorbed.rigidCells).toBe(0);
  // The meal's "+N" (amber too) rises over the world and under the score box; the cortex cell
  // grows at once, so the growth wait can end while it shows. Wait for both to fade.
  await until(page, (s) => s.scorePopups === 0, null, 20_000, 'the score popup over the world fades');
  await expect(page.locator('#hud-gain'), 'the "+N" under the score box fades').toHaveText('');
  expect(saturatedPixels(await picture('grown.png'), 'amber'), 'no marker once eaten').toBeLessThan(5);
});
