import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Connect, Plugin } from 'vite';
import { defineConfig } from 'vitest/config';

/** With PHAGO_TEST_SCENES=1 (the e2e tests and the bench), the dev and preview servers also serve
 * the fixtures of tests/scenes/ as scenes/<name>.json; they are never part of dist/. */
function testScenes(): Plugin {
  const dir = fileURLToPath(new URL('./tests/scenes/', import.meta.url));
  const serve: Connect.NextHandleFunction = (req, res, next) => {
    const name = /^\/([a-z0-9-]+\.json)$/.exec((req.url ?? '').split('?')[0] ?? '')?.[1];
    if (!name || !existsSync(join(dir, name))) return next();
    res.setHeader('content-type', 'application/json');
    res.end(readFileSync(join(dir, name)));
  };
  return {
    name: 'phago-test-scenes',
    configureServer: (server) => void server.middlewares.use('/scenes', serve),
    configurePreviewServer: (server) => void server.middlewares.use('/scenes', serve),
  };
}

// The repo root is the Vite root: index.html lives here, static scene files in public/.
export default defineConfig({
  root: '.',
  plugins: process.env.PHAGO_TEST_SCENES === '1' ? [testScenes()] : [],
  // Relative base so dist/ can be served from any path; scene fetches use import.meta.env.BASE_URL.
  base: './',
  publicDir: 'public',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Pixi is large; one chunk warning at the default 500 kB is noise here.
    chunkSizeWarningLimit: 1500,
    // The page, and the embedding example (docs/embedding.md) as part of the site.
    rollupOptions: { input: { main: 'index.html', 'two-games': 'examples/two-games.html' } },
  },
  server: { host: '127.0.0.1' },
  test: {
    // Playwright specs live in tests/e2e and must not be picked up by vitest.
    include: ['web/**/*.test.ts', 'wasm/tests/js/**/*.test.ts', 'scripts/**/*.test.ts'],
    environment: 'node',
  },
});
