// Bacteria and the chemistry overlay in the real page (issue 17): the bacteria scene lists its
// bacteria and chemical field in the snapshot, draws the rods, and key C lays a faint colour map
// of the field over the dish (the picture gains colour), and takes it off again.
import { expect, test } from '@playwright/test';
import { openAt, snap, until } from './game_helpers';
import { mainCanvas } from './helpers';
import { meanChroma } from './png';

test.use({ viewport: { width: 800, height: 520 } });

test('the bacteria scene reports its bacteria and field; C shows and hides the chemistry overlay', async ({ page }, testInfo) => {
  const s0 = await openAt(page, '/?mode=simulation&scene=bacteria&seed=2');
  expect(s0.counts.bacteria).toBeGreaterThanOrEqual(16);
  expect(s0.chemistry).toEqual({ columns: 80, rows: 55, attractants: 2, atPlayer: expect.any(Number) });
  const s1 = await until(page, (s) => s.time > 3 && (s.chemistry?.atPlayer ?? 0) > 0, null, 60_000, 'the signal reaching the player');
  expect(s1.improper).toBe(0);
  expect(s1.leaked).toBe(0);
  const canvas = await mainCanvas(page);
  const plain = await canvas.screenshot({ path: testInfo.outputPath('bacteria.png') });
  await page.keyboard.press('c');
  await page.waitForTimeout(500);
  const overlay = await canvas.screenshot({ path: testInfo.outputPath('chemistry-overlay.png') });
  const off = meanChroma(plain),
    on = meanChroma(overlay);
  expect(on, `mean chroma ${off.toFixed(1)} without the overlay, ${on.toFixed(1)} with it`).toBeGreaterThan(off + 2);
  await page.keyboard.press('c');
  await page.waitForTimeout(500);
  const again = meanChroma(await canvas.screenshot());
  expect(again, 'the overlay is off again').toBeLessThan(off + 1);
  expect((await snap(page)).error).toBeNull();
});

test('a scene without chemistry reports none and no bacteria', async ({ page }) => {
  const s = await openAt(page, '/?mode=simulation&scene=demo');
  expect(s.chemistry).toBeNull();
  expect(s.counts.bacteria).toBe(0);
});
