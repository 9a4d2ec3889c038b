// node scripts/bench/optics.mjs [--seconds 6] [--rounds 4] [--quality high]: the JavaScript cost
// per frame of each imaging mode (docs/optics.md), in one run on the built site (dist/) in headless
// Chromium (1280 × 800, the demo scene, crawling as `npm run bench` does). One page, warmed up for
// 5 s; the modes take turns (switched with O), round after round, so the machine's load falls on
// all of them alike; per mode, the median over its rounds of the median of stats().updateMs +
// renderMs sampled every 100 ms.
/* global window -- inside page.evaluate() */
import { spawn } from 'node:child_process';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const seconds = Number(arg('seconds', 6)),
  rounds = Number(arg('rounds', 4)),
  quality = arg('quality', 'high');
const MODES = ['brightfield', 'phase', 'darkfield', 'dic'];

const { chromium } = await import('@playwright/test');
const port = 4490 + Math.floor(Math.random() * 100);
const server = spawn(process.execPath, [join(root, 'node_modules/vite/bin/vite.js'), 'preview', '--port', String(port), '--strictPort', '--bypass-lock'], {
  cwd: root,
  stdio: 'ignore',
});
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s[(s.length - 1) >> 1] + s[s.length >> 1]) / 2 : NaN;
};
try {
  const base = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 50; i++) {
    try {
      if ((await fetch(base)).ok) break;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium' });
  const samples = Object.fromEntries(MODES.map((m) => [m, { js: [], update: [], render: [], drawCalls: 0 }]));
  // One page for the whole run, the modes switched in place with the O key: every mode runs the
  // same warmed-up code on the same crawling world.
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`${base}?mode=simulation&scene=demo&quality=${quality}&seed=1`);
  await page.waitForFunction(() => window.phago?.snapshot().frame > 0, null, { timeout: 60000 });
  await page.mouse.move(900, 300);
  await page.mouse.down();
  await page.waitForTimeout(5000);
  for (let round = 0; round < rounds; round++) {
    for (const mode of MODES) {
      for (let i = 0; i < MODES.length && (await page.evaluate(() => window.phago.snapshot().optics)) !== mode; i++) await page.keyboard.press('KeyO');
      await page.waitForTimeout(1500); // the averages forget the last mode
      const got = await page.evaluate(async (ms) => {
        const out = [];
        const end = performance.now() + ms;
        while (performance.now() < end) {
          const s = window.phago.stats();
          out.push([s.updateMs, s.renderMs, s.drawCalls]);
          await new Promise((r) => setTimeout(r, 100));
        }
        return { out, optics: window.phago.snapshot().optics };
      }, seconds * 1000);
      if (got.optics !== mode) throw new Error(`asked for ${mode}, the page shows ${got.optics}`);
      const m = samples[mode];
      m.js.push(median(got.out.map(([u, r]) => u + r)));
      m.update.push(median(got.out.map(([u]) => u)));
      m.render.push(median(got.out.map(([, r]) => r)));
      m.drawCalls = got.out.at(-1)[2];
      process.stderr.write(`[optics bench] round ${round + 1}/${rounds} ${mode}: ${m.js.at(-1).toFixed(2)} ms\n`);
    }
  }
  await page.mouse.up();
  await browser.close();
  const rows = MODES.map((mode) => {
    const m = samples[mode];
    return { mode, jsMs: median(m.js), updateMs: median(m.update), renderMs: median(m.render), drawCalls: m.drawCalls };
  });
  const bright = rows[0].jsMs;
  console.log(`| mode | JS ms/frame (update + render) | update | render | vs bright field | draw calls |`);
  console.log(`|---|---|---|---|---|---|`);
  for (const r of rows)
    console.log(
      `| ${r.mode} | ${r.jsMs.toFixed(2)} | ${r.updateMs.toFixed(2)} | ${r.renderMs.toFixed(2)} | ${(r.jsMs - bright >= 0 ? '+' : '') + (r.jsMs - bright).toFixed(2)} | ${r.drawCalls} |`,
    );
} finally {
  server.kill();
}
