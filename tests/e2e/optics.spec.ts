// The imaging modes (issue 18, docs/optics.md): each renders a picture of its own (measured on the
// canvas's pixels), and the mode is chosen by ?optics=, the O key, the settings panel and the
// embed API; a bad ?optics= is a visible error.
import { expect, test, type Page } from '@playwright/test';
import { meanAbsDifference, pixelStats, type PixelStats } from './png';
import { mainCanvas, snapshot, waitForRunning, waitFrames } from './helpers';

const port = Number(process.env.PHAGO_E2E_PORT || 4173);
const site = `http://127.0.0.1:${port}`;
const MODES = ['brightfield', 'phase', 'darkfield', 'dic'] as const;

async function shot(page: Page): Promise<Buffer> {
  return (await mainCanvas(page)).screenshot();
}

/** Switches with the O key until the snapshot reports `mode`, then lets a few frames draw.
 * (Software WebGL draws the other modes at a frame or two a second on a loaded machine.) */
async function keyTo(page: Page, mode: string): Promise<void> {
  for (let i = 0; i < MODES.length && (await snapshot(page)).optics !== mode; i++) await page.keyboard.press('KeyO');
  expect((await snapshot(page)).optics).toBe(mode);
  await waitFrames(page, 3);
}

test('each imaging mode draws a picture of its own, none blank: bright field light, phase and DIC grey, dark field dark', async ({ page }, info) => {
  test.setTimeout(240_000);
  await page.goto('/?mode=simulation&seed=1');
  await waitForRunning(page, 10);
  const shots = new Map<string, Buffer>();
  const stats = new Map<string, PixelStats>();
  for (const mode of MODES) {
    await keyTo(page, mode);
    const png = await shot(page);
    shots.set(mode, png);
    stats.set(mode, pixelStats(png));
    await info.attach(`optics-${mode}.png`, { body: png, contentType: 'image/png' });
  }
  // How much the picture changes by itself in the time a switch takes (the cells move, the grain
  // jumps): the modes must differ from each other by far more.
  await waitFrames(page, 3);
  const drift = meanAbsDifference(shots.get('dic')!, await shot(page));
  for (const mode of MODES) {
    const s = stats.get(mode)!;
    expect(s.stdLuma, `${mode}: luminance spread`).toBeGreaterThan(mode === 'brightfield' ? 6 : 8);
    expect(s.detailedTiles, `${mode}: tiles with detail`).toBeGreaterThanOrEqual(8);
    expect(s.dominantShare, `${mode}: share of the commonest colour`).toBeLessThan(0.5);
  }
  expect(stats.get('brightfield')!.meanLuma).toBeGreaterThan(150);
  expect(stats.get('darkfield')!.meanLuma).toBeLessThan(60);
  for (const mode of ['phase', 'dic'] as const) {
    expect(stats.get(mode)!.meanLuma, `${mode}: a grey field`).toBeGreaterThan(70);
    expect(stats.get(mode)!.meanLuma, `${mode}: a grey field`).toBeLessThan(175);
  }
  for (const a of MODES)
    for (const b of MODES) {
      if (a >= b) continue;
      const d = meanAbsDifference(shots.get(a)!, shots.get(b)!);
      expect(d, `${a} against ${b} (drift ${drift.toFixed(1)})`).toBeGreaterThan(Math.max(6, 3 * drift));
    }
});

test('the mode follows ?optics=, the O key and the settings panel, and is remembered', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('/?mode=simulation&optics=darkfield');
  expect((await waitForRunning(page, 3)).optics).toBe('darkfield');
  await page.keyboard.press('KeyO');
  await expect.poll(async () => (await snapshot(page)).optics).toBe('dic');
  await page.keyboard.press('KeyO');
  await expect.poll(async () => (await snapshot(page)).optics).toBe('brightfield');
  // The panel is used in bright field, which software WebGL draws fastest (clicks wait for a
  // still frame).
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Settings' }).click();
  const select = page.locator('#setting-optics');
  await expect(select).toHaveValue('brightfield');
  await select.selectOption('phase');
  await expect.poll(async () => (await snapshot(page)).optics).toBe('phase');
  await page.keyboard.press('Escape'); // closes Settings
  await page.keyboard.press('Escape'); // resumes
  await expect.poll(async () => (await snapshot(page)).state).toBe('playing');
  await page.goto('/?mode=simulation');
  expect((await waitForRunning(page, 3)).optics, 'remembered in localStorage').toBe('phase');
});

test('an unknown ?optics= shows a visible error naming the value and the modes', async ({ page }) => {
  const uncaught: string[] = [];
  page.on('pageerror', (e) => uncaught.push(e.message));
  await page.goto('/?mode=simulation&optics=sepia');
  await expect(page.getByText(/optics.*sepia/).first()).toBeVisible({ timeout: 30_000 });
  const error = await page.waitForFunction(() => window.phago?.snapshot?.().error ?? null, null, { timeout: 10_000, polling: 100 });
  expect(String(await error.jsonValue())).toMatch(/optics="sepia".*brightfield, phase, darkfield, dic/);
  expect(uncaught).toEqual([]);
});

test('the embed API: the optics option, setOptics() (refusing an unknown mode) and the iframe optics command', async ({ page }) => {
  test.setTimeout(150_000);
  const url = `${site}/optics-embed.html`;
  await page.route(url, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body style="margin:0">
<div id="a" style="width:300px;height:190px"></div>
<iframe id="f" src="${site}/?embed=1&mode=simulation&quality=low&allow=${encodeURIComponent(site)}" style="width:300px;height:190px;border:0"></iframe>
<script type="module">
import * as lib from './lib/phago.js';
window.received = [];
addEventListener('message', (e) => window.received.push(e.data));
window.send = (msg) => document.getElementById('f').contentWindow.postMessage(msg, '${site}');
window.game = await lib.mount(document.getElementById('a'), { mode: 'simulation', quality: 'low', optics: 'darkfield' });
</script></body></html>`,
    }),
  );
  await page.goto(url);
  await page.waitForFunction(() => (window as any).game?.snapshot().frame > 2, null, { timeout: 60_000 });
  expect(await page.evaluate(() => (window as any).game.snapshot().optics)).toBe('darkfield');
  await page.evaluate(() => (window as any).game.setOptics('dic'));
  expect(await page.evaluate(() => (window as any).game.snapshot().optics)).toBe('dic');
  const refused = await page.evaluate(() => {
    try {
      (window as any).game.setOptics('sepia');
      return null;
    } catch (e) {
      return String((e as Error).message);
    }
  });
  expect(refused).toMatch(/optics "sepia".*brightfield, phase, darkfield, dic/);
  expect(await page.evaluate(() => (window as any).game.snapshot().optics)).toBe('dic');

  const frame = () => page.frame({ url: (u) => u.searchParams.get('embed') === '1' })!;
  await expect.poll(async () => frame().evaluate(() => (window as any).phago?.snapshot().frame ?? 0), { timeout: 60_000 }).toBeGreaterThan(2);
  await page.evaluate(() => (window as any).send({ phago: 1, id: 'o', command: 'optics', optics: 'phase' }));
  await expect.poll(async () => frame().evaluate(() => (window as any).phago.snapshot().optics), { timeout: 20_000 }).toBe('phase');
  await page.evaluate(() => (window as any).send({ phago: 1, id: 'x', command: 'optics', optics: 'sepia' }));
  await page.waitForFunction(() => (window as any).received.some((m: any) => m?.id === 'x'), null, { timeout: 20_000 });
  const replies = await page.evaluate(() => (window as any).received.filter((m: any) => m?.reply === 'optics'));
  expect(replies).toEqual([
    { phago: 1, reply: 'optics', id: 'o', ok: true },
    { phago: 1, reply: 'optics', id: 'x', ok: false, error: expect.stringContaining('sepia') },
  ]);
  expect(await frame().evaluate(() => (window as any).phago.snapshot().optics)).toBe('phase');
});
