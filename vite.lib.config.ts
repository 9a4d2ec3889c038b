import { defineConfig } from 'vite';
import { bakedTextures } from './scripts/bake_textures.mjs';
import { pixiLibAlias, pixiSkippedImports } from './scripts/pixi_lib_alias.mjs';

// The embeddable library (docs/embedding.md): dist/lib/phago.js, one ES module, plus the wasm core
// it locates relative to itself (new URL(..., import.meta.url)) and a copy of public/ (scenes/,
// quality.json) next to it, so the folder can be served from anywhere. Built with --mode lib
// (import.meta.env.MODE === 'lib' makes assets default to the module's folder).
export default defineConfig({
  root: '.',
  base: './',
  publicDir: 'public',
  resolve: { alias: [pixiLibAlias] },
  plugins: [pixiSkippedImports(), bakedTextures()],
  build: {
    outDir: 'dist/lib',
    emptyOutDir: true,
    target: 'es2022',
    copyPublicDir: true,
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 1500,
    // An ES-module entry built like an app rather than with build.lib: library mode inlines every
    // asset as a data: URL (the 370 kB wasm as base64 in the JS), which a strict CSP's
    // connect-src would block; this way the wasm is a file located with new URL(…, import.meta.url).
    rollupOptions: {
      input: { phago: 'web/src/embed/index.ts' },
      preserveEntrySignatures: 'exports-only',
      output: { format: 'es', entryFileNames: '[name].js', chunkFileNames: 'assets/[name]-[hash].js', assetFileNames: 'assets/[name]-[hash][extname]' },
    },
  },
});
