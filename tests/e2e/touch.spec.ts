// Touch on a phone-sized viewport (issue 4): press and hold to crawl toward the finger, the
// on-screen EAT button consumes, two fingers pinch to zoom, and the UI text stays large enough.
// Touches go through the Chrome DevTools Protocol (Input.dispatchTouchEvent) so a finger can be
// held down, which page.touchscreen.tap cannot do.
import { expect, test, type Page } from '@playwright/test';
import { canvasBox, openAt, screenPoint, snap, until } from './game_helpers';

test.use({ viewport: { width: 320, height: 568 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

async function touch(page: Page) {
  const cdp = await page.context().newCDPSession(page);
  const send = (type: 'touchStart' | 'touchMove' | 'touchEnd', points: { x: number; y: number; id: number }[]) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p) => ({ x: p.x, y: p.y, id: p.id, radiusX: 6, radiusY: 6, force: 1 })) });
  return { send };
}

test('touch and hold makes the cell crawl toward the finger; EAT consumes; text is readable on a phone', async ({ page }, testInfo) => {
  const s0 = await openAt(page, '/?mode=game&scene=test-feed&timeLimit=120');
  const t = await touch(page);

  // Hold a finger to the right of the cell.
  const box = await canvasBox(page);
  const at = await screenPoint(page, s0, s0.player!.x + 14, s0.player!.y);
  await t.send('touchStart', [{ x: Math.min(at.x, box.x + box.width - 20), y: at.y, id: 1 }]);
  const moved = await until(page, (s, x0) => s.player!.x > x0 + 2 || s.absorbed.agar > 0, s0.player!.x, 60_000, 'crawl toward the finger');
  expect(moved.player!.x).toBeGreaterThan(s0.player!.x);
  await expect(page.locator('#touch-eat'), 'touch controls appear once a finger touches the view').toBeVisible();
  // Keep holding until the agar in front is swallowed.
  await until(page, (s) => s.absorbed.agar >= 1, null, 60_000, 'agar absorbed by a touch crawl');
  await expect(page.locator('#touch-eat'), 'EAT lights up once something is inside').not.toHaveClass(/idle/);
  await t.send('touchEnd', []);
  await page.screenshot({ path: testInfo.outputPath('phone-hud.png') });

  // Hold the on-screen EAT button.
  const eat = (await page.locator('#touch-eat').boundingBox())!;
  expect(eat.width).toBeGreaterThanOrEqual(44);
  await t.send('touchStart', [{ x: eat.x + eat.width / 2, y: eat.y + eat.height / 2, id: 2 }]);
  const eaten = await until(page, (s) => s.consumed.agar >= 1, null, 60_000, 'consumed with the EAT button');
  await t.send('touchEnd', []);
  expect(eaten.score).toBeGreaterThan(0);

  // Text large enough on a phone: HUD numbers, tips, buttons.
  const px = async (sel: string) => page.locator(sel).evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
  expect(await px('#hud-time')).toBeGreaterThanOrEqual(22);
  expect(await px('#hud-score')).toBeGreaterThanOrEqual(22);
  expect(await px('#hud-tip')).toBeGreaterThanOrEqual(14);
  const pause = (await page.locator('#hud-pause').boundingBox())!;
  expect(pause.height).toBeGreaterThanOrEqual(44);
  // The HUD fits on the screen.
  for (const sel of ['#hud-game', '#hud-tip', '#hud-pause', '#hud-mute', '#touch-eat']) {
    if (sel === '#hud-tip' && (await page.locator(sel).textContent()) === '') continue; // no tip once the player has scored and nothing goes on (ui/tips.ts)
    const b = (await page.locator(sel).boundingBox())!;
    expect(b.x, `${sel} left`).toBeGreaterThanOrEqual(0);
    expect(b.x + b.width, `${sel} right`).toBeLessThanOrEqual(320);
  }
  // The speaker button is finger-sized and clear of the pause button, the score and the clock.
  const mute = (await page.locator('#hud-mute').boundingBox())!;
  expect(mute.height).toBeGreaterThanOrEqual(44);
  type Box = { x: number; y: number; width: number; height: number };
  const apart = (a: Box, b: Box) => a.x >= b.x + b.width || b.x >= a.x + a.width || a.y >= b.y + b.height || b.y >= a.y + a.height;
  expect(apart(mute, pause), 'speaker clear of pause').toBe(true);
  expect(apart(mute, (await page.locator('#hud-game').boundingBox())!), 'speaker clear of the score and clock').toBe(true);
  await page.screenshot({ path: test.info().outputPath('phone-hud.png') });

  // The pause button works by touch; the pause panel's buttons are finger-sized.
  await page.locator('#hud-pause').tap();
  await until(page, (s) => s.state === 'paused', null, 10_000, 'paused by the button');
  const resume = (await page.getByRole('button', { name: 'Resume' }).boundingBox())!;
  expect(resume.height).toBeGreaterThanOrEqual(44);
  expect(await px('#pause-resume')).toBeGreaterThanOrEqual(15);
});

test('two fingers pinch to zoom', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=test-feed');
  const t = await touch(page);
  const box = await canvasBox(page);
  const cx = box.x + box.width / 2,
    cy = box.y + box.height / 2;
  const z0 = (await snap(page)).camera.zoom;
  await t.send('touchStart', [
    { x: cx - 40, y: cy, id: 1 },
    { x: cx + 40, y: cy, id: 2 },
  ]);
  for (let d = 40; d <= 130; d += 15) {
    await t.send('touchMove', [
      { x: cx - d, y: cy, id: 1 },
      { x: cx + d, y: cy, id: 2 },
    ]);
    await page.waitForTimeout(40);
  }
  await t.send('touchEnd', []);
  const zoomed = await until(page, (s, z) => s.camera.zoom > z * 1.3, z0, 20_000, 'zoom in after pinching out');
  expect(zoomed.camera.zoom).toBeGreaterThan(z0);
  // The pinch did not start a crawl.
  const p = (await snap(page)).player!;
  await page.waitForTimeout(1000);
  const q = (await snap(page)).player!;
  expect(Math.hypot(q.x - p.x, q.y - p.y)).toBeLessThan(1.5);
});

test('the start screen fits a phone and its text is large enough', async ({ page }) => {
  await openAt(page, '/?scene=test-feed', 'menu');
  const start = page.locator('#start');
  await expect(start).toBeVisible();
  const b = (await start.boundingBox())!;
  expect(b.width).toBeLessThanOrEqual(320);
  for (const sel of ['.brief li', '.mode-text', '#start-settings']) {
    const size = await page
      .locator(sel)
      .first()
      .evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
    expect(size, `${sel} font size`).toBeGreaterThanOrEqual(14);
  }
  const game = (await page.locator('#start-game').boundingBox())!;
  expect(game.height).toBeGreaterThanOrEqual(44);
  await page.locator('#start-game').tap();
  await until(page, (s) => s.state === 'playing' && s.mode === 'game', null, 30_000, 'game started by a tap');
});
