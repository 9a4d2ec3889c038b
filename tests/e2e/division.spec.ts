// Cell division in the real page (issue 16): Space divides the simulation's starting cell, the
// snapshot lists both daughters, the HUD counts them and the camera frames them. Screenshots of
// the sequence go to test-results/division-*.png (docs/division-sequence.png is made from them).
import { expect, test } from '@playwright/test';
import { mainCanvas, snapshot, waitForRunning, waitSimSeconds } from './helpers';

test('Space divides the simulation cell in two; both are listed, counted and in view', async ({ page }, info) => {
  await page.goto('/?mode=simulation');
  await waitForRunning(page, 10);
  const before = await snapshot(page);
  expect(before.playerCells).toHaveLength(1);
  expect(before.playerCells[0]!.canDivide, 'the simulation cell can divide at once').toBe(true);
  await (await mainCanvas(page)).hover();
  await page.keyboard.down('Space');
  await waitSimSeconds(page, 0.1);
  await page.keyboard.up('Space');
  for (let k = 0; k < 6; k++) {
    await page.screenshot({ path: info.outputPath(`division-${k}.png`) });
    await waitSimSeconds(page, 0.3);
  }
  await waitSimSeconds(page, 0.6);
  const after = await snapshot(page);
  await page.screenshot({ path: info.outputPath('division-6.png') });
  expect(after.playerCells, 'two player cells after the split').toHaveLength(2);
  const [a, b] = after.playerCells;
  expect(a!.particles + b!.particles, 'no particle created or lost').toBe(before.playerCells[0]!.particles);
  for (const c of after.playerCells) expect(c.area / before.playerCells[0]!.area).toBeGreaterThan(0.4);
  expect(after.leaked).toBe(0);
  expect(after.improper).toBe(0);
  await expect(page.locator('#hud-cells')).toHaveText('2 cells');
  // Both centroids are on screen.
  const view = page.viewportSize()!;
  for (const c of after.playerCells) {
    const sx = (c.x - after.camera.x) * after.camera.zoom + view.width / 2;
    const sy = -(c.y - after.camera.y) * after.camera.zoom + view.height / 2;
    expect(sx).toBeGreaterThan(0);
    expect(sx).toBeLessThan(view.width);
    expect(sy).toBeGreaterThan(0);
    expect(sy).toBeLessThan(view.height);
  }
});
