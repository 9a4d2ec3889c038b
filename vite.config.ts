import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Connect, Plugin } from 'vite';
import { bakedTextures } from './scripts/bake_textures.mjs';
import { pixiLibAlias, pixiSkippedImports } from './scripts/pixi_lib_alias.mjs';
import { startScreenHtml } from './scripts/start_screen_html.mjs';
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

/** Writes build/bundle-stats.json: every emitted chunk, what it imports (statically and
 * dynamically) and its modules' rendered sizes, and the worker scripts, for the size budget
 * (scripts/bench/sizes.mjs). */
function bundleStats(): Plugin {
  return {
    name: 'phago-bundle-stats',
    apply: 'build',
    generateBundle(_options, bundle) {
      const chunks = Object.values(bundle).flatMap((c) =>
        c.type !== 'chunk'
          ? []
          : [
              {
                file: c.fileName,
                name: c.name,
                isEntry: c.isEntry,
                isDynamicEntry: c.isDynamicEntry,
                imports: c.imports,
                dynamicImports: c.dynamicImports,
                modules: Object.fromEntries(Object.entries(c.modules).map(([id, m]) => [id.replace(process.cwd() + '/', ''), m.renderedLength])),
              },
            ],
      );
      // Workers are built on their own and arrive here as assets.
      const workers = Object.values(bundle)
        .filter((a) => a.type === 'asset' && /worker-[^/]*\.js$/.test(a.fileName))
        .map((a) => a.fileName);
      mkdirSync('build', { recursive: true });
      writeFileSync('build/bundle-stats.json', JSON.stringify({ chunks, workers }, null, 1) + '\n');
    },
  };
}

/** The first frame's dynamic chunks, in the order they are needed: the wasm glue, then the session
 * (PixiJS, its WebGL renderer and ours: the world is built by its code), each followed by the
 * chunks it imports (whatever names the bundler gives them). Hinted after the page's own script,
 * stylesheet and first chunk, so the start screen's code is asked for first; without the hint the
 * session chunk was requested only once the page's script ran, behind the renderer's images, and
 * arrived last. */
const FIRST_FRAME_DYNAMIC = ['phago_core', 'session_module'];
const chunkName = (file: string) => /^assets\/([A-Za-z_]+)-[^/]*\.js$/.exec(file)?.[1] ?? '';

/** Preload hints in the page's <head> for the wasm core and the first frame's dynamic chunks:
 * their downloads start with the page's scripts, not after they ran (web/src/embed/app.ts fetches the same URL and compiles it as it
 * streams in). */
function preloadWasm(): Plugin {
  return {
    name: 'phago-preload-wasm',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(_html, ctx) {
        const bundle = ctx.bundle ?? {};
        const files = Object.keys(bundle);
        const wasm = files.find((f) => /phago_core-[^/]*\.wasm$/.test(f));
        if (!wasm) return [];
        // Fetched and compiled while the core downloads instead of when the renderer asks for them.
        // (The entries' own static imports are hinted by Vite already.)
        const hinted = new Set<string>();
        const chunks: string[] = [];
        const walk = (f: string, into: string[] | null) => {
          const c = bundle[f];
          if (hinted.has(f) || c?.type !== 'chunk') return;
          hinted.add(f);
          into?.push(f);
          for (const i of c.imports) walk(i, into);
        };
        for (const [f, c] of Object.entries(bundle)) if (c.type === 'chunk' && c.isEntry) walk(f, null);
        for (const name of FIRST_FRAME_DYNAMIC) files.filter((f) => chunkName(f) === name).forEach((f) => walk(f, chunks));
        return [
          { tag: 'link', attrs: { rel: 'preload', href: `./${wasm}`, as: 'fetch', type: 'application/wasm', crossorigin: '' }, injectTo: 'head-prepend' },
          ...chunks.map((f) => ({ tag: 'link', attrs: { rel: 'modulepreload', href: `./${f}`, crossorigin: '' }, injectTo: 'head' as const })),
        ];
      },
    },
  };
}

// The repo root is the Vite root: index.html lives here, static scene files in public/.
export default defineConfig({
  root: '.',
  // Relative base so dist/ can be served from any path; scene fetches use import.meta.env.BASE_URL.
  base: './',
  publicDir: 'public',
  resolve: { alias: [pixiLibAlias] },
  plugins: [
    pixiSkippedImports(),
    bundleStats(),
    preloadWasm(),
    bakedTextures(),
    startScreenHtml(),
    ...(process.env.PHAGO_TEST_SCENES === '1' ? [testScenes()] : []),
  ],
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
