// docs/rival-chasing-bacterium.png (issue 17): the rival of tests/scenes/rival-chase.json crawling up
// the bacteria's attractant, shot in Chromium once `seconds` of simulated time have run.
//   node scripts/rival_chase_shot.mjs <seconds> <out.png> [port]
// Needs the preview server with the test scenes: PHAGO_TEST_SCENES=1 node node_modules/vite/bin/vite.js
// preview --host 127.0.0.1 --port <port> --strictPort (the port defaults to 4173, as playwright.config.ts).
/* global window */
import { chromium } from '@playwright/test';
import { shootCanvas } from './canvas_shot.mjs';

const [seconds, out, port = '4173'] = process.argv.slice(2);
if (!(Number(seconds) >= 0) || !out) {
  console.error('usage: node scripts/rival_chase_shot.mjs <seconds> <out.png> [port]');
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--use-gl=swiftshader', '--enable-unsafe-swiftshader'],
});
const page = await browser.newPage({ viewport: { width: 960, height: 600 } });
await page.goto(`http://127.0.0.1:${port}/?mode=simulation&scene=rival-chase&seed=1`);
await page.waitForFunction((t) => window.phago?.snapshot().time > t, Number(seconds), { timeout: 300000 });
const frame = await page.evaluate(() => window.phago.snapshot().frame);
const { snapshot } = await shootCanvas(page, { afterFrame: frame, path: out });
console.log(JSON.stringify({ time: snapshot.time, rivals: snapshot.rivals, bacteria: snapshot.counts.bacteria }));
await browser.close();
