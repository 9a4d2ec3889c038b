// Screenshots of twelve views of a built site on Playwright's paused clock, and their comparison
// pixel by pixel: proof that a change to the build (its bundling, what loads when) left what the
// page shows and every state hash as they were. Each view runs to a fixed frame (keys pressed at
// frame 10), so two builds that show the same thing give the same pixels; the game's end differs
// by a few values in its clock, which blinks on the real clock.
//   node scripts/view_shots.mjs shoot <dist dir> <out dir>     (ONLY=sim,game: some views)
//   node scripts/view_shots.mjs compare <out dir A> <out dir B>
// No server: the browser context serves the dist dir (and tests/scenes/) itself.
/* global window, createImageBitmap, OffscreenCanvas */
import { existsSync, mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const { chromium } = await import('@playwright/test');
const [cmd, a, b] = process.argv.slice(2);

const CASES = [
  { name: 'start', url: '/?seed=1', frames: 0, menu: true },
  { name: 'sim', url: '/?mode=simulation&seed=1', frames: 90 },
  { name: 'sim-s7', url: '/?mode=simulation&seed=7', frames: 60 },
  { name: 'game', url: '/?mode=game&seed=1', frames: 120 },
  { name: 'game-over', url: '/?mode=game&seed=1&timeLimit=2', frames: 200, over: true },
  { name: 'lab', url: '/?mode=lab&seed=1', frames: 40 },
  { name: 'chem', url: '/?mode=simulation&scene=bacteria&seed=2', frames: 80, keys: ['c'] },
  { name: 'phase', url: '/?mode=simulation&seed=1&optics=phase', frames: 60 },
  { name: 'dark', url: '/?mode=simulation&seed=1&optics=darkfield', frames: 60 },
  { name: 'dic', url: '/?mode=simulation&seed=1&optics=dic', frames: 60 },
  { name: 'help', url: '/?mode=simulation&seed=1', frames: 30, keys: ['h'] },
  { name: 'pause', url: '/?mode=game&seed=1', frames: 30, keys: ['Escape'] },
];

async function shoot(dist, out) {
  mkdirSync(out, { recursive: true });
  // No server: the context serves dist/ (and the test scenes) itself, so no port is needed.
  const base = 'http://phago.test';
  const types = {
    js: 'text/javascript',
    mjs: 'text/javascript',
    html: 'text/html',
    css: 'text/css',
    json: 'application/json',
    wasm: 'application/wasm',
    png: 'image/png',
    svg: 'image/svg+xml',
  };
  const serve = async (route) => {
    const url = new URL(route.request().url());
    let path = decodeURIComponent(url.pathname);
    if (path.endsWith('/')) path += 'index.html';
    const scene = /^\/scenes\/([a-z0-9-]+\.json)$/.exec(path)?.[1];
    const candidates = [join(dist, path), ...(scene ? [join(root, 'tests/scenes', scene)] : [])];
    const file = candidates.find((f) => existsSync(f) && statSync(f).isFile());
    if (file)
      return route.fulfill({ status: 200, body: readFileSync(file), headers: { 'content-type': types[file.split('.').pop()] ?? 'application/octet-stream' } });
    return route.fulfill({ status: 404, body: 'not found' });
  };
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--disable-gpu', '--enable-unsafe-swiftshader'] });
  const report = {};
  try {
    for (const c of CASES.filter((c) => !process.env.ONLY || process.env.ONLY.split(',').includes(c.name))) {
      const context = await browser.newContext({ viewport: { width: 800, height: 500 } });
      await context.route('http://phago.test/**', serve);
      const page = await context.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(e.message));
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
      await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
      await page.goto(base + c.url);
      const deadline = Date.now() + 300_000;
      const snap = () => page.evaluate(() => window.phago?.snapshot?.() ?? null);
      if (c.menu) {
        while (
          !(await page
            .locator('#start-game')
            .first()
            .isVisible()
            .catch(() => false))
        ) {
          if (Date.now() > deadline) throw new Error('no menu');
          await page.clock.runFor(16);
        }
      } else {
        for (;;) {
          const s = await snap();
          if (s?.error) throw new Error(s.error);
          if (s && s.hashAtStart !== null && s.state === 'playing') break;
          if (Date.now() > deadline) throw new Error('not up ' + c.name);
          await page.clock.runFor(16);
        }
        if (c.keys) {
          // Keys at a fixed frame, with the world drawn (the clock is paused between runFor calls).
          while ((await snap()).frame < 10) await page.clock.runFor(16);
          for (const k of c.keys) await page.keyboard.press(k);
        }
        for (;;) {
          const s = await snap();
          if (c.over ? s.state === 'over' : s.frame >= c.frames || s.state === 'paused') break;
          if (Date.now() > deadline) throw new Error('frames ' + c.name + ' ' + JSON.stringify({ f: s.frame, st: s.state, e: s.error, errors }));
          await page.clock.runFor(16);
        }
      }
      await new Promise((r) => setTimeout(r, 1500)); // CSS transitions run on the real clock
      const s = await snap();
      await page.screenshot({ path: join(out, c.name + '.png') });
      report[c.name] = { frame: s?.frame, hash: s?.hash, state: s?.state, errors };
      console.log(c.name, JSON.stringify(report[c.name]));
      await context.close();
    }
  } finally {
    await browser.close();
  }
  const file = join(out, 'report.json');
  // Views shot in an earlier run (ONLY=…) keep their entries.
  const old = existsSync(file) ? JSON.parse(readFileSync(file, 'utf8')) : {};
  writeFileSync(file, JSON.stringify({ ...old, ...report }, null, 1));
}

async function compare(da, db) {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium' });
  const page = await browser.newPage();
  let worst = 0;
  for (const f of readdirSync(da).filter((f) => f.endsWith('.png'))) {
    const pa = readFileSync(join(da, f)).toString('base64');
    const pb = readFileSync(join(db, f)).toString('base64');
    const r = await page.evaluate(
      async ([x, y]) => {
        const load = async (s) => {
          const img = await createImageBitmap(await (await fetch('data:image/png;base64,' + s)).blob());
          const c = new OffscreenCanvas(img.width, img.height);
          const g = c.getContext('2d');
          g.drawImage(img, 0, 0);
          return g.getImageData(0, 0, img.width, img.height).data;
        };
        const p = await load(x),
          q = await load(y);
        if (p.length !== q.length) return { max: 999, changed: -1 };
        let max = 0,
          changed = 0;
        for (let i = 0; i < p.length; i++) {
          const d = Math.abs(p[i] - q[i]);
          if (d > max) max = d;
          if (d) changed++;
        }
        return { max, changed };
      },
      [pa, pb],
    );
    worst = Math.max(worst, r.max);
    console.log(f, 'max', r.max, 'changed channels', r.changed);
  }
  const ra = JSON.parse(readFileSync(join(da, 'report.json'), 'utf8')),
    rb = JSON.parse(readFileSync(join(db, 'report.json'), 'utf8'));
  for (const k of Object.keys(ra)) if (ra[k].hash !== rb[k]?.hash || ra[k].frame !== rb[k]?.frame) console.log('STATE DIFFERS', k, ra[k], rb[k]);
  console.log('worst', worst);
  await browser.close();
}

if (cmd === 'shoot' && a && b) await shoot(a, b);
else if (cmd === 'compare' && a && b) await compare(a, b);
else {
  console.error('usage: node scripts/view_shots.mjs shoot <dist dir> <out dir> | compare <dir A> <dir B>');
  process.exit(2);
}
