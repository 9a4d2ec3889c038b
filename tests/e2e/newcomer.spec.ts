// A new player's and a teacher's pass over the page: what the screens say must be what the page
// does, and nothing may cover what a player needs to read (the score, the scale bar, the lab's
// toolbar), on a desktop and on a phone.
import { expect, test, type Locator } from '@playwright/test';
import { holdKey, openAt, pastNearestParamecium, snap, steer, until } from './game_helpers';

type Box = { x: number; y: number; width: number; height: number };
/** Whether two boxes are apart on screen. */
const apart = (p: Box, q: Box) => !(p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height && q.y < p.y + p.height);

/** Whether two elements' boxes overlap on screen. */
async function overlap(a: Locator, b: Locator): Promise<boolean> {
  const p = (await a.boundingBox())!,
    q = (await b.boundingBox())!;
  return p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height && q.y < p.y + p.height;
}

test('the pause panel names the zoom keys that zoom (- +), not A D, which steer', async ({ page }) => {
  await openAt(page, '/?mode=game&scene=test-feed');
  await page.keyboard.press('Escape');
  const brief = page.locator('#pause .keys-brief');
  await expect(brief).toBeVisible();
  const text = (await brief.innerText()).replace(/\s+/g, ' ');
  const zoomKeys = /·\s*([^·]*?)\s*zoom/.exec(text)?.[1] ?? '';
  expect(zoomKeys.split(/\s+/), text).toEqual(['-', '+']);
  expect(text).toMatch(/WASD[^·]*crawl/);
});

test('the pause panel names Space for splitting, as the help does', async ({ page }) => {
  await openAt(page, '/?mode=game&scene=test-feed');
  await page.keyboard.press('Escape');
  const brief = page.locator('#pause .keys-brief');
  await expect(brief).toBeVisible();
  expect((await brief.innerText()).replace(/\s+/g, ' ')).toMatch(/· Space split ·/);
});

test("the help's rule for any paramecium gives the points of the example rows above it", async ({ page }) => {
  await openAt(page, '/?mode=game&scene=test-feed');
  await page.keyboard.press('h');
  const rows = page.locator('#help .scoring tr');
  await expect(rows.first()).toBeVisible();
  const cells = await rows.evaluateAll((trs) =>
    trs.map((tr) => ({ th: tr.querySelector('th')?.textContent ?? '', td: tr.querySelector('td')?.textContent ?? '' })),
  );
  const rule = cells.find((c) => c.th === 'Any paramecium')!.td;
  const m = /^(\d+) points \+ ([\d.]+) per unit² of area, rounded, at least (\d+)$/.exec(rule);
  expect(m, `the rule reads "${rule}"`).not.toBeNull();
  const [base, perArea, least] = [Number(m![1]), Number(m![2]), Number(m![3])];
  const examples = cells.filter(({ th }) => /^Paramecium \d+ units long \(area (\d+) units²\)$/.test(th));
  expect(examples.length).toBe(3);
  for (const { th, td } of examples) {
    const area = Number(/area (\d+)/.exec(th)![1]);
    // The row's area is rounded for display: the rule on it may differ from the row by a point.
    expect(Math.abs(Math.max(least, Math.round(base + perArea * area)) - Number(/^(\d+) points$/.exec(td)![1])), `${th}: ${td}`).toBeLessThanOrEqual(1);
  }
});

test('Chase, which has no agar, tells a new player to catch the bacteria, not to swallow agar', async ({ page }) => {
  await openAt(page, '/?mode=game&scene=chase');
  const tip = page.locator('#hud-tip');
  await expect(tip).toHaveText(/Hold the mouse button/);
  await page.keyboard.down('ArrowRight');
  await expect(tip).toHaveText('Push into the bacteria (the small rods) to catch them');
  await page.keyboard.up('ArrowRight');
  await page.keyboard.down('q');
  await expect(tip).toHaveText(/^Nothing inside to digest: catch a bacterium/);
  await page.keyboard.up('q');
});

test('Space on a cell too small to divide says so on the tip line, in the game and in the simulation', async ({ page }, info) => {
  // The game's cell starts just short of twice the scene's division.minArea (111): it cannot divide yet.
  const s = await openAt(page, '/?mode=game&seed=1');
  expect(s.playerCells.map((c) => c.canDivide)).toEqual([false]);
  const tip = page.locator('#hud-tip');
  await page.keyboard.press('Space');
  await expect(tip).toHaveText(/^Too small to divide: a cell splits from 222 units², yours is \d+\. Eat to grow\.$/);
  await page.screenshot({ path: info.outputPath('split-too-small.png') });
  expect((await page.evaluate(() => window.phago!.snapshot())).playerCells).toHaveLength(1);
  // The hint gives the line back to the round's tips after a few seconds.
  await expect(tip).not.toHaveText(/Too small/, { timeout: 10_000 });
  // The simulation has no tip line but for the hint (the game's dish, the same small cell).
  await openAt(page, '/?mode=simulation&scene=game&seed=1');
  await expect(tip).toBeHidden();
  await page.keyboard.press('Space');
  await expect(tip).toHaveText(/^Too small to divide: a cell splits from 222 units²/);
  await expect(tip).toBeHidden({ timeout: 10_000 });
});

test("the simulation's split hint stands clear of its line of keys, whole and readable", async ({ page }, info) => {
  await openAt(page, '/?mode=simulation&scene=game&seed=1');
  await expect(page.locator('#help-line')).toBeVisible();
  await expect(page.locator('.scale-bar')).toBeVisible();
  await page.keyboard.press('Space');
  // The boxes are read in the page the moment the hint shows: it stays 3.5 s, a few slow round trips.
  const boxes = await page.waitForFunction(() => {
    const tipEl = document.getElementById('hud-tip')!;
    if (!/^Too small to divide/.test(tipEl.textContent ?? '') || tipEl.hidden) return null;
    const box = (el: Element) => {
      const r = el.getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    };
    return { tip: box(tipEl), keys: box(document.getElementById('help-line')!), bar: box(document.querySelector('.scale-bar')!) };
  });
  await page.screenshot({ path: info.outputPath('sim-split-hint.png') }); // the hint may be gone by now
  const { tip: t, keys: k, bar: b } = (await boxes.jsonValue())!;
  expect(apart(t, k), 'the hint over the line of keys').toBe(true);
  expect(apart(t, b), 'the hint over the scale bar').toBe(true);
});

test('Space on a cell holding a swallowed paramecium says to digest it first; digested, the cell divides', async ({ page }, info) => {
  // test-swallow's cell (radius 9) is big enough to divide at once, with a small paramecium in front.
  const s0 = await openAt(page, '/?mode=simulation&scene=test-swallow');
  expect(s0.playerCells.map((c) => c.canDivide)).toEqual([true]);
  await steer(page, pastNearestParamecium, (s) => s.absorbed.rigidCells >= 1, 90_000, 'swallowing the paramecium');
  const held = await snap(page);
  expect(held.playerCells.map((c) => c.canDivide)).toEqual([false]);
  const tip = page.locator('#hud-tip');
  await page.keyboard.press('Space');
  await expect(tip).toHaveText('Digest the paramecium first: a cell holding one divides once it is digested.');
  await page.screenshot({ path: info.outputPath('split-digest-first.png') });
  expect((await snap(page)).playerCells).toHaveLength(1);
  // Digested, the same press divides it.
  await holdKey(page, 'q', (s) => s.consumed.rigidCells >= 1, 60_000, 'digesting the paramecium');
  await until(page, (s) => s.playerCells[0]!.canDivide, null, 30_000, 'the digested cell may divide');
  await page.keyboard.press('Space');
  await until(page, (s) => s.playerCells.length === 2 || s.playerCells.some((c) => c.remodel === 'dividing'), null, 20_000, 'the split');
});

test('C on a slide without a chemical field says the overlay has nothing to show there; on one with a field it just shows', async ({ page }, info) => {
  // The lab's blood film has bacteria but no chemistry: C used to turn on an overlay that drew nothing.
  // The lab says it in its hint line under the toolbar: the tip line would run over the guide.
  const s = await openAt(page, '/?mode=lab&seed=1');
  expect(s.chemistry).toBeNull();
  const labHint = page.locator('#lab-hint');
  await expect(labHint).toHaveText(/^Steer:/);
  await page.keyboard.press('c');
  await expect(labHint).toHaveText(/^Chemistry overlay on, but this slide has no chemical field/);
  await page.screenshot({ path: info.outputPath('lab-no-chemistry.png') });
  expect(await overlap(labHint, page.locator('.lab-guide'))).toBe(false);
  await page.keyboard.press('c'); // off again: nothing to explain, and the tool's hint comes back
  await expect(labHint).toHaveText(/^Steer:/, { timeout: 10_000 });
  const tip = page.locator('#hud-tip');
  await expect(tip).toBeHidden();
  // The bacteria scene has one: the overlay shows and the tip line stays out of it.
  const b = await openAt(page, '/?mode=simulation&scene=bacteria&seed=2');
  expect(b.chemistry).not.toBeNull();
  await page.keyboard.press('c');
  await page.waitForTimeout(500);
  await expect(tip).toBeHidden();
});

test("the pond drop's speed button offers its own slow motion back, not a time-lapse", async ({ page }) => {
  await openAt(page, '/?mode=lab&scene=pond-drop');
  const speed = page.locator('#lab-speed');
  await expect(speed).toHaveText('Real time ×1');
  await speed.click();
  await expect(page.locator('.scale-bar')).toContainText('×1 real time');
  await expect(speed).toHaveText('Slow motion ×0.25');
  await speed.click();
  await expect(page.locator('.scale-bar')).toContainText('×0.25 slow motion');
});

test.describe('the FPS overlay (F) covers nothing a player needs', () => {
  test('in the game it sits under the score and the clock', async ({ page }) => {
    await openAt(page, '/?mode=game&scene=test-feed');
    await page.keyboard.press('f');
    const fps = page.locator('#fps');
    await expect(fps).toBeVisible();
    await expect(fps).not.toBeEmpty();
    expect(await overlap(fps, page.locator('#hud-game')), 'FPS overlay over the score and the clock').toBe(false);
  });

  test("in the lab it keeps off the toolbar, the tool's hint and the experiments", async ({ page }, info) => {
    await openAt(page, '/?mode=lab');
    await expect(page.locator('.lab-bar')).toBeVisible();
    await page.keyboard.press('f');
    const fps = page.locator('#fps');
    await expect(fps).toBeVisible();
    await expect(fps).not.toBeEmpty();
    for (const sel of ['.lab-bar', '.lab-hint', '.lab-guide', '.scale-bar']) {
      const el = page.locator(sel).first();
      if (await el.isVisible()) expect(await overlap(fps, el), `FPS overlay over ${sel}`).toBe(false);
    }
    await page.screenshot({ path: info.outputPath('lab-fps.png') });
  });
});

for (const [width, height] of [
  [390, 844],
  [844, 390],
] as const) {
  test.describe(`a phone, ${width}×${height}`, () => {
    test.use({ viewport: { width, height }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

    test('the tip line stands above the scale bar, not over it', async ({ page }, info) => {
      await openAt(page, '/?mode=game&scene=test-feed');
      const tip = page.locator('#hud-tip');
      await expect(tip).toHaveText(/Touch and hold/);
      const bar = page.locator('.scale-bar');
      await expect(bar).toBeVisible();
      await page.screenshot({ path: info.outputPath('phone-tip.png') });
      expect(await overlap(tip, bar)).toBe(false);
    });

    test('SPLIT is dimmed like EAT while a tap would divide nothing, and lit once it would', async ({ page }, info) => {
      const look = (sel: string) =>
        page.locator(sel).evaluate((el) => {
          const c = getComputedStyle(el);
          return { background: c.backgroundColor, border: c.borderColor };
        });
      // The game's cell starts too small to divide, with nothing inside: both buttons dimmed.
      const s = await openAt(page, '/?mode=game&scene=game&seed=1');
      expect(s.playerCells.map((c) => c.canDivide)).toEqual([false]);
      await page.touchscreen.tap(width / 2, height / 3);
      const split = page.locator('#touch-split');
      await expect(split).toBeVisible();
      await expect(split).toHaveClass(/idle/);
      await page.screenshot({ path: info.outputPath('phone-split-dimmed.png') });
      expect(await look('#touch-split')).toEqual(await look('#touch-eat'));
      // The simulation's cell can divide at once: SPLIT is lit, in its own colour.
      await openAt(page, '/?mode=simulation&seed=1');
      await page.touchscreen.tap(width / 2, height / 3);
      await expect(split).toBeVisible();
      await expect(split).not.toHaveClass(/idle/);
      expect((await look('#touch-split')).background).not.toEqual((await look('#touch-eat')).background);
    });
  });
}
