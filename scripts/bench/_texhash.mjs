// temporary: hashes every canvas drawn by textures.ts (instrumented build) for a few seeds
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
const port = 4218, root = '/work/wt/startup';
const server = spawn(process.execPath, [root + '/node_modules/vite/bin/vite.js', 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'], { cwd: root, stdio: 'ignore' });
await new Promise(r => setTimeout(r, 1500));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--disable-gpu', '--enable-unsafe-swiftshader'] });
for (const q of ['?mode=simulation&seed=1', '?mode=game&seed=7']) {
  const page = await browser.newPage({ viewport: { width: 800, height: 500 } });
  await page.goto(`http://127.0.0.1:${port}/${q}`);
  await page.waitForFunction(() => window.phago?.stats()?.firstFrameMs != null, null, { timeout: 60000 });
  const data = await page.evaluate(() => { const im = globalThis.__images; const list = im ? [im.atlas, im.dust, im.broad, im.grain, im.wall] : (globalThis.__canvases || []);
  return list.map(b => { let c = b; if (!(b instanceof HTMLCanvasElement)) { c = document.createElement('canvas'); c.width = b.width; c.height = b.height; c.getContext('2d').drawImage(b, 0, 0); } const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; return [c.width, c.height, Array.from(d)]; }); });
  console.log(q, data.map(([w, h, d]) => `${w}x${h}:` + createHash('sha1').update(Buffer.from(d)).digest('hex').slice(0, 10)).join(' '));
  await page.close();
}
await browser.close(); server.kill();
