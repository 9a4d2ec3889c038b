// The drawn membrane stays a simple curve where the chain bends sharply (issue 11): a crawling
// cell's trailing edge bends its chain, and the rim the renderer drew (snapshot().rims, computed
// from the mesh the last frame uploaded) must not cross itself; nor must the red cells' outlines
// it squeezes.
import { expect, test } from '@playwright/test';
import { screenOf, snapshot, waitForRunning, waitSimSeconds } from './helpers';

test('a crawling cell sharply bent at its trailing edge draws a rim with no self-intersection', async ({ page }, info) => {
  await page.goto('/?mode=simulation');
  await waitForRunning(page, 10);
  const start = await snapshot(page);
  const at = await screenOf(page, start.player!.x, start.player!.y);
  await page.mouse.move(Math.min(at.box.x + at.box.width - 10, at.x + 300), at.y);
  await page.mouse.down();
  let sharpest = 0,
    samples = 0;
  const t0 = start.time;
  for (;;) {
    const s = await snapshot(page);
    const rims = s.rims;
    expect(rims, 'snapshot().rims').not.toBeNull();
    expect(rims!.cells).toBeGreaterThan(0);
    expect(rims!.crossings, `rim crossings at t=${s.time.toFixed(2)} (chain turn ${rims!.sharpestChainTurn.toFixed(0)}°)`).toBe(0);
    expect(rims!.platelets).toBeGreaterThan(0);
    expect(rims!.plateletFolds, `red cells drawn folded at t=${s.time.toFixed(2)}`).toBe(0);
    // A round red cell's outline turns 9° a point; a pointed corner (a squeezed cell) much more.
    expect(rims!.plateletSharpestTurn, `sharpest red cell corner at t=${s.time.toFixed(2)}`).toBeLessThan(35);
    sharpest = Math.max(sharpest, rims!.sharpestChainTurn);
    samples++;
    if (s.time > t0 + 6) break;
    await page.waitForTimeout(150);
  }
  // The physics bends the chain sharply while it crawls: the case the rim used to fold in.
  expect(sharpest, `sharpest chain turn over ${samples} samples`).toBeGreaterThan(45);
  // Zoomed in 2× on the trailing edge, for a look.
  const z0 = (await snapshot(page)).camera.zoom;
  await page.mouse.move(at.x, at.y);
  for (let i = 0; i < 3; i++) await page.mouse.wheel(0, -155);
  await expect.poll(async () => (await snapshot(page)).camera.zoom).toBeGreaterThan(z0 * 1.9);
  await waitSimSeconds(page, 0.3);
  const rims = (await snapshot(page)).rims;
  expect(rims, 'snapshot().rims').not.toBeNull();
  expect(rims!.crossings).toBe(0);
  await page.mouse.up();
  await page.screenshot({ path: info.outputPath('membrane-2x.png') });
});
