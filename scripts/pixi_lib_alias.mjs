// Resolves `pixi.js/lib/<module>` to that module of the installed PixiJS, for web/src/render/pixi.ts,
// which imports Pixi's pieces one by one (the package's exports list only its index and extension
// bundles). Used by vite.config.ts (site and vitest) and vite.lib.config.ts; tsconfig.json maps
// the same path for the types.
import { fileURLToPath } from 'node:url';

export const pixiLibAlias = {
  find: /^pixi\.js\/lib\/(.*)$/,
  replacement: `${fileURLToPath(new URL('../node_modules/pixi.js/lib/', import.meta.url))}$1.mjs`,
};

/** Imports inside PixiJS made only for their side effects, which this app does not want: each
 * resolves to an empty module. ParticleContainer registers its WebGL, WebGPU and Canvas pipes (the
 * Canvas one brings Pixi's canvas utilities, about 4 kB gzip), of which
 * web/src/render/pixi_renderer.ts lists the WebGL one itself. */
const SKIPPED = [{ importer: /\/pixi\.js\/lib\/scene\/particle-container\/shared\/ParticleContainer\.mjs$/, source: '../init.mjs' }];
const EMPTY = '\0phago-pixi-skipped';

/** The Vite plugin that skips them (site, library and vitest builds). */
export function pixiSkippedImports() {
  return {
    name: 'phago-pixi-skipped-imports',
    enforce: 'pre',
    resolveId(source, importer) {
      return importer && SKIPPED.some((s) => s.source === source && s.importer.test(importer)) ? EMPTY : null;
    },
    load(id) {
      return id === EMPTY ? 'export {};' : null;
    },
  };
}
