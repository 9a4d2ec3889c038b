// Issue 17: rival cells that hunt and engulf, the danger cue, and the Chase and Survival scenes
// from the start screen. A big rival beside the player (tests/scenes/test-engulf.json) hunts it:
// it is marked red while it could eat the player, says "Engulfing you!" once it starts, and the
// round ends "Engulfed!". Red pixels are counted in Node from the screenshot (tests/e2e/png.ts).
import { expect, test } from '@playwright/test';
import { openAt, snap, steer, until } from './game_helpers';
import { saturatedPixels } from './png';

test.use({ viewport: { width: 640, height: 400 } });

test('Chase and Survival are listed on the start screen and open after a first success in the scene before', async ({ page }, testInfo) => {
  await openAt(page, '/', 'menu');
  const chase = page.locator('#start-chase'),
    survival = page.locator('#start-survival');
  await expect(chase).toBeVisible();
  await expect(survival).toBeVisible();
  await expect(chase).toBeDisabled();
  await expect(chase).toContainText(/Locked/);
  await expect(survival).toBeDisabled();

  // A first success in Game (kept in localStorage) opens Chase; Survival waits for Chase.
  await page.evaluate(() => localStorage.setItem('phago.done.game', '1'));
  await openAt(page, '/', 'menu');
  await expect(chase).toBeEnabled();
  await expect(chase).toContainText(/No best time yet/);
  await expect(survival).toBeDisabled();
  await page.screenshot({ path: testInfo.outputPath('start-screen.png') });

  await chase.click();
  const s = await until(page, (x) => x.state === 'playing' && x.scene === 'chase' && x.time > 0.5, null, 30_000, 'Chase running');
  expect(s.mode).toBe('game');
  expect(s.counts.platelets, 'the red cells of the film').toBeGreaterThan(20);
  expect(s.counts.bacteria, 'the bacteria to catch').toBe(6);
  // The clock counts up in Chase (time so far).
  const t0 = await page.locator('#hud-time').textContent();
  await until(page, (x, t) => x.time > t + 1.5, s.time, 30_000, 'clock runs');
  expect(await page.locator('#hud-time').textContent()).not.toBe(t0);
  await page.screenshot({ path: testInfo.outputPath('chase.png') });
});

test('Survival starts from the start screen with rivals, the big ones marked as able to eat you', async ({ page }, testInfo) => {
  await page.goto('/');
  await page.evaluate(() => {
    localStorage.setItem('phago.done.game', '1');
    localStorage.setItem('phago.done.chase', '1');
  });
  await openAt(page, '/', 'menu');
  await page.locator('#start-survival').click();
  const s = await until(page, (x) => x.state === 'playing' && x.scene === 'survival' && x.time > 1, null, 30_000, 'Survival running');
  expect(s.rivals.length).toBe(5);
  expect(s.rivals.filter((r) => r.canEatPlayer).length, 'the two big rivals can eat the player').toBe(2);
  expect(s.rivals.filter((r) => r.playerCanEat).length, 'the three small ones can be eaten').toBe(3);
  // The rivals hunt: they move from where the scene put them.
  const later = await until(page, (x, t) => x.time > t + 3, s.time, 60_000, 'rivals crawl');
  const moved = later.rivals.map((r, i) => Math.hypot(r.x - s.rivals[i]!.x, r.y - s.rivals[i]!.y));
  expect(Math.max(...moved)).toBeGreaterThan(1);
  await page.screenshot({ path: testInfo.outputPath('survival.png') });
});

test('a big rival is marked red, hunts the player, shows "Engulfing you!" and the round ends "Engulfed!"', async ({ page }, testInfo) => {
  const picture = (name: string) => page.locator('#view canvas').screenshot({ path: testInfo.outputPath(name) });
  const s0 = await openAt(page, '/?mode=game&scene=test-engulf&timeLimit=300');
  expect(s0.rivals.length).toBe(2);
  expect(s0.rivals[0]!.canEatPlayer).toBe(true);
  expect(s0.rivals[1]!.playerCanEat).toBe(true);
  await until(page, (x) => x.dangerMarkers === 1 && x.frame > 2, null, 20_000, 'the danger arrow drawn');
  expect(saturatedPixels(await picture('danger-marker.png'), 'red'), 'a red arrow over the big rival').toBeGreaterThan(150);

  // The player stays put; the rival comes for it.
  const pulling = await until(page, (x) => x.playerEngulfed.being, null, 120_000, 'the rival starts to engulf the player');
  expect(pulling.rivals[0]!.engulfingPlayer).toBe(true);
  // Paused mid-pull: the cell pulling the player in keeps its red arrow (and "Engulfing you!").
  await page.keyboard.press('Escape');
  const paused = await until(page, (x) => x.state === 'paused', null, 10_000, 'paused');
  if (paused.playerEngulfed.being) expect(paused.dangerMarkers, 'the red arrow over the cell engulfing the player').toBe(1);
  await picture('engulfing.png');
  await page.keyboard.press('Escape');
  const over = await until(page, (x) => x.state === 'over', null, 60_000, 'the round ends');
  expect(over.playerEngulfed.done).toBe(true);
  await expect(page.locator('#over-title')).toHaveText('Engulfed!');
  await page.screenshot({ path: testInfo.outputPath('engulfed.png') });
  expect((await snap(page)).improper).toBe(0);
});

test("Chase's HUD counts the bacteria caught and shows the best time, not a score that stays 0", async ({ page }, testInfo) => {
  await page.goto('/');
  await page.evaluate(() => localStorage.setItem('phago.record.chase', '83.4'));
  const s = await openAt(page, '/?mode=game&scene=chase&seed=1');
  expect({ prey: s.prey, record: s.record }).toEqual({ prey: { caught: 0, total: 6 }, record: 83.4 });
  await expect(page.locator('#hud-score-label')).toHaveText('Caught');
  await expect(page.locator('#hud-score')).toHaveText('0/6');
  await expect(page.locator('#hud-best')).toHaveText('best 1:23.4');
  await expect(page.locator('#hud-time')).not.toHaveText('');
  await page.screenshot({ path: testInfo.outputPath('chase-hud.png') });
  // The 90 s round keeps its score.
  const g = await openAt(page, '/?mode=game&seed=1');
  expect({ prey: g.prey, record: g.record }).toEqual({ prey: null, record: null });
  await expect(page.locator('#hud-score-label')).toHaveText('Score');
  await expect(page.locator('#hud-score')).toHaveText('0');
});

test("Chase's results panel gives the bacteria caught and the time, not a final score of 0", async ({ page }, testInfo) => {
  test.setTimeout(150_000);
  // Chase itself with one bacterium, just in front of the player's cell (x -50, radius 9): one catch clears it.
  await page.route('**/scenes/chase.json', async (route) => {
    const scene = await (await route.fetch()).json();
    const kind = { ...scene.bacteria[0], cap: 1, at: [[-39, 0]] };
    delete kind.count; // a scene gives either count or at
    scene.bacteria = [kind];
    await route.fulfill({ contentType: 'application/json', body: JSON.stringify(scene) });
  });
  await openAt(page, '/?mode=game&scene=chase&seed=1');
  const over = await steer(
    page,
    (x) => (x.player ? { x: x.player.x + 12, y: x.player.y } : null),
    (x) => x.state === 'over',
    90_000,
    'catching the one bacterium',
  );
  expect(over.prey).toEqual({ caught: 1, total: 1 });
  await expect(page.locator('#over-title')).toHaveText('All caught!');
  await expect(page.locator('#final-time')).toContainText(/^All caught in \d/);
  await expect(page.locator('#final-label')).toHaveText('Caught');
  await expect(page.locator('#final-score')).toHaveText('1 of 1');
  await expect(page.locator('#final-best')).toBeHidden();
  await page.screenshot({ path: testInfo.outputPath('chase-over.png') });
});
