// Game mode (issue 4): start screen → Game → the HUD counts down; consuming agar scores the
// documented amount (docs/game.md: 10 points per agar); pause stops the clock (Esc, P, a hidden
// tab, a blurred window); the round ends at zero with the game-over panel and a best score that
// survives a reload; restart gives a fresh round, and the same seed gives the same world.
// Headless Chromium renders in software, so rounds are short (?timeLimit=) and the scene is small
// (tests/scenes/test-feed.json: agar right in front of the player).
import { expect, test } from '@playwright/test';
import { holdKey, openAt, pastNearestAgar, simSeconds, snap, steer, until } from './game_helpers';
import { greenPixels } from './png';

// Small enough that SwiftShader keeps ~20-30 physics steps a second.
test.use({ viewport: { width: 640, height: 400 } });

const AGAR_POINTS = 10; // docs/game.md, scoring table

test('the start screen explains the controls, Game starts a round and the HUD counts down', async ({ page }, testInfo) => {
  await openAt(page, '/?timeLimit=30', 'menu');
  const start = page.locator('#start');
  await expect(start).toBeVisible();
  await expect(start.locator('#start-game')).toContainText('Game');
  await expect(start.locator('#start-simulation')).toContainText('Simulation');
  await expect(start.locator('#start-lab')).toContainText('Lab');
  await expect(start).toContainText(/hold the mouse/i);
  await expect(start).toContainText(/Q/);
  await expect(start).toContainText(/30-second round/);
  let s = await snap(page);
  expect(s.state).toBe('menu');
  expect(s.frame, 'the world waits behind the start screen').toBe(0);

  // Keyboard only: the Game button has the focus, Enter starts the round.
  await expect(page.locator('#start-game')).toBeFocused();
  await page.keyboard.press('Enter');
  s = await until(page, (x) => x.state === 'playing' && x.mode === 'game' && x.time > 0, null, 30_000, 'round running');
  await expect(page.locator('#start')).toBeHidden();
  const hudTime = page.locator('#hud-time');
  await expect(hudTime).toBeVisible();
  await expect(page.locator('#hud-score')).toHaveText('0');
  const seconds = (t: string) => (t.includes(':') ? Number(t.split(':')[0]) * 60 + Number(t.split(':')[1]) : Number(t));
  const first = seconds((await hudTime.textContent())!);
  expect(first).toBeGreaterThan(25);
  expect(first).toBeLessThanOrEqual(30);
  const later = await simSeconds(page, 1.5);
  await expect.poll(async () => seconds((await hudTime.textContent())!), { message: 'HUD time after 1.5 simulated s' }).toBeLessThan(first);
  expect(later.timeLeft!).toBeLessThan(s.timeLeft!);
  expect(later.timeLeft! + later.time).toBeCloseTo(30, 3);
  await expect(page.locator('#hud-tip')).toBeVisible();
  await page.screenshot({ path: testInfo.outputPath('hud.png') });
});

test('an invalid ?timeLimit= gives a clear error naming the value', async ({ page }) => {
  await page.goto('/?mode=game&timeLimit=abc');
  await expect(page.getByText(/timeLimit.*abc.*seconds/)).toBeVisible();
  expect((await snap(page)).error).toMatch(/timeLimit/);
});

test('consuming agar raises the score by the documented amount; at zero the round ends, and the best score survives a reload', async ({ page }, testInfo) => {
  const s0 = await openAt(page, '/?mode=game&scene=test-feed&timeLimit=10');
  expect(s0.score).toBe(0);
  expect(s0.best).toBe(0);

  // Steer into the nearest agar until it is inside: absorbing alone scores nothing.
  const absorbed = await steer(page, pastNearestAgar, (s) => s.absorbed.agar >= 1, 60_000, 'absorbing agar');
  expect(absorbed.score, 'absorbing does not score').toBe(0);

  // Hold Q: consumption scores 10 points per agar.
  const eaten = await holdKey(page, 'q', (s) => s.consumed.agar >= 1 || s.state === 'over', 45_000, 'consuming agar');
  expect(eaten.consumed.agar).toBeGreaterThanOrEqual(1);
  const scored = await until(page, (s) => s.score > 0 || s.state === 'over', null, 10_000, 'score');
  expect(scored.score).toBe(AGAR_POINTS * scored.consumed.agar);
  await expect(page.locator('#hud-score')).toHaveText(String(scored.score));
  await expect(page.locator('#hud-announce'), 'the score is announced politely').toHaveText(`Score ${scored.score}`);

  // Let the clock run out.
  const over = await until(page, (s) => s.state === 'over', null, 60_000, 'round over');
  expect(over.timeLeft).toBe(0);
  expect(over.time).toBeCloseTo(10, 1);
  const panel = page.locator('#game-over');
  await expect(panel).toBeVisible();
  await expect(page.locator('#final-score')).toHaveText(String(over.score));
  await expect(page.locator('#final-best')).toContainText(/best/i);
  await expect(page.locator('#final-eaten')).toContainText(/agar/);
  expect(over.best).toBe(over.score);
  const frameAtEnd = over.frame;
  await page.waitForTimeout(800);
  expect((await snap(page)).frame, 'the world stops when the round is over').toBe(frameAtEnd);
  await page.screenshot({ path: testInfo.outputPath('game-over.png') });

  // The best score is kept in localStorage.
  await page.reload();
  const again = await openAt(page, '/?mode=game&scene=test-feed&timeLimit=10');
  expect(again.best).toBe(over.score);
  expect(again.score).toBe(0);
  await expect(page.locator('#hud-best')).toContainText(String(over.score));
});

test('Play again starts a fresh round without reloading; the same seed gives the same world, New dish another', async ({ page, browser }) => {
  const first = await openAt(page, '/?mode=game&scene=test-feed&timeLimit=1&seed=77');
  const over = await until(page, (s) => s.state === 'over', null, 45_000, 'round over');
  expect(over.frame).toBeGreaterThan(0);
  await page.evaluate(() => ((window as unknown as { marker: number }).marker = 42)); // survives only without a reload

  await page.getByRole('button', { name: 'Play again' }).click();
  const fresh = await until(page, (s) => s.state === 'playing', null, 20_000, 'playing again');
  // Checked at once: the fresh round lasts one simulated second, then its own end screen shows.
  await expect(page.locator('#game-over')).toBeHidden({ timeout: 1000 });
  expect(fresh.frame, 'a fresh world, not the old one').toBeLessThan(over.frame);
  expect(fresh.score).toBe(0);
  expect(fresh.timeLeft!).toBeGreaterThan(0);
  expect(fresh.hashAtStart, 'same seed, same world at frame 0').toBe(first.hashAtStart);
  expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBe(42);

  // Another page with the same seed builds the same world; another seed a different one.
  const other = await browser.newPage({ viewport: { width: 320, height: 200 } });
  const same = await openAt(other, '/?mode=game&scene=test-feed&timeLimit=1&seed=77');
  expect(same.hashAtStart).toBe(first.hashAtStart);
  const diff = await openAt(other, '/?mode=game&scene=test-feed&timeLimit=1&seed=78');
  expect(diff.hashAtStart).not.toBe(first.hashAtStart);
  await other.close();

  // New dish: a fresh round from a new seed, written into the URL.
  await until(page, (s) => s.state === 'over', null, 45_000, 'second round over');
  await page.getByRole('button', { name: 'New dish' }).click();
  const dish = await until(page, (s) => s.state === 'playing', null, 20_000, 'new dish');
  expect(dish.seed).not.toBe(77);
  expect(dish.hashAtStart).not.toBe(first.hashAtStart);
  expect(new URL(page.url()).searchParams.get('seed')).toBe(String(dish.seed));
});

test('pause stops the clock: Esc and P toggle it, a hidden tab and a blurred window pause by themselves', async ({ page }) => {
  await openAt(page, '/?mode=game&scene=test-feed&timeLimit=60');
  await simSeconds(page, 0.3);

  await page.keyboard.press('Escape');
  let paused = await until(page, (s) => s.state === 'paused' && s.paused, null, 10_000, 'paused by Esc');
  await expect(page.locator('#pause')).toBeVisible();
  await expect(page.locator('#pause')).toContainText(/Resume/);
  await page.waitForTimeout(1200);
  let still = await snap(page);
  expect(still.timeLeft).toBe(paused.timeLeft);
  expect(still.frame).toBe(paused.frame);

  await page.keyboard.press('p');
  await until(page, (s, t) => s.state === 'playing' && s.timeLeft! < t, paused.timeLeft!, 20_000, 'running after P');
  await expect(page.locator('#pause')).toBeHidden();

  // The tab is hidden: the game pauses itself.
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'hidden', configurable: true });
    Object.defineProperty(document, 'hidden', { value: true, configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  paused = await until(page, (s) => s.state === 'paused', null, 10_000, 'paused when hidden');
  await expect(page.locator('#pause-reason')).toContainText(/hidden/);
  await page.waitForTimeout(1000);
  still = await snap(page);
  expect(still.timeLeft).toBe(paused.timeLeft);
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'visible', configurable: true });
    Object.defineProperty(document, 'hidden', { value: false, configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  expect((await snap(page)).state, 'coming back does not resume by itself').toBe('paused');
  await page.getByRole('button', { name: 'Resume' }).click();
  await until(page, (s) => s.state === 'playing', null, 10_000, 'resumed by the button');

  // The window loses focus.
  await page.evaluate(() => window.dispatchEvent(new Event('blur')));
  await until(page, (s) => s.state === 'paused', null, 10_000, 'paused on blur');
  await expect(page.locator('#pause-reason')).toContainText(/focus/);
});

test('Simulation from the start screen: no score, no clock, no hints', async ({ page }) => {
  await openAt(page, '/?scene=test-feed', 'menu');
  await page.getByRole('link', { name: /Simulation/ }).click();
  const s = await until(page, (x) => x.state === 'playing' && x.frame > 3, null, 30_000, 'simulation running');
  expect(s.mode).toBe('simulation');
  expect(s.timeLeft).toBeNull();
  expect(s.score).toBe(0);
  await expect(page.locator('#hud-game')).toBeHidden();
  await expect(page.locator('#hud-tip')).toBeHidden();
  // Esc still pauses, and the pause panel reaches the help and the start screen.
  await page.keyboard.press('Escape');
  await until(page, (x) => x.state === 'paused', null, 10_000, 'paused');
  await page.getByRole('button', { name: /Controls/ }).click();
  await expect(page.locator('#help')).toBeVisible();
  await expect(page.locator('#help')).toContainText(/Esc/);
  await page.keyboard.press('Escape');
  await expect(page.locator('#pause')).toBeVisible();
  await page.getByRole('button', { name: 'Main menu' }).click();
  await until(page, (x) => x.state === 'menu', null, 10_000, 'back at the start screen');
  await expect(page.locator('#start')).toBeVisible();
});

test('green arrows mark the paramecia small enough to swallow in the game; the simulation shows none (screenshot)', async ({ page }, testInfo) => {
  const zoomedOut = async () => {
    await page.keyboard.down('Minus');
    await until(page, (s) => s.camera.zoom < 6, null, 20_000, 'zoomed out');
    await page.keyboard.up('Minus');
    await page.waitForTimeout(600);
  };
  // The view of the HUD and the tips: the dish, without the dark UI boxes (no green there either).
  const picture = () => page.locator('#view canvas').screenshot({ path: testInfo.outputPath('green-arrows.png') });

  await openAt(page, '/?mode=game&timeLimit=60');
  await zoomedOut();
  let s = await snap(page);
  expect(s.hints).toBe(true);
  expect(s.absorbableRigidCells, 'the game dish has paramecia small enough at the start').toBeGreaterThan(0);
  const game = greenPixels(await picture());
  expect(game, 'green arrow pixels in the game').toBeGreaterThan(40);
  await page.screenshot({ path: testInfo.outputPath('game-zoomed-out.png') });

  await openAt(page, '/?mode=simulation&scene=game');
  await zoomedOut();
  s = await snap(page);
  expect(s.hints).toBe(false);
  expect(s.absorbableRigidCells).toBeGreaterThan(0);
  const sim = greenPixels(await page.locator('#view canvas').screenshot());
  expect(sim, 'the simulation has no hints').toBeLessThan(5);
});
