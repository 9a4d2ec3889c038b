// The lab (issue 18, docs/lab.md): Lab on the start screen, the card names what was clicked and
// what it is doing, the measure tool reads the dragged distance in µm, the track's CSV holds the
// snapshot's positions × µm per unit, the scale bar's length on screen / zoom is the world length
// it names at every zoom, pause and single step, real time, the guided experiments; at 1280×720
// and on a touch tablet, with screenshots.
import { expect, test, type Page } from '@playwright/test';
import { canvasBox, openAt, snap, until } from './game_helpers';
import type { Snapshot } from '../../web/src/app/snapshot';

// Software WebGL at 1280×720 on a shared 2-core machine draws a frame in up to a few seconds, and
// every click waits for the page: these tests get more time than the default.
test.describe.configure({ timeout: 240_000 });
test.use({ actionTimeout: 60_000 });

/** Where world point (x, y) is in the page, from the snapshot's camera. */
async function pagePoint(page: Page, s: Snapshot, x: number, y: number) {
  const box = await canvasBox(page);
  return { x: box.x + box.width / 2 + (x - s.camera.x) * s.camera.zoom, y: box.y + box.height / 2 - (y - s.camera.y) * s.camera.zoom };
}

/** The lab paused, with the frame it holds. */
async function pauseLab(page: Page): Promise<Snapshot> {
  // A software-rendered 1280×720 frame can take a second: room for the click's stability checks.
  await page.locator('#lab-pause').click({ timeout: 45_000 });
  return until(page, (s) => s.state === 'paused', null, 20_000, 'lab paused');
}

/** The scale bar on screen agrees with the world: its pixels / zoom × µm per unit is its label. */
async function checkScaleBar(page: Page): Promise<number> {
  const s = await snap(page);
  const width = (await page.locator('#scale-bar-line').boundingBox())!.width;
  const label = (await page.locator('#scale-bar-label').textContent())!;
  const um = Number(label.replace(/ µm$/, ''));
  expect(label).toMatch(/^(1|2|5)(0*) µm$/);
  expect((width / s.camera.zoom) * s.microscope!.micrometresPerUnit, `bar ${width}px at zoom ${s.camera.zoom}`).toBeCloseTo(um, 1);
  expect(s.microscope!.scaleBar!.micrometres).toBe(um);
  return um;
}

test.describe('at 1280×720', () => {
  test.use({ viewport: { width: 1280, height: 720 } });

  test('Lab from the start screen: the card names what was clicked; Next and Track this reach the rest from the keyboard', async ({ page }, info) => {
    await openAt(page, '/', 'menu');
    await page.locator('#start-lab').click();
    const s0 = await until(page, (s) => s.mode === 'lab' && s.state === 'playing' && s.frame > 2, null, 45_000, 'lab running');
    expect(s0.scene).toBe('blood-film');
    expect(s0.microscope).toMatchObject({ micrometresPerUnit: 0.65, timeFactor: 10 });
    await expect(page.locator('#scale-time')).toHaveText('×10 time-lapse');
    await expect(page.locator('#lab-guide')).toContainText('Guided experiments');

    const s = await pauseLab(page);
    await page.locator('#lab-tool-inspect').click();
    await page.locator('#lab-card-close').click();
    const at = await pagePoint(page, s, s.player!.x, s.player!.y);
    await page.mouse.click(at.x, at.y);
    await expect(page.locator('#lab-card-name')).toHaveText('neutrophil');
    await expect(page.locator('#lab-card-size')).toHaveText(/^About 1[2-5](\.\d)? µm across$/);
    await expect(page.locator('#lab-card-activity')).toHaveText(/^Now: (resting|crawling)/);
    await expect(page.locator('#lab-card-about')).toContainText('white blood cell');
    await page.screenshot({ path: info.outputPath('lab-card-1280x720.png') });

    // Keyboard: Next object moves the card to another object; clicking that object (where no panel
    // covers it) names it too.
    let other: Snapshot | null = null;
    for (let i = 0; i < 12 && !other; i++) {
      const prev = (await snap(page)).lab!.selected?.id ?? -1;
      await page.locator('#lab-card-next').focus();
      await page.keyboard.press('Enter');
      const n = await until(page, (x, before) => !!x.lab?.selected && x.lab.selected.id !== before, prev, 10_000, 'next object');
      const sel = n.lab!.selected!;
      await expect(page.locator('#lab-card-name')).toHaveText(sel.name);
      const q = await pagePoint(page, n, sel.x, sel.y);
      const clear = await page.evaluate(([x, y]) => document.elementFromPoint(x!, y!)?.tagName === 'CANVAS', [q.x, q.y]);
      if (sel.kind !== 'amoeba' && clear) other = n;
    }
    expect(other, 'an object other than the cell, clear of the panels').not.toBeNull();
    const sel = other!.lab!.selected!;
    expect(['red blood cell', 'platelet', 'bacterium (agar stand-in)']).toContain(sel.name);
    await page.locator('#lab-card-close').click();
    await expect(page.locator('#lab-card')).toBeHidden();
    const p = await pagePoint(page, other!, sel.x, sel.y);
    await page.mouse.click(p.x, p.y);
    await expect(page.locator('#lab-card-name')).toHaveText(sel.name);
    expect((await snap(page)).lab!.selected!.id).toBe(sel.id);

    // Single step while paused: one physics step, still paused.
    const f0 = (await snap(page)).frame;
    await page.locator('#lab-step').click();
    const stepped = await until(page, (x, f) => x.frame === f + 1, f0, 10_000, 'one step');
    expect(stepped.state).toBe('paused');
    // Real time: the world runs at 1/10 of the time-lapse.
    await page.locator('#lab-speed').click();
    expect((await snap(page)).lab!.timeScale).toBeCloseTo(0.1, 6);
    await expect(page.locator('#scale-time')).toHaveText('×1 real time');
  });

  test('Measure reads the dragged distance in µm; the scale bar stays true at every zoom', async ({ page }, info) => {
    await openAt(page, '/?mode=lab', 'playing');
    await checkScaleBar(page);
    // Zoom in, let the zoom settle, pause: the bar changes its pixels (and maybe its length) but stays true.
    const z0 = (await snap(page)).camera.zoom;
    for (let i = 0; i < 3; i++) await page.keyboard.press('Equal');
    await until(page, (s, z) => s.camera.zoom > z * 1.4, z0, 30_000, 'zoomed in');
    const s = await pauseLab(page);
    await checkScaleBar(page);

    await page.locator('#lab-tool-measure').click();
    const box = await canvasBox(page);
    // Clear of the experiment text (bottom left) and the card (right).
    const a = { x: box.x + 560, y: box.y + 460 },
      b = { x: box.x + 860, y: box.y + 260 };
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
    await page.mouse.move(b.x, b.y, { steps: 4 });
    await page.mouse.up();
    const expected = (Math.hypot(b.x - a.x, b.y - a.y) / s.camera.zoom) * s.microscope!.micrometresPerUnit;
    const m = (await snap(page)).lab!.measure!;
    expect(m.micrometres).toBeCloseTo(expected, 3);
    await expect(page.locator('#lab-measure')).toHaveText(`Distance: ${Number(expected.toPrecision(3))} µm`);
    await expect(page.locator('.lab-measure-line')).toBeVisible();
    await page.screenshot({ path: info.outputPath('lab-measure-1280x720.png') });
  });

  test('Track: the trail, the speed in µm/min, and a CSV whose rows are the snapshot positions × µm per unit', async ({ page }, info) => {
    const s0 = await openAt(page, '/?experiment=neutrophil-speed', 'playing');
    expect(s0.mode).toBe('lab');
    await expect(page.locator('#lab-guide-title')).toHaveText('Measure how fast a neutrophil crawls');
    await page.locator('#lab-tool-track').click();
    const s1 = await snap(page);
    const at = await pagePoint(page, s1, s1.player!.x, s1.player!.y);
    await page.mouse.click(at.x, at.y);
    await until(page, (s) => !!s.lab?.track, null, 10_000, 'tracking');
    // Steer to the right for a while.
    await page.locator('#lab-tool-steer').click();
    const box = await canvasBox(page);
    await page.mouse.move(box.x + box.width - 60, box.y + box.height / 2);
    await page.mouse.down();
    await until(page, (s, t) => s.time > t + 4, s1.time, 60_000, 'crawled 4 simulated seconds');
    await page.mouse.up();
    const s = await pauseLab(page);
    const track = s.lab!.track!;
    expect(track.name).toBe('neutrophil');
    expect(track.samples).toBeGreaterThan(5);
    expect(track.speedMicrometresPerMinute).toBeGreaterThan(3);
    await expect(page.locator('#lab-track-text')).toHaveText(/Tracking the neutrophil: \d+\.\d µm\/min/);
    expect((await page.locator('.lab-trail').getAttribute('points'))!.split(' ').length).toBe(track.samples);

    const download = page.waitForEvent('download');
    await page.locator('#lab-csv').click();
    const file = await download;
    expect(file.suggestedFilename()).toMatch(/^phago-track-neutrophil-1\.csv$/);
    const text = await (await file.createReadStream()).toArray().then((chunks) => Buffer.concat(chunks).toString('utf8'));
    expect(text).toBe(track.csv);
    const rows = text.trim().split('\n');
    expect(rows[0]).toBe('time_s,x_um,y_um');
    expect(rows.length - 1).toBe(track.samples);
    const last = rows[rows.length - 1]!.split(',').map(Number);
    const um = s.microscope!.micrometresPerUnit;
    // The paused world's player is where the last row says, in µm.
    expect(last[1]).toBeCloseTo(s.player!.x * um, 3);
    expect(last[2]).toBeCloseTo(s.player!.y * um, 3);
    const first = rows[1]!.split(',').map(Number);
    expect(first[0]).toBe(0);
    expect(last[0]).toBeGreaterThan(4 * s.microscope!.timeFactor * 0.9);
    await page.screenshot({ path: info.outputPath('lab-track-1280x720.png') });
  });

  test('the guided experiments: in the division one Space divides the amoeba; a bad experiment is an error', async ({ page }) => {
    await openAt(page, '/?experiment=division', 'playing');
    expect((await snap(page)).scene).toBe('pond-drop');
    await expect(page.locator('#lab-guide')).toContainText('press Space');
    await expect(page.locator('#lab-guide-missing')).toHaveCount(0);
    await page.keyboard.press('Space');
    await until(page, (x) => x.playerCells.length === 2, null, 60_000, 'the amoeba divided in two');
    await page.goto('/?experiment=nope');
    await expect(page.locator('#error')).toContainText('invalid ?experiment="nope"');
  });
});

test.describe('on a touch tablet', () => {
  test.use({ viewport: { width: 1024, height: 768 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

  test('a tap with Inspect opens the card; the toolbar fits and its buttons are finger-sized', async ({ page }, info) => {
    await openAt(page, '/?mode=lab&scene=pond-drop', 'playing');
    const s = await pauseLab(page);
    expect(s.microscope).toMatchObject({ micrometresPerUnit: 25, timeFactor: 0.25 });
    await page.locator('#lab-tool-inspect').tap();
    await page.locator('#lab-card-close').tap();
    const at = await pagePoint(page, s, s.player!.x, s.player!.y);
    await page.touchscreen.tap(at.x, at.y);
    await expect(page.locator('#lab-card-name')).toHaveText('Amoeba proteus');
    await expect(page.locator('#lab-card-size')).toHaveText(/^About [45]\d\d µm across$/);
    for (const b of await page.locator('#lab-bar button').all()) {
      const r = (await b.boundingBox())!;
      expect(r.height).toBeGreaterThanOrEqual(44);
      expect(r.x + r.width).toBeLessThanOrEqual(1024);
    }
    await checkScaleBar(page);
    await page.screenshot({ path: info.outputPath('lab-tablet-1024x768.png') });
  });
});
