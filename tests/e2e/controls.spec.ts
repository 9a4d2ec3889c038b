// Mouse and keyboard reach the simulation: the cell crawls toward a held cursor or with the
// arrow keys and WASD, - / + and the wheel zoom the camera.
import { expect, test, type Page } from '@playwright/test';
import { mainCanvas, screenOf, snapshot, waitForRunning, waitSimSeconds } from './helpers';

test.beforeEach(async ({ page }) => {
  await page.goto('/?mode=simulation');
  await waitForRunning(page, 10);
});

test('holding the left mouse to the right of the player cell makes it crawl right (player.x rises)', async ({ page }) => {
  const before = await snapshot(page);
  const at = await screenOf(page, before.player!.x, before.player!.y);
  // Well to the right of the cell, on the same height, inside the canvas.
  const x = Math.min(at.box.x + at.box.width - 10, at.x + Math.max(200, at.box.width * 0.3));
  const y = Math.min(Math.max(at.y, at.box.y + 10), at.box.y + at.box.height - 10);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await waitSimSeconds(page, 2.5);
  await page.mouse.up();
  const after = await snapshot(page);
  const dx = after.player!.x - before.player!.x;
  const dy = after.player!.y - before.player!.y;
  expect(dx, `player moved by (${dx.toFixed(2)}, ${dy.toFixed(2)})`).toBeGreaterThan(3);
  expect(Math.abs(dy)).toBeLessThan(dx);
  expect(after.leaked, 'particles outside their cell after the crawl').toBe(0);
});

test('without input the player cell stays put', async ({ page }) => {
  const before = await snapshot(page);
  const after = await waitSimSeconds(page, 1.5);
  expect(Math.hypot(after.player!.x - before.player!.x, after.player!.y - before.player!.y)).toBeLessThan(1.5);
});

test('pressing - zooms out and + zooms in (camera.zoom goes down, then up)', async ({ page }) => {
  await (await mainCanvas(page)).hover();
  const z0 = (await snapshot(page)).camera.zoom;
  await page.keyboard.down('Minus');
  await page.waitForTimeout(600);
  await page.keyboard.up('Minus');
  await expect.poll(async () => (await snapshot(page)).camera.zoom, { message: 'zoom after -' }).toBeLessThan(z0 * 0.97);
  await page.waitForTimeout(500); // let any smoothing settle
  const z1 = (await snapshot(page)).camera.zoom;
  await page.keyboard.down('Equal');
  await page.waitForTimeout(600);
  await page.keyboard.up('Equal');
  await expect.poll(async () => (await snapshot(page)).camera.zoom, { message: 'zoom after +' }).toBeGreaterThan(z1 * 1.03);
});

/** Holds `keys` for `seconds` of simulated time; returns how far the player moved. */
async function crawlWithKeys(page: Page, keys: string[], seconds: number) {
  const before = await snapshot(page);
  for (const k of keys) await page.keyboard.down(k);
  await waitSimSeconds(page, seconds);
  for (const k of keys) await page.keyboard.up(k);
  const after = await snapshot(page);
  return { dx: after.player!.x - before.player!.x, dy: after.player!.y - before.player!.y, zoom: after.camera.zoom / before.camera.zoom };
}

test('holding the right arrow makes the cell crawl right; D does the same and no longer zooms', async ({ page }) => {
  let m = await crawlWithKeys(page, ['ArrowRight'], 2.5);
  expect(m.dx, `moved by (${m.dx.toFixed(2)}, ${m.dy.toFixed(2)})`).toBeGreaterThan(3);
  expect(Math.abs(m.dy)).toBeLessThan(m.dx);
  m = await crawlWithKeys(page, ['d'], 2);
  expect(m.dx, `D moved by (${m.dx.toFixed(2)}, ${m.dy.toFixed(2)})`).toBeGreaterThan(2);
  expect(m.zoom).toBeCloseTo(1, 2);
});

test('W and A together crawl diagonally up-left; the cell stops when the keys are let go', async ({ page }) => {
  const m = await crawlWithKeys(page, ['w', 'a'], 3);
  expect(m.dx, `moved by (${m.dx.toFixed(2)}, ${m.dy.toFixed(2)})`).toBeLessThan(-1.5);
  expect(m.dy).toBeGreaterThan(1.5);
  const rest = await crawlWithKeys(page, [], 1.5);
  expect(Math.hypot(rest.dx, rest.dy), 'drift after letting go').toBeLessThan(1.5);
});

test('the mouse wheel zooms: scrolling down zooms out, scrolling up zooms in', async ({ page }) => {
  const canvas = await mainCanvas(page);
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const z0 = (await snapshot(page)).camera.zoom;
  for (let i = 0; i < 3; i++) await page.mouse.wheel(0, 200);
  await expect.poll(async () => (await snapshot(page)).camera.zoom, { message: 'zoom after wheel down' }).toBeLessThan(z0 * 0.97);
  await page.waitForTimeout(500);
  const z1 = (await snapshot(page)).camera.zoom;
  for (let i = 0; i < 3; i++) await page.mouse.wheel(0, -200);
  await expect.poll(async () => (await snapshot(page)).camera.zoom, { message: 'zoom after wheel up' }).toBeGreaterThan(z1 * 1.03);
});
