// Resolves `pixi.js/lib/<module>` to that module of the installed PixiJS, for web/src/render/pixi.ts,
// which imports Pixi's pieces one by one (the package's exports list only its index and extension
// bundles). Used by vite.config.ts (site and vitest) and vite.lib.config.ts; tsconfig.json maps
// the same path for the types.
import { fileURLToPath } from 'node:url';

export const pixiLibAlias = {
  find: /^pixi\.js\/lib\/(.*)$/,
  replacement: `${fileURLToPath(new URL('../node_modules/pixi.js/lib/', import.meta.url))}$1.mjs`,
};
