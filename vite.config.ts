import { defineConfig } from 'vitest/config';

// The repo root is the Vite root: index.html lives here, static scene files in public/.
export default defineConfig({
  root: '.',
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
