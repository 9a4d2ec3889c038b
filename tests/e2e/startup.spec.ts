// Start-up (issue 4): a loading indicator with progress, and a clear message instead of a blank
// page when the browser lacks WebAssembly or WebGL.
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
