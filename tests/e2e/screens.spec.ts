// The round and its screens (issue 11): what is still inside at the end is reported and its
// "hold Q" marker goes; holding Q with nothing inside answers; the help panel fits 1280×800 with
// its Back button (and focus ring) in view and nothing showing through; a touch screen sees touch
// words, not key caps, and a dimmed EAT button while there is nothing to eat; the canvas has a name;
// the start screen fits a short, wide screen (1280×640) and scrolls on a phone in landscape.
import { expect, test } from '@playwright/test';
import { openAt, pastNearestAgar, snap, steer, until } from './game_helpers';

test.describe('a short round', () => {
  // Small enough that SwiftShader keeps ~20-30 physics steps a second.
  test.use({ viewport: { width: 640, height: 400 } });

  test('time runs out with agar inside: the results say it was not digested, the hints go; Q with nothing inside answers', async ({ page }, info) => {
    await openAt(page, '/?mode=game&scene=test-feed&timeLimit=10');
    await expect(page.locator('#view canvas')).toHaveAttribute('role', 'img');
    await expect(page.locator('#view canvas')).toHaveAttribute('aria-label', /Microscope view/);
    await expect(page.locator('#hud-announce')).toHaveAttribute('aria-live', 'polite');

    await page.keyboard.down('q');
    await expect(page.locator('#hud-tip')).toHaveText(/^Nothing inside to digest/);
    await page.keyboard.up('q');
    await expect(page.locator('#hud-tip')).not.toHaveText(/^Nothing inside/);

    await steer(page, pastNearestAgar, (s) => s.absorbed.agar >= 1, 60_000, 'absorbing agar');
    expect((await snap(page)).hints).toBe(true);
    const over = await until(page, (s) => s.state === 'over', null, 60_000, 'round over');
    expect(over.absorbed.agar, 'agar still inside at the end').toBeGreaterThanOrEqual(1);
    expect(over.hints, 'the on-world hints ("hold Q") are off once time is up').toBe(false);
    const n = over.absorbed.agar;
    await expect(page.locator('#final-left-inside')).toContainText(`${n} agar pellet${n === 1 ? '' : 's'} still inside, not digested`);
    await expect(page.locator('#final-left-inside')).toContainText('+0');
    await page.screenshot({ path: info.outputPath('over-left-inside.png') });
  });
});

test.describe('desktop', () => {
  test.use({ viewport: { width: 1280, height: 800 } });

  test('the help panel fits 1280×800: Back stays in view with the focus, the tip does not show through', async ({ page }, info) => {
    await openAt(page, '/?mode=game&scene=test-feed&timeLimit=60');
    await expect(page.locator('#hud-tip')).toBeVisible();
    await page.keyboard.press('h');
    const help = page.locator('#help');
    await expect(help).toBeVisible();
    const back = page.locator('#help-close');
    await expect(back).toBeFocused();
    const vb = (await back.boundingBox())!,
      pb = (await help.boundingBox())!;
    expect(pb.y).toBeGreaterThanOrEqual(0);
    expect(pb.y + pb.height, 'panel bottom').toBeLessThanOrEqual(800);
    expect(vb.y + vb.height + 3, 'Back and its focus ring inside the panel').toBeLessThanOrEqual(pb.y + pb.height);
    expect(vb.y).toBeGreaterThanOrEqual(pb.y);
    await expect(page.locator('#hud-tip')).toBeHidden();
    await expect(help).toContainText('area 21 units²');
    await page.screenshot({ path: info.outputPath('help-1280.png') });
    // The content scrolls by keyboard too, and Back stays where it was.
    await page.locator('#help-content').focus();
    await page.keyboard.press('End');
    expect((await back.boundingBox())!.y).toBeCloseTo(vb.y, 0);
    await page.keyboard.press('Escape');
    await expect(help).toBeHidden();
  });
});

test.describe('phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

  test('a touch screen sees touch words on the start screen and a dimmed EAT until something is inside', async ({ page }, info) => {
    await openAt(page, '/?scene=test-feed', 'menu');
    const brief = page.locator('#start-brief');
    await expect(brief).toContainText('Touch and hold');
    await expect(brief).toContainText('EAT');
    expect(await brief.locator('kbd').count(), 'no key caps on a touch screen').toBe(0);
    await page.screenshot({ path: info.outputPath('phone-start.png') });

    await page.locator('#start-simulation').tap();
    await until(page, (s) => s.state === 'playing', null, 30_000, 'simulation running');
    const eat = page.locator('#touch-eat');
    await expect(eat).toBeVisible();
    await expect(eat).toHaveClass(/idle/);
    await expect(eat).toHaveAttribute('aria-disabled', 'true');
    await page.screenshot({ path: info.outputPath('phone-sim-eat-idle.png') });
  });
});

test.describe('short screens', () => {
  for (const [width, height] of [
    [1280, 640],
    [960, 640],
  ] as const) {
    test(`the whole start screen fits ${width}×${height}, its last buttons inside the view`, async ({ page }, info) => {
      await page.setViewportSize({ width, height });
      await openAt(page, '/', 'menu');
      const start = page.locator('#start');
      const box = (await start.boundingBox())!;
      expect(box.y).toBeGreaterThanOrEqual(0);
      expect(box.y + box.height, 'panel bottom').toBeLessThanOrEqual(height);
      for (const id of ['#start-game', '#start-lab', '#start-survival', '#start-brief', '#start-settings', '#start-help']) {
        const b = (await page.locator(id).boundingBox())!;
        expect(b.y + b.height, `${id} bottom`).toBeLessThanOrEqual(box.y + box.height);
      }
      expect(await start.evaluate((el) => el.scrollHeight - el.clientHeight), 'nothing hidden below').toBeLessThanOrEqual(1);
      await page.screenshot({ path: info.outputPath(`start-${width}x${height}.png`) });
    });
  }

  test('a phone in landscape (844×390) scrolls the start screen down to its last buttons', async ({ page }, info) => {
    await page.setViewportSize({ width: 844, height: 390 });
    await openAt(page, '/', 'menu');
    const start = page.locator('#start');
    expect(await start.evaluate((el) => getComputedStyle(el).overflowY)).toBe('auto');
    await start.evaluate((el) => el.scrollTo(0, el.scrollHeight));
    const box = (await start.boundingBox())!,
      help = (await page.locator('#start-help').boundingBox())!;
    expect(help.y + help.height).toBeLessThanOrEqual(box.y + box.height);
    expect(help.y).toBeGreaterThanOrEqual(box.y);
    await page.screenshot({ path: info.outputPath('start-844x390-scrolled.png') });
  });
});
