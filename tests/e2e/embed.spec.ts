// Embedding (issue 7, docs/embedding.md): the library build (dist/lib/phago.js) on test pages the
// test serves itself (page.route), the <phago-game> element, the iframe protocol across two local
// origins (127.0.0.1 and localhost), and the example page under a strict Content-Security-Policy.
// Headless Chromium draws in software, so the boxes are small and every wait is on a snapshot.
import { expect, test, type Page } from '@playwright/test';
import http from 'node:http';
import type { AddressInfo } from 'node:net';

const port = Number(process.env.PHAGO_E2E_PORT || 4173);
const site = `http://127.0.0.1:${port}`;

const CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; worker-src 'self' blob:; frame-ancestors 'self'";

/** A page at `url` (not on the server: served by the test) that loads the library. */
async function libraryPage(page: Page, body = '', url = `${site}/embed-test.html`): Promise<void> {
  await page.route(url, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<style>body{margin:0} .g{width:300px;height:190px;display:inline-block;margin:2px}</style></head><body>
<div id="a" class="g"></div><div id="b" class="g"></div>${body}
<script type="module">
import * as lib from './lib/phago.js';
window.events = [];
window.games = {};
window.lib = lib;
for (const n of lib.EVENT_NAMES) document.addEventListener('phago-' + n, (e) => window.events.push({ id: e.target.id, type: 'phago-' + n, detail: e.detail }));
window.mountAt = (id, options) => lib.mount(document.getElementById(id), options, {
  on: Object.fromEntries(lib.EVENT_NAMES.map((n) => [n, (d) => window.events.push({ id, type: n, detail: d })])),
}).then((g) => { window.games[id] = g; return true; }, (e) => { window.events.push({ id, type: 'rejected', detail: String(e.message) }); return false; });
</script></body></html>`,
    }),
  );
  await page.goto(url);
  await page.waitForFunction(() => (window as any).lib);
}

const frameOf = (page: Page, id: string) => page.evaluate((i) => (window as any).games[i].snapshot().frame as number, id);

test('two instances on one page run independently: own canvas and context; pause() stops one and not the other', async ({ page }) => {
  test.setTimeout(150_000);
  await libraryPage(page);
  const ok = await page.evaluate(() =>
    Promise.all([
      (window as any).mountAt('a', { mode: 'simulation', seed: 3, quality: 'low' }),
      (window as any).mountAt('b', { mode: 'simulation', seed: 4, quality: 'low' }),
    ]),
  );
  expect(ok).toEqual([true, true]);
  await expect(page.locator('canvas')).toHaveCount(2);
  await page.waitForFunction(() => ['a', 'b'].every((i) => (window as any).games[i].snapshot().frame > 3), null, { timeout: 60_000 });
  const ready = await page.evaluate(() => (window as any).events.filter((e: any) => e.type === 'ready'));
  expect(ready).toHaveLength(2);
  expect(ready).toEqual(
    expect.arrayContaining([
      { id: 'a', type: 'ready', detail: { mode: 'simulation', scene: 'demo', seed: 3, quality: 'low', timeLimit: 90 } },
      { id: 'b', type: 'ready', detail: { mode: 'simulation', scene: 'demo', seed: 4, quality: 'low', timeLimit: 90 } },
    ]),
  );
  // Different seeds, different worlds: each instance has its own core.
  const hashes = await page.evaluate(() => ['a', 'b'].map((i) => (window as any).games[i].snapshot().hashAtStart));
  expect(hashes[0]).not.toBe(hashes[1]);

  await page.evaluate(() => (window as any).games.a.pause());
  const a0 = await frameOf(page, 'a');
  const b0 = await frameOf(page, 'b');
  await page.waitForFunction((b) => (window as any).games.b.snapshot().frame >= b + 5, b0, { timeout: 60_000 });
  expect(await frameOf(page, 'a')).toBe(a0);
  expect(await page.evaluate(() => (window as any).games.a.snapshot().state)).toBe('paused');
  expect(await page.evaluate(() => (window as any).games.b.snapshot().state)).toBe('playing');
  await page.evaluate(() => (window as any).games.a.resume());
  await page.waitForFunction((a) => (window as any).games.a.snapshot().frame > a, a0, { timeout: 60_000 });
});

test('a short game round sends gameover with the final score; destroy() removes the canvas and loses its WebGL context', async ({ page }) => {
  test.setTimeout(150_000);
  await libraryPage(page);
  expect(await page.evaluate(() => (window as any).mountAt('a', { mode: 'game', seed: 5, quality: 'low', timeLimit: 1 }))).toBe(true);
  const ready = await page.evaluate(() => (window as any).events.find((e: any) => e.type === 'ready').detail);
  expect(ready).toEqual({ mode: 'game', scene: 'game', seed: 5, quality: 'low', timeLimit: 1 });
  await page.waitForFunction(() => (window as any).events.some((e: any) => e.type === 'gameover'), null, { timeout: 90_000 });
  const over = await page.evaluate(() => (window as any).events.find((e: any) => e.type === 'gameover').detail);
  expect(over).toMatchObject({ score: expect.any(Number), best: expect.any(Number), newBest: expect.any(Boolean), seed: 5, scene: 'game', timeLimit: 1 });
  expect(over.agar).toMatchObject({ count: expect.any(Number), points: expect.any(Number) });
  expect(await page.evaluate(() => (window as any).games.a.snapshot().state)).toBe('over');

  // Mount and destroy a few times: no canvas, no live context, no box is left behind.
  for (let round = 0; round < 3; round++) {
    if (round > 0) expect(await page.evaluate(() => (window as any).mountAt('a', { mode: 'simulation', quality: 'low' }))).toBe(true);
    const lost = await page.evaluate(() => {
      const g = (window as any).games.a;
      const c = document.querySelector('#a canvas') as HTMLCanvasElement;
      const gl = (c.getContext('webgl2') || c.getContext('webgl')) as WebGLRenderingContext;
      const before = gl.isContextLost();
      g.destroy();
      return { before, after: gl.isContextLost(), inDom: c.isConnected, children: document.getElementById('a')!.children.length, destroyed: g.destroyed };
    });
    expect(lost).toEqual({ before: false, after: true, inDom: false, children: 0, destroyed: true });
  }
  await expect(page.locator('canvas')).toHaveCount(0);
});

test('a bad <phago-game> attribute shows an error in the element and sends phago-error; so does a bad mount() option', async ({ page }) => {
  await libraryPage(
    page,
    '<phago-game id="bad" seed="forty-two" style="width:300px;height:190px"></phago-game><phago-game id="badq" quality="ultra-max" mode="simulation" style="width:300px;height:190px"></phago-game>',
  );
  const bad = page.locator('#bad');
  await expect(bad.locator('[role=alert]')).toBeVisible();
  await expect(bad).toContainText('invalid Phago option seed="forty-two"');
  await expect(page.locator('#badq [role=alert]')).toContainText('invalid Phago option quality="ultra-max"', { timeout: 45_000 });
  expect(await page.evaluate(() => (window as any).mountAt('a', { mode: 'arcade' }))).toBe(false);
  await expect(page.locator('#a [role=alert]')).toContainText('invalid Phago option mode="arcade"');
  const events = await page.evaluate(() => (window as any).events);
  expect(events).toEqual(
    expect.arrayContaining([
      { id: 'a', type: 'error', detail: { message: expect.stringContaining('mode="arcade"') } },
      { id: 'a', type: 'rejected', detail: expect.stringContaining('mode="arcade"') },
      { id: 'bad', type: 'phago-error', detail: { message: expect.stringContaining('seed="forty-two"') } },
      { id: 'badq', type: 'phago-error', detail: { message: expect.stringContaining('quality="ultra-max"') } },
    ]),
  );
  expect(await page.evaluate(() => (window as any).lib.EVENT_NAMES)).toEqual(['ready', 'score', 'consume', 'gameover', 'error']);
});

/** A parent page on its own small server, opened as http://localhost:<port> (another origin
 * than the site's 127.0.0.1, and a real local server: Chromium blocks a page the test fulfils
 * itself from framing a local address), with the hosted page in an iframe that allows `allow`
 * (a function of the parent's origin) and the launch parameters `launch`. Returns the parent's origin. */
async function iframeParent(page: Page, allow: (parentOrigin: string) => string, launch = 'mode=simulation&quality=low&seed=9'): Promise<string> {
  const server = http.createServer((_req, res) => {
    const origin = `http://localhost:${(server.address() as AddressInfo).port}`;
    const src = `${site}/?embed=1&${launch}&allow=${encodeURIComponent(allow(origin))}`;
    res.writeHead(200, { 'content-type': 'text/html' });
    res.end(`<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body style="margin:0">
<iframe id="f" src="${src}" style="width:320px;height:200px;border:0"></iframe>
<script>
window.received = [];
addEventListener('message', (e) => window.received.push({ origin: e.origin, data: e.data }));
window.send = (msg) => document.getElementById('f').contentWindow.postMessage(msg, '${site}');
</script></body></html>`);
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  servers.push(server);
  const origin = `http://localhost:${(server.address() as AddressInfo).port}`;
  await page.goto(`${origin}/parent.html`);
  return origin;
}
test('sound: each instance makes its own audio context on its first click; the muted option and mute() mute it; destroy() closes it', async ({ page }) => {
  test.setTimeout(150_000);
  await page.addInitScript(() => {
    const Real = window.AudioContext;
    const made: AudioContext[] = ((window as any).contexts = []);
    window.AudioContext = class extends Real {
      constructor(options?: AudioContextOptions) {
        super(options);
        made.push(this);
      }
    };
  });
  await libraryPage(page);
  const ok = await page.evaluate(() =>
    Promise.all([
      (window as any).mountAt('a', { mode: 'simulation', seed: 3, quality: 'low' }),
      (window as any).mountAt('b', { mode: 'simulation', seed: 4, quality: 'low', muted: true }),
    ]),
  );
  expect(ok).toEqual([true, true]);
  await page.waitForFunction(() => ['a', 'b'].every((i) => (window as any).games[i].stats()), null, { timeout: 60_000 });
  const sound = () =>
    page.evaluate(() => ({
      a: (window as any).games.a.stats(),
      b: (window as any).games.b.stats(),
      made: (window as any).contexts.length as number,
    }));
  expect(await sound()).toMatchObject({ a: { audio: 'none', muted: false }, b: { audio: 'none', muted: true }, made: 0 });
  await page.locator('#a canvas').click({ position: { x: 20, y: 20 } });
  await expect.poll(async () => (await sound()).a.audio, { timeout: 5000 }).toBe('running');
  expect(await sound()).toMatchObject({ b: { audio: 'none' }, made: 1 });
  await page.locator('#b canvas').click({ position: { x: 20, y: 20 } });
  await expect.poll(async () => (await sound()).made, { timeout: 5000 }).toBe(2);
  await page.evaluate(() => (window as any).games.a.mute());
  expect(await sound()).toMatchObject({ a: { muted: true }, b: { muted: true } });
  await page.evaluate(() => (window as any).games.b.mute(false));
  expect(await sound()).toMatchObject({ a: { muted: true }, b: { muted: false } });
  await page.evaluate(() => (window as any).games.a.destroy());
  await expect.poll(() => page.evaluate(() => (window as any).contexts.map((c: AudioContext) => c.state)), { timeout: 5000 }).toEqual(['closed', 'running']);
});

const servers: http.Server[] = [];
test.afterEach(() => {
  for (const s of servers.splice(0)) s.close();
});

const frame = (page: Page) => page.frame({ url: (u) => u.searchParams.get('embed') === '1' })!;
const frameSnap = (page: Page) => frame(page).evaluate(() => (window as any).phago.snapshot());

test('iframe protocol: commands from an allow-listed origin work and events arrive; bad fields are answered with the fault; other messages are ignored', async ({
  page,
}) => {
  test.setTimeout(150_000);
  // The parent is at localhost, the frame at 127.0.0.1: two origins on the one server.
  await iframeParent(page, (parent) => parent);
  await page.waitForFunction(() => (window as any).received.some((m: any) => m.data?.event === 'ready'), null, { timeout: 60_000 });
  const ready = await page.evaluate(() => (window as any).received.find((m: any) => m.data?.event === 'ready'));
  expect(ready).toEqual({
    origin: site,
    data: { phago: 1, event: 'ready', detail: { mode: 'simulation', scene: 'demo', seed: 9, quality: 'low', timeLimit: 90 } },
  });
  await expect.poll(async () => (await frameSnap(page)).frame, { timeout: 60_000 }).toBeGreaterThan(2);

  // Messages that are not version-1 commands: ignored, no reply. Version-1 commands with a bad
  // value or a bad field: an error reply naming it, and the frame plays on.
  await page.evaluate(() => {
    const w = window as any;
    w.send('pause');
    w.send({ phago: 2, id: 1, command: 'pause' });
    w.send({ phago: 1, id: 2, command: 'eval', options: 'alert(1)' });
    w.send({ phago: 1, id: 3, command: 'restart', options: { seed: 'x' } });
    w.send({ phago: 1, id: 4, command: 'pause', options: { seed: 1 } });
    w.send({ phago: 1, id: 5, command: 'restart', options: { timelimit: 30 } });
  });
  await page.evaluate(() => (window as any).send({ phago: 1, id: 'snap', command: 'snapshot' }));
  // Replies carry their command's id and may come out of order: a refused message's fault is worded
  // by a chunk loaded when the first one is refused. The ignored messages went through the same
  // load before id 5, so once 5 is answered they would have been too.
  await page.waitForFunction(
    () => ['3', '4', '5', 'snap'].every((id) => (window as any).received.some((m: any) => 'reply' in (m.data ?? {}) && String(m.data.id) === id)),
    null,
    { timeout: 20_000 },
  );
  let replies = await page.evaluate(() => (window as any).received.filter((m: any) => 'reply' in (m.data ?? {})).map((m: any) => m.data));
  expect(replies.map((r: any) => String(r.id)).sort()).toEqual(['3', '4', '5', 'snap']);
  expect(replies.find((r: any) => r.id === 3)).toMatchObject({ phago: 1, reply: 'restart', ok: false, error: expect.stringContaining('seed') });
  expect(replies.find((r: any) => r.id === 4)).toEqual({ phago: 1, reply: 'pause', id: 4, ok: false, error: '"pause" takes no options (only "restart" does)' });
  expect(replies.find((r: any) => r.id === 5)).toMatchObject({ reply: 'restart', ok: false, error: expect.stringContaining('(did you mean "timeLimit"?)') });
  const snap = replies.find((r: any) => r.id === 'snap');
  expect(snap).toMatchObject({ phago: 1, reply: 'snapshot', ok: true, result: { seed: 9, mode: 'simulation', state: 'playing' } });
  expect((await frameSnap(page)).state).toBe('playing');

  await page.evaluate(() => (window as any).send({ phago: 1, id: 'p', command: 'pause' }));
  await expect.poll(async () => (await frameSnap(page)).state, { timeout: 20_000 }).toBe('paused');
  replies = await page.evaluate(() => (window as any).received.filter((m: any) => m.data?.id === 'p').map((m: any) => m.data));
  expect(replies).toEqual([{ phago: 1, reply: 'pause', id: 'p', ok: true }]);

  // mute: the frame's sound setting follows it.
  await page.evaluate(() => (window as any).send({ phago: 1, id: 'm', command: 'mute' }));
  await expect.poll(() => frame(page).evaluate(() => (window as any).phago.stats().muted), { timeout: 20_000 }).toBe(true);
  await page.evaluate(() => (window as any).send({ phago: 1, id: 'u', command: 'mute', muted: false }));
  await expect.poll(() => frame(page).evaluate(() => (window as any).phago.stats().muted), { timeout: 20_000 }).toBe(false);
});

test('iframe protocol: a command from an origin not on the allow-list is ignored, and nothing is posted to it', async ({ page }) => {
  test.setTimeout(120_000);
  await iframeParent(page, () => 'https://example.org');
  await expect.poll(async () => (await frameSnap(page).catch(() => ({ frame: 0 }))).frame, { timeout: 60_000 }).toBeGreaterThan(2);
  await page.evaluate(() => (window as any).send({ phago: 1, id: 'p', command: 'pause' }));
  const f0 = (await frameSnap(page)).frame;
  await expect.poll(async () => (await frameSnap(page)).frame, { timeout: 30_000 }).toBeGreaterThan(f0 + 3);
  expect((await frameSnap(page)).state).toBe('playing');
  expect(await page.evaluate(() => (window as any).received)).toEqual([]);
});

test('the example page (two <phago-game>) runs under a strict Content-Security-Policy with no violation', async ({ page }) => {
  test.setTimeout(150_000);
  await page.setViewportSize({ width: 760, height: 560 });
  const withCsp = async (route: import('@playwright/test').Route) => {
    const res = await route.fetch();
    await route.fulfill({ response: res, headers: { ...res.headers(), 'content-security-policy': CSP } });
  };
  await page.route(`${site}/examples/two-games.html`, withCsp);
  const violations: string[] = [];
  page.on('console', (m) => {
    if (/Content Security Policy|Refused to/i.test(m.text())) violations.push(m.text());
  });
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => ((window as any).cspViolations ??= []).push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  await page.goto(`${site}/examples/two-games.html`);
  await page.waitForFunction(() => ['left', 'right'].every((i) => ((document.getElementById(i) as any).snapshot()?.frame ?? 0) > 3), null, { timeout: 90_000 });
  await expect(page.locator('#log')).toContainText('left ready');
  await expect(page.locator('#log')).toContainText('right ready');
  expect(await page.evaluate(() => (window as any).cspViolations ?? [])).toEqual([]);
  expect(violations).toEqual([]);
  // The same header on the standalone page.
  await page.route(`${site}/?mode=simulation`, withCsp);
  await page.goto(`${site}/?mode=simulation`);
  await page.waitForFunction(() => (window as any).phago.snapshot().frame > 3, null, { timeout: 60_000 });
  expect(await page.evaluate(() => (window as any).cspViolations ?? [])).toEqual([]);
});

test('20 restarts of a round leave the wasm heap and the JS heap where they were', async ({ page }) => {
  await libraryPage(page);
  expect(await page.evaluate(() => (window as any).mountAt('a', { mode: 'game', seed: 8, quality: 'low', timeLimit: 30 }))).toBe(true);
  const cdp = await page.context().newCDPSession(page);
  const measure = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    const heap = (await cdp.send('Runtime.getHeapUsage')).usedSize;
    const wasm = await page.evaluate(() => (window as any).games.a.stats().wasmBytes as number);
    return { heap, wasm };
  };
  const restart = async () => {
    const before = await page.evaluate(() => (window as any).games.a.snapshot().hashAtStart);
    await page.evaluate(() => (window as any).games.a.restart());
    // A fresh world from the same seed: same starting hash, frames counting again.
    await page.waitForFunction(() => (window as any).games.a.snapshot().frame > 0 && (window as any).games.a.stats());
    expect(await page.evaluate(() => (window as any).games.a.snapshot().hashAtStart)).toBe(before);
  };
  for (let i = 0; i < 5; i++) await restart(); // sizes the heaps
  const first = await measure();
  for (let i = 0; i < 20; i++) await restart();
  const last = await measure();
  expect(last.wasm).toBe(first.wasm);
  expect(last.heap - first.heap).toBeLessThan(2_000_000);
  expect(await page.locator('#a canvas').count()).toBe(1);
});

/** Counts animation-frame callbacks that run (window.rafRuns), from before the page's scripts. */
const countAnimationFrames = (page: Page) =>
  page.addInitScript(() => {
    const w = window as any;
    w.rafRuns = 0;
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) =>
      raf((t) => {
        w.rafRuns++;
        cb(t);
      });
  });

test("two restarts without awaiting the first end in one session (the last one's) with one canvas; destroy() leaves no animation frame running", async ({
  page,
}) => {
  test.setTimeout(120_000);
  await countAnimationFrames(page);
  await libraryPage(page);
  expect(await page.evaluate(() => (window as any).mountAt('a', { mode: 'simulation', seed: 1, quality: 'low' }))).toBe(true);
  const results = await page.evaluate(async () => {
    const g = (window as any).games.a;
    const settled = await Promise.allSettled([g.restart({ seed: 2 }), g.restart({ seed: 3 })]);
    return settled.map((s) => s.status);
  });
  // The first is superseded by the second: it settles either way, and the second one wins.
  expect(results[1]).toBe('fulfilled');
  await expect.poll(() => page.evaluate(() => (window as any).games.a.snapshot().frame), { timeout: 30_000 }).toBeGreaterThan(2);
  expect(await page.evaluate(() => (window as any).games.a.snapshot().seed)).toBe(3);
  expect(await page.locator('canvas').count()).toBe(1);

  // A restart still booting when the instance is destroyed: nothing of it survives.
  const after = await page.evaluate(async () => {
    const w = window as any;
    const g = w.games.a;
    const pending = g.restart({ seed: 4 }).catch(() => null);
    g.destroy();
    await pending;
    w.rafRuns = 0;
    await new Promise((done) => setTimeout(done, 2000));
    return { rafRuns: w.rafRuns, canvases: document.querySelectorAll('canvas').length };
  });
  expect(after).toEqual({ rafRuns: 0, canvases: 0 });
});

test('iframe protocol: two restart commands in a row leave one canvas and the last seed; a restart to a missing scene and then a valid one clears the error', async ({
  page,
}) => {
  test.setTimeout(150_000);
  await iframeParent(page, (parent) => parent);
  await expect.poll(async () => (await frameSnap(page).catch(() => ({ frame: 0 }))).frame, { timeout: 60_000 }).toBeGreaterThan(2);
  const replyTo = (id: string) =>
    page.waitForFunction((i) => (window as any).received.find((m: any) => m.data?.id === i)?.data, id, { timeout: 45_000 }).then((h) => h.jsonValue());

  await page.evaluate(() => {
    const w = window as any;
    w.send({ phago: 1, id: 'r1', command: 'restart', options: { seed: 21 } });
    w.send({ phago: 1, id: 'r2', command: 'restart', options: { seed: 22 } });
  });
  expect(await replyTo('r2')).toMatchObject({ reply: 'restart', ok: true });
  await replyTo('r1');
  await expect.poll(async () => (await frameSnap(page)).frame, { timeout: 30_000 }).toBeGreaterThan(2);
  expect((await frameSnap(page)).seed).toBe(22);
  expect(await frame(page).locator('canvas').count()).toBe(1);

  await page.evaluate(() => (window as any).send({ phago: 1, id: 'missing', command: 'restart', options: { scene: 'no-such-scene' } }));
  expect(await replyTo('missing')).toMatchObject({ ok: false, error: expect.stringContaining('no-such-scene') });
  await expect(frame(page).locator('#fatal')).toBeVisible();
  expect((await frameSnap(page)).error).toContain('no-such-scene');

  await page.evaluate(() => (window as any).send({ phago: 1, id: 'valid', command: 'restart', options: { scene: 'demo', seed: 23 } }));
  expect(await replyTo('valid')).toMatchObject({ ok: true });
  await expect.poll(async () => (await frameSnap(page)).frame, { timeout: 30_000 }).toBeGreaterThan(2);
  const snap = await frameSnap(page);
  expect({ error: snap.error, seed: snap.seed, scene: snap.scene, state: snap.state }).toEqual({ error: null, seed: 23, scene: 'demo', state: 'playing' });
  await expect(frame(page).locator('#fatal')).toBeHidden();
  expect(await frame(page).locator('canvas').count()).toBe(1);
});

test("iframe protocol: a restart with options keeps the lab's experiment of the frame's URL; naming another mode leaves it", async ({ page }) => {
  test.setTimeout(150_000);
  await iframeParent(page, (parent) => parent, 'experiment=division&quality=low&seed=9');
  const lab = async () => {
    const s = await frameSnap(page).catch(() => null);
    return s && { mode: s.mode, scene: s.scene, seed: s.seed, experiment: s.lab?.experiment ?? null };
  };
  await expect.poll(lab, { timeout: 60_000 }).toEqual({ mode: 'lab', scene: 'pond-drop', seed: 9, experiment: 'division' });
  const replyTo = (id: string) =>
    page.waitForFunction((i) => (window as any).received.find((m: any) => m.data?.id === i)?.data, id, { timeout: 45_000 }).then((h) => h.jsonValue());

  await page.evaluate(() => (window as any).send({ phago: 1, id: 'seed', command: 'restart', options: { seed: 12 } }));
  expect(await replyTo('seed')).toMatchObject({ ok: true });
  await expect.poll(lab, { timeout: 30_000 }).toEqual({ mode: 'lab', scene: 'pond-drop', seed: 12, experiment: 'division' });
  await expect(frame(page).locator('.lab-guide-title')).toContainText(/division/i);

  await page.evaluate(() => (window as any).send({ phago: 1, id: 'sim', command: 'restart', options: { mode: 'simulation' } }));
  expect(await replyTo('sim')).toMatchObject({ ok: true });
  await expect.poll(lab, { timeout: 30_000 }).toEqual({ mode: 'simulation', scene: 'demo', seed: 12, experiment: null });
});

test("mount() takes the lab's experiment option and restart(options) keeps it", async ({ page }) => {
  test.setTimeout(120_000);
  await libraryPage(page);
  expect(await page.evaluate(() => (window as any).mountAt('a', { experiment: 'pond-hunt', quality: 'low', seed: 5 }))).toBe(true);
  const lab = () =>
    page.evaluate(() => {
      const s = (window as any).games.a.snapshot();
      return { mode: s.mode, scene: s.scene, seed: s.seed, experiment: s.lab?.experiment ?? null };
    });
  await expect.poll(lab, { timeout: 60_000 }).toEqual({ mode: 'lab', scene: 'pond-drop', seed: 5, experiment: 'pond-hunt' });
  await page.evaluate(() => (window as any).games.a.restart({ seed: 6 }));
  await expect.poll(lab, { timeout: 60_000 }).toEqual({ mode: 'lab', scene: 'pond-drop', seed: 6, experiment: 'pond-hunt' });
  const refused = await page.evaluate(() =>
    (window as any).games.a.restart({ experiment: 'alchemy' }).then(
      () => 'ok',
      (e: Error) => e.message,
    ),
  );
  expect(refused).toContain('experiment="alchemy"');
});
