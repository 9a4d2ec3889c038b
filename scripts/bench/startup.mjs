// Start-up of the built page (dist/) in headless Chromium: how long after navigation the first
// frame is drawn (simulation and game) and the start screen is visible, each the median of five
// loads in fresh browser contexts (empty HTTP cache), with the split of the first frame read back
// from the app's performance marks (`phago:*`, web/src/app/startup_marks.ts; the network phase from
// the wasm's Resource Timing entry), the JavaScript the page fetched before its first frame, and
// the machine's load average (the machine is shared: wall times follow its load).
//   node scripts/bench/startup.mjs [--loads 5] [--port 4216] [--baseline <checkout>]   prints JSON
/* global window, document, MutationObserver, requestAnimationFrame -- inside page.evaluate() */
// --baseline: also the same pages of another checkout's built site, alternating load by load.
// scripts/bench.mjs runs it as part of `npm run bench`.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));

/** The pages measured: URL query and what counts as "ready". */
export const STARTUP_PAGES = [
  { name: 'simulation', query: '?mode=simulation&seed=1', until: 'frame' },
  { name: 'game', query: '?mode=game&seed=1', until: 'frame' },
  { name: 'start screen', query: '?seed=1', until: 'start' },
];

/** The split of the first frame, in order: each phase ends at its mark (ms after navigation). */
export const PHASES = [
  ['network', 'wasm responseEnd', 'navigation until the wasm has arrived (Resource Timing)'],
  ['wasm compile', 'phago:core-ready', 'what is left of compiling it (it compiles as it streams in) and instantiating it'],
  ['world creation', 'phago:world-created', 'scene parsed, world built and stepped to frame 0'],
  ['renderer creation', 'phago:renderer-created', 'WebGL context, atlas and tiles, first shaders'],
  ['first draw', 'phago:first-frame', 'the first frame: state decoded, layers updated, rendered'],
];

const median = (xs) => {
  const v = xs.filter((x) => typeof x === 'number').sort((a, b) => a - b);
  return v.length ? v[(v.length - 1) >> 1] + (v.length % 2 ? 0 : (v[v.length >> 1] - v[(v.length - 1) >> 1]) / 2) : null;
};

// Runs in the page before any of its scripts: notes when the start screen is seen. Once its Game
// entry is in the document and visible (a MutationObserver fires in the same task as the DOM
// change, the parser's or a script's), the entry's name is marked for Element Timing, whose
// renderTime is when the frame that first painted it was presented. Where the start screen fades
// in (opacity from 0, which paint timing does not count as painted), the time is the end of the
// fade instead (measured on the main thread, so a little before that frame is presented).
// __startScreenFrameMs: the first animation frame after the entry was there.
function watchStartScreen() {
  let painted = null;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (e.identifier === 'phago-start') painted ??= e.renderTime || e.startTime;
  }).observe({ type: 'element', buffered: true });
  // (Should Element Timing stay silent for 3 s, the first contentful paint, which on that page is the start screen.)
  const whenPainted = (tries = 0) => {
    const fcp = performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? null;
    if (painted !== null || (tries > 300 && fcp !== null)) window.__startScreenMs = painted ?? fcp;
    else setTimeout(() => whenPainted(tries + 1), 10);
  };
  const seen = () => {
    const b = document.getElementById('start-game');
    const name = b?.querySelector('.mode-name');
    if (name && !name.hasAttribute('elementtiming')) name.setAttribute('elementtiming', 'phago-start'); // (itself a mutation)
    if (!b || !b.checkVisibility()) return false;
    requestAnimationFrame(() => {
      if (!b.checkVisibility()) return watch(); // hidden again before the frame (a page with ?mode=)
      window.__startScreenFrameMs = performance.now();
      const fading = b.closest('#start')?.getAnimations() ?? [];
      if (fading.length) Promise.all(fading.map((a) => a.finished)).then(() => (window.__startScreenMs = performance.now()));
      else whenPainted();
    });
    return true;
  };
  const watch = () =>
    new MutationObserver((_, o) => {
      if (seen()) o.disconnect();
    }).observe(document, { subtree: true, childList: true, attributes: true });
  watch();
}

async function loadOnce(browser, base, page) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const tab = await context.newPage();
  await tab.addInitScript(watchStartScreen);
  await tab.goto(`${base}${page.query}`);
  if (page.until === 'frame') await tab.waitForFunction(() => window.phago?.stats()?.firstFrameMs != null, null, { timeout: 60000 });
  // (window.phago: the app's first chunk ran, so its phago:start-screen mark, if it has one, is set.)
  else await tab.waitForFunction(() => window.__startScreenMs != null && window.phago !== undefined, null, { timeout: 60000 });
  const r = await tab.evaluate(() => {
    const marks = Object.fromEntries(
      performance
        .getEntriesByType('mark')
        .filter((m) => m.name.startsWith('phago:'))
        .map((m) => [m.name, m.startTime]),
    );
    const frame = window.phago?.stats()?.firstFrameMs ?? null;
    const limit = frame ?? window.__startScreenMs;
    const js = performance
      .getEntriesByType('resource')
      .filter((e) => e.name.endsWith('.js') && e.responseEnd <= limit)
      .map((e) => new URL(e.name).pathname.replace(/^.*\//, ''));
    const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'));
    if (wasm) marks['wasm responseEnd'] = wasm.responseEnd;
    return {
      firstFrameMs: frame,
      startScreenMs: window.__startScreenMs ?? null,
      startScreenFrameMs: window.__startScreenFrameMs ?? null,
      marks,
      js,
      wasmResponseEnd: wasm?.responseEnd ?? null,
    };
  });
  await context.close();
  return r;
}

function preview(siteRoot, port) {
  // The site root's own vite.config and dist/; vite itself from this checkout.
  return spawn(
    process.execPath,
    [join(root, 'node_modules/vite/bin/vite.js'), 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
    {
      cwd: siteRoot,
      stdio: 'ignore',
    },
  );
}

async function up(base) {
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(base)).ok) return;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`no server at ${base}`);
}

function summarise(page, runs, loads, siteRoot) {
  const readyMs = runs.map((r) => (page.until === 'frame' ? r.firstFrameMs : r.startScreenMs));
  const phases = {};
  let prev = 'navigation';
  for (const [name, mark] of PHASES) {
    phases[name] = median(runs.map((r) => (r.marks[mark] ?? NaN) - (prev === 'navigation' ? 0 : (r.marks[prev] ?? NaN))).filter(Number.isFinite));
    prev = mark;
  }
  const js = [...new Set(runs.flatMap((r) => r.js))].sort();
  const jsGzip = js.reduce((s, f) => s + gzipSync(readFileSync(join(siteRoot, 'dist/assets', f)), { level: 9 }).length, 0);
  return {
    query: page.query,
    loads,
    medianMs: median(readyMs),
    runsMs: readyMs,
    startScreenMs: median(runs.map((r) => r.startScreenMs)),
    // The first rendering update with the start screen (before its fade-in, where it has one).
    startScreenFrameMs: median(runs.map((r) => r.startScreenFrameMs)),
    // When the app's own start screen runs (its Settings and help respond): the phago:start-screen mark.
    startScreenAppMs: median(runs.map((r) => r.marks['phago:start-screen'])),
    phases,
    marks: runs.map((r) => r.marks),
    wasmArrivedMs: median(runs.map((r) => r.wasmResponseEnd)),
    jsBeforeReady: js,
    jsBeforeReadyGzip: jsGzip,
  };
}

/** Measures every page `loads` times against a `vite preview` of dist/ on `port`. With
 * `baseline` (the root of another checkout with its site built, e.g. the commit before a change)
 * the same pages of that site are loaded too, alternating load by load with this one, so both
 * see the same machine load: a fair before/after on a shared machine. */
export async function startupBench({ loads = 5, port = 4216, baseline = null, say = () => {} } = {}) {
  const { chromium } = await import('@playwright/test');
  const sites = [{ name: 'current', root, port }, ...(baseline ? [{ name: 'baseline', root: baseline, port: port + 1 }] : [])];
  const servers = sites.map((s) => preview(s.root, s.port));
  try {
    for (const s of sites) await up(`http://127.0.0.1:${s.port}/`);
    const { loadavg } = await import('node:os');
    const loadBefore = loadavg()[0];
    const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--disable-gpu', '--enable-unsafe-swiftshader'] });
    const out = Object.fromEntries(sites.map((s) => [s.name, {}]));
    try {
      // One unmeasured load of each first: the OS file cache and Chromium's own start-up are not the page's.
      for (const s of sites) await loadOnce(browser, `http://127.0.0.1:${s.port}/`, STARTUP_PAGES[0]);
      for (const page of STARTUP_PAGES) {
        const runs = Object.fromEntries(sites.map((s) => [s.name, []]));
        for (let i = 0; i < loads; i++) for (const s of sites) runs[s.name].push(await loadOnce(browser, `http://127.0.0.1:${s.port}/`, page));
        for (const s of sites) {
          out[s.name][page.name] = summarise(page, runs[s.name], loads, s.root);
          const p = out[s.name][page.name];
          say(`startup${baseline ? ` (${s.name})` : ''}: ${page.name} median ${p.medianMs?.toFixed(0)} ms (${p.runsMs.map((x) => x?.toFixed(0)).join(', ')})`);
        }
      }
    } finally {
      await browser.close();
    }
    return { pages: out.current, ...(baseline ? { baseline: out.baseline, baselineRoot: baseline } : {}), loadAverage: [loadBefore, loadavg()[0]] };
  } finally {
    for (const s of servers) s.kill();
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const arg = (name, d) => {
    const i = process.argv.indexOf(name);
    return i > 0 ? Number(process.argv[i + 1]) : d;
  };
  const bi = process.argv.indexOf('--baseline');
  const r = await startupBench({
    loads: arg('--loads', 5),
    port: arg('--port', 4216),
    baseline: bi > 0 ? process.argv[bi + 1] : null,
    say: (t) => process.stderr.write(`${t}\n`),
  });
  process.stdout.write(JSON.stringify(r, null, 2) + '\n');
}
