// Bakes the renderer's images for the default seed into a built site (a vite plugin, bakedTextures,
// runs it after each build): the built texture worker draws them in headless Chromium exactly as it does on the
// page, and each is written as a PNG next to it, keyed by the worker's content hash
// (assets/texture_worker-<hash>.js -> assets/textures-<hash>/<image>.png), so a bake always matches the
// drawing code that made it. The page then fetches these instead of drawing for seconds in the worker
// (web/src/render/texture_images.ts); other seeds are still drawn. Every PNG is decoded again and its
// texels, as WebGL uploads them, compared with the drawn image's: any difference fails the build.
// Chromium's PNG then has its image data deflated again at zlib's level 9 (png_recompress.mjs: the
// same scanlines, checked).
//   node scripts/bake_textures.mjs [dist dir]
import { createServer } from 'node:http';
import { mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { recompressPng } from './png_recompress.mjs';

/** The seed baked: the page's default (web/src/app/url_params.ts, DEFAULT_SEED). */
export const BAKED_SEED = 1;

const TYPES = { '.html': 'text/html', '.js': 'text/javascript' };

/* global document, Worker, OffscreenCanvas, createImageBitmap, FileReader -- inside page.evaluate() */
// In the page: draws with the worker, encodes each image as PNG, decodes it again and compares the
// uploaded texels of both (readPixels of a framebuffer over each texture: premultiplied, exact).
async function bakeInPage({ worker, seed }) {
  const drawn = await new Promise((resolve, reject) => {
    const w = new Worker(worker, { type: 'module' });
    w.onmessage = (e) => resolve(e.data);
    w.onerror = (e) => reject(new Error(e.message || 'texture worker failed'));
    w.postMessage(seed);
  });
  const gl = document.createElement('canvas').getContext('webgl2');
  const texels = (bitmap) => {
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0);
    const px = new Uint8Array(bitmap.width * bitmap.height * 4);
    gl.readPixels(0, 0, bitmap.width, bitmap.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
    gl.deleteFramebuffer(fb);
    gl.deleteTexture(t);
    return px;
  };
  const out = {};
  for (const [name, bitmap] of Object.entries(drawn)) {
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    canvas.getContext('2d').drawImage(bitmap, 0, 0);
    const png = await canvas.convertToBlob({ type: 'image/png' });
    // Decoded as the page decodes it (texture_images.ts).
    const back = await createImageBitmap(png, { premultiplyAlpha: 'premultiply', colorSpaceConversion: 'none' });
    const a = texels(bitmap),
      b = texels(back);
    let differ = 0;
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) differ++;
    const base64 = await new Promise((resolve) => {
      const r = new FileReader();
      r.onload = () => resolve(String(r.result).replace(/^data:[^,]*,/, ''));
      r.readAsDataURL(png);
    });
    out[name] = { width: bitmap.width, height: bitmap.height, differ, base64 };
  }
  return out;
}

/** Bakes into `dist` (the site's or the library's output folder); returns what it wrote. */
export async function bakeTextures(dist) {
  const assets = join(dist, 'assets');
  const worker = readdirSync(assets).find((f) => /^texture_worker-[^/]+\.js$/.test(f));
  if (!worker) throw new Error(`bake_textures: no texture worker in ${assets}`);
  const hash = worker.replace(/^texture_worker-(.+)\.js$/, '$1');
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent((req.url ?? '/').split('?')[0]));
    if (path === '/') {
      res.setHeader('content-type', 'text/html');
      return res.end('<!doctype html><title>bake</title>');
    }
    try {
      const body = readFileSync(join(dist, path));
      res.setHeader('content-type', TYPES[extname(path)] ?? 'application/octet-stream');
      res.end(body);
    } catch {
      res.statusCode = 404;
      res.end();
    }
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const { chromium } = await import('@playwright/test');
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--disable-gpu', '--enable-unsafe-swiftshader'] });
  try {
    const page = await browser.newPage();
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    const images = await page.evaluate(bakeInPage, { worker: `/assets/${worker}`, seed: BAKED_SEED });
    const dir = join(assets, `textures-${hash}`);
    mkdirSync(dir, { recursive: true });
    const written = [];
    for (const [name, im] of Object.entries(images)) {
      if (im.differ) throw new Error(`bake_textures: ${name}.png decodes to ${im.differ} texel bytes unlike the drawn image`);
      // Deflated again at level 9 (about 28 % smaller), the same scanlines: the pixels compared above.
      const bytes = recompressPng(Buffer.from(im.base64, 'base64'));
      writeFileSync(join(dir, `${name}.png`), bytes);
      written.push({ file: `assets/textures-${hash}/${name}.png`, width: im.width, height: im.height, bytes: bytes.length });
    }
    return written;
  } finally {
    await browser.close();
    server.close();
  }
}

/** The vite plugin (vite.config.ts, vite.lib.config.ts): bakes into the output folder after each build. */
export function bakedTextures() {
  let outDir = 'dist';
  return {
    name: 'phago-baked-textures',
    apply: 'build',
    configResolved: (c) => void (outDir = c.build.outDir),
    closeBundle: async () => void (await bakeTextures(outDir)),
  };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const dist = process.argv[2] ?? fileURLToPath(new URL('../dist', import.meta.url));
  for (const w of await bakeTextures(dist)) console.log(`${w.file} ${w.width}x${w.height} ${w.bytes} bytes`);
}
