// node scripts/optics_shots.mjs <baseURL> <outDir> [modes...]: the view's canvas in each imaging
// mode (docs/optics.md), the page's own panels hidden, for the scenes in SCENES
// ("name:query,…"; default the demo sandbox and the game, seed 1). The site must be served at
// <baseURL> (e.g. `vite preview`). W, H: the viewport (default 640 × 400).
/* global window, document */
import { chromium } from '@playwright/test';
import { mkdirSync } from 'node:fs';

const [base, out, ...rest] = process.argv.slice(2);
if (!base || !out) throw new Error('usage: node scripts/optics_shots.mjs <baseURL> <outDir> [modes...]');
const modes = rest.length ? rest : ['brightfield', 'phase', 'darkfield', 'dic'];
const scenes = (process.env.SCENES ?? 'demo:mode=simulation&seed=1,game:mode=game&seed=1').split(',').map((s) => s.split(/:(.*)/s));
const w = Number(process.env.W || 640),
  h = Number(process.env.H || 400);
mkdirSync(out, { recursive: true });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--disable-gpu', '--enable-unsafe-swiftshader'] });
for (const [name, query] of scenes) {
  for (const mode of modes) {
    const page = await browser.newPage({ viewport: { width: w, height: h } });
    page.on('pageerror', (e) => console.error('pageerror', e.message));
    await page.goto(`${base}/?${query}&optics=${mode}`);
    await page.waitForFunction(() => window.phago?.snapshot().frame > 40, null, { timeout: 120000 });
    await page.evaluate(() => {
      const style = document.createElement('style');
      style.textContent = 'body * { visibility: hidden !important } canvas { visibility: visible !important }';
      document.head.append(style);
    });
    const f0 = await page.evaluate(() => window.phago.snapshot().frame);
    await page.waitForFunction((f) => window.phago.snapshot().frame > f + 2, f0, { timeout: 60000 });
    const s = await page.evaluate(() => window.phago.snapshot());
    await page
      .locator('canvas')
      .first()
      .screenshot({ path: `${out}/${name}-${mode}.png` });
    console.log(`${out}/${name}-${mode}.png`, 'optics', s.optics, 'frame', s.frame, 'error', s.error);
    await page.close();
  }
}
await browser.close();
