// Start-up (issue 4): a loading indicator with progress, and a clear message instead of a blank
// page when the browser lacks WebAssembly or WebGL; what the first frame loads and draws on (issue 14).
import { expect, test } from '@playwright/test';
import { snap } from './game_helpers';

test.use({ viewport: { width: 480, height: 300 } });

test('a loading indicator shows progress while the core loads, then goes away', async ({ page }) => {
  // Hold the wasm back until the indicator has been seen (the page preloads it from its head, so
  // a fixed delay can be over before the page's script shows anything).
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  await page.route('**/*.wasm', async (route) => {
    await held;
    await route.continue();
  });
  await page.goto('/?mode=simulation&scene=test-feed');
  const loading = page.locator('#loading');
  await expect(loading).toBeVisible();
  await expect(loading).toContainText(/Loading/);
  await expect(loading).toContainText(/%/);
  release();
  await expect(loading).toBeHidden({ timeout: 45_000 });
  expect((await snap(page)).error).toBeNull();
});

test('without WebAssembly the page says so instead of staying blank', async ({ page }) => {
  await page.addInitScript(() => {
    // @ts-expect-error: removing the global on purpose
    delete window.WebAssembly;
  });
  await page.goto('/?mode=game');
  await expect(page.getByText(/cannot run WebAssembly/)).toBeVisible();
  await expect(page.getByText(/Phago cannot start/)).toBeVisible();
  expect((await snap(page)).error).toMatch(/WebAssembly/);
});

test('without WebGL the page says so instead of staying blank', async ({ page }) => {
  await page.addInitScript(() => {
    // eslint-disable-next-line @typescript-eslint/unbound-method -- called below with .call(this)
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (/webgl/i.test(type)) return null;
      return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('/?mode=game');
  await expect(page.getByText(/WebGL/).first()).toBeVisible({ timeout: 30_000 });
  await expect(page.getByText(/Phago cannot start/)).toBeVisible();
  expect((await snap(page)).error).toMatch(/WebGL/);
});

/** Holds back the app's scripts (the first chunk and what it imports): what shows is index.html
 * and its first script alone. */
async function withoutTheApp(page: import('@playwright/test').Page): Promise<void> {
  await page.route(/\/assets\/(main|app)-[^/]*\.js$/, (route) => route.abort());
}

test('index.html paints the start screen itself: progress from localStorage, links that work without the app', async ({ page }) => {
  await page.addInitScript(() => {
    localStorage.setItem('phago.done.game', '1');
    localStorage.setItem('phago.record.chase', '83.4');
  });
  await withoutTheApp(page);
  await page.goto('/?seed=3&timeLimit=30');
  const start = page.locator('#start');
  await expect(start).toBeVisible();
  expect(await page.evaluate(() => 'phago' in window), 'the app did not run').toBe(false);
  // The first script filled in what the app would: Chase open with its best time, Survival locked.
  await expect(page.locator('#start-chase')).toContainText('Best: 1:23.4');
  await expect(page.locator('#start-chase')).toHaveAttribute('href', '?seed=3&timeLimit=30&mode=game&scene=chase');
  await expect(page.locator('#start-survival')).toBeDisabled();
  await expect(page.locator('#start-survival')).toContainText('Locked: succeed once in Chase first');
  await expect(page.locator('#start-survival')).not.toHaveAttribute('href', /./);
  await expect(page.locator('#start-game')).toContainText('A 30-second round');
  // Keyboard: the browser focused Game; Tab reaches Simulation; Enter follows the link.
  await expect(page.locator('#start-game')).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(page.locator('#start-simulation')).toBeFocused();
  await page.keyboard.press('Enter');
  await page.waitForURL(/\?seed=3&timeLimit=30&mode=simulation$/);
  // A page with a mode never shows it.
  await expect(start).toBeHidden();
});

test('the app takes the start screen over as painted: same pixels, and its entries start the mode in place', async ({ page }) => {
  await page.setViewportSize({ width: 960, height: 800 });
  await page.route('**/*.wasm', () => {}); // no dish behind either picture
  await page.addInitScript(() => localStorage.setItem('phago.done.game', '1'));
  await withoutTheApp(page);
  await page.goto('/?seed=1');
  await expect(page.locator('#start')).toBeVisible();
  const painted = await page.screenshot();
  await page.unroute(/\/assets\/(main|app)-[^/]*\.js$/);
  await page.goto('/?seed=1');
  await page.waitForFunction(() => performance.getEntriesByName('phago:start-screen').length > 0);
  expect(await page.screenshot(), 'the start screen once the app runs').toEqual(painted);
  // The app handles the link itself: no navigation, the choice waits for the core.
  await page.locator('#start-chase').click();
  expect(page.url()).toMatch(/\/\?seed=1$/);
  await expect(page.locator('#start')).toBeVisible();
});

test('the start screen shows before the physics core has arrived, and a mode chosen then starts once it has', async ({ page }) => {
  // Hold the wasm back until the choice is made: the start screen must not wait for it.
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  let wasmServed = false;
  await page.route('**/*.wasm', async (route) => {
    await held;
    wasmServed = true;
    await route.continue();
  });
  await page.goto('/?seed=1&scene=test-feed');
  await expect(page.locator('#start-game')).toBeVisible();
  await expect(page.locator('#loading')).toBeHidden();
  expect(wasmServed).toBe(false);
  await page.locator('#start-game').click();
  release();
  await expect.poll(async () => (await snap(page)).state, { timeout: 45_000 }).toBe('playing');
  const s = await snap(page);
  expect(s.mode).toBe('game');
  expect(s.error).toBeNull();
  // The default seed's images came baked with the build (scripts/bake_textures.mjs), not drawn.
  const fetched = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
  expect(fetched.filter((n) => /\/textures-[^/]+\/[a-z]+\.png$/.test(n))).toHaveLength(5);
  expect(fetched.some((n) => /texture_worker-[^/]*\.js$/.test(n))).toBe(false);
});

test('a seed without baked images has them drawn off the main thread, in the worker', async ({ page }) => {
  await page.goto('/?mode=simulation&seed=7&scene=test-feed');
  await expect.poll(async () => (await snap(page)).state, { timeout: 45_000 }).toBe('playing');
  expect((await snap(page)).error).toBeNull();
  const fetched = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
  expect(fetched.some((n) => /texture_worker-[^/]*\.js$/.test(n))).toBe(true);
  expect(fetched.some((n) => /\.png$/.test(n))).toBe(false);
});

test('the baked images upload texel for texel what the worker draws for the default seed', async ({ page }) => {
  await page.goto('/?mode=simulation&seed=1&scene=test-feed');
  await expect.poll(async () => (await snap(page)).state, { timeout: 45_000 }).toBe('playing');
  const png = await page.evaluate(() =>
    performance
      .getEntriesByType('resource')
      .map((e) => e.name)
      .find((n) => /\/textures-[^/]+\/atlas\.png$/.test(n)),
  );
  expect(png).toBeTruthy();
  const hash = /textures-([^/]+)\//.exec(png!)![1];
  // The worker of this build draws the images again; each is compared with the served PNG, both
  // uploaded to WebGL and read back (premultiplied texels, as the renderer samples them).
  const result = await page.evaluate(
    async ({ worker, base, seed }) => {
      const drawn: Record<string, ImageBitmap> = await new Promise((resolve) => {
        const w = new Worker(worker, { type: 'module' });
        w.onmessage = (e) => resolve(e.data as Record<string, ImageBitmap>);
        w.postMessage(seed);
      });
      const gl = document.createElement('canvas').getContext('webgl2')!;
      const texels = (b: ImageBitmap) => {
        gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, b);
        const fb = gl.createFramebuffer();
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, gl.getParameter(gl.TEXTURE_BINDING_2D) as WebGLTexture, 0);
        const px = new Uint8Array(b.width * b.height * 4);
        gl.readPixels(0, 0, b.width, b.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return px;
      };
      const out: Record<string, { size: string; differ: number; opaqueOnly: boolean }> = {};
      for (const [name, bitmap] of Object.entries(drawn)) {
        const res = await fetch(`${base}${name}.png`);
        const baked = await createImageBitmap(await res.blob(), { premultiplyAlpha: 'premultiply', colorSpaceConversion: 'none' });
        const a = texels(bitmap),
          b = texels(baked);
        let differ = 0,
          translucent = false;
        for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) differ++;
        for (let i = 3; i < a.length; i += 4) if (a[i] !== 255) translucent = true;
        out[name] = { size: `${baked.width}x${baked.height} vs ${bitmap.width}x${bitmap.height}`, differ, opaqueOnly: !translucent };
      }
      return out;
    },
    { worker: `/assets/texture_worker-${hash}.js`, base: `/assets/textures-${hash}/`, seed: 1 },
  );
  expect(Object.keys(result).sort()).toEqual(['atlas', 'broad', 'dust', 'grain', 'wall']);
  for (const [name, r] of Object.entries(result)) {
    expect(r.size.split(' vs ')[0], name).toBe(r.size.split(' vs ')[1]);
    expect(r.differ, name).toBe(0);
  }
  // The atlas has translucent texels, where premultiplication could have lost something.
  expect(result.atlas!.opaqueOnly).toBe(false);
});

test('the first frame loads no settings, help or lab panel and draws on the one context made while loading; a panel loads when opened', async ({ page }) => {
  // Every canvas given a WebGL 2 context: only the one made while loading, which Pixi adopts.
  await page.addInitScript(() => {
    const seen = new Set<HTMLCanvasElement>();
    (window as unknown as { webgl2Canvases: Set<HTMLCanvasElement> }).webgl2Canvases = seen;
    // eslint-disable-next-line @typescript-eslint/unbound-method -- called below with .call(this)
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl2') seen.add(this);
      return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('/?mode=simulation&seed=1');
  await page.waitForFunction(() => window.phago?.stats()?.firstFrameMs != null, null, { timeout: 45_000 });
  const scripts = () =>
    page.evaluate(() =>
      performance
        .getEntriesByType('resource')
        .map((e) => new URL(e.name).pathname)
        .filter((p) => p.endsWith('.js')),
    );
  expect((await scripts()).filter((p) => /\/(settings_panel|help_panel|lab_panel)-[^/]*\.js$/.test(p))).toEqual([]);
  // One canvas, whose context has the attributes Pixi gives its own (render/early_view.ts).
  const view = await page.evaluate(() => {
    const canvases = document.querySelectorAll('canvas');
    const c = canvases[0]!;
    const contexts = [...(window as unknown as { webgl2Canvases: Set<HTMLCanvasElement> }).webgl2Canvases];
    return {
      count: canvases.length,
      contexts: contexts.length,
      drawnOnIt: contexts[0] === c,
      width: c.width,
      height: c.height,
      attrs: c.getContext('webgl2')?.getContextAttributes() ?? null,
    };
  });
  expect(view).toMatchObject({ count: 1, contexts: 1, drawnOnIt: true });
  expect([view.width, view.height]).toEqual([480, 300]);
  expect(view.attrs).toMatchObject({ alpha: false, antialias: true, premultipliedAlpha: true, stencil: true, depth: true, preserveDrawingBuffer: false });
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Settings' }).click();
  await expect(page.locator('#setting-quality')).toBeVisible();
  expect((await scripts()).some((p) => /\/settings_panel-[^/]*\.js$/.test(p))).toBe(true);
  expect((await snap(page)).error).toBeNull();
});
