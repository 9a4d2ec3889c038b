// typescript-eslint over the front end, the tests and the scripts (`npm run lint`, a stage of
// scripts/test.sh). TypeScript files get the recommended and the type-aware recommended rules;
// the Node scripts (.mjs, outside tsconfig.json) the recommended rules without type information.
import js from '@eslint/js';
import { defineConfig } from 'eslint/config';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default defineConfig(
  { ignores: ['node_modules/', 'dist/', 'build/', 'test-results/', 'web/src/core/generated/', 'wasm/third_party/'] },
  js.configs.recommended,
  tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } },
  },
  {
    // Pixi's index registers what the app never uses, all of it in the first frame's JavaScript:
    // the front end takes Pixi's classes from render/pixi.ts, which imports them one by one.
    files: ['web/src/**/*.ts'],
    ignores: ['web/src/render/pixi.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': [
        'error',
        {
          paths: [{ name: 'pixi.js', message: 'import from render/pixi.ts (one module per class)', allowTypeImports: true }],
          // Pixi's Application and WebGLRenderer set up every system and pipe Pixi ships (and the WebGPU
          // and Canvas renderers' chunks): render/pixi_renderer.ts and pixi_app.ts list what the view uses.
          patterns: [
            {
              group: ['pixi.js/lib/app/*', 'pixi.js/lib/rendering/renderers/autoDetectRenderer', 'pixi.js/lib/rendering/renderers/gl/WebGLRenderer'],
              message: 'use render/pixi_app.ts (PixiApp, PixiRenderer)',
              allowTypeImports: true,
            },
          ],
        },
      ],
      // Attached by side-effect modules of Pixi's index that render/pixi.ts leaves out: undefined here.
      'no-restricted-properties': [
        'error',
        { object: 'Texture', property: 'from', message: 'new Texture({ source: new CanvasSource(…) }) (Texture.from comes with the index)' },
        { object: 'TextureSource', property: 'from', message: 'construct the source (TextureSource.from comes with the index)' },
      ],
    },
  },
  {
    // Tests read JSON fixtures and, inside page.evaluate(), the globals their own test pages
    // define: untyped by nature, so `any` is allowed there and nowhere else.
    files: ['**/*.test.ts', 'tests/**/*.ts', 'wasm/tests/js/**/*.ts'],
    rules: {
      '@typescript-eslint/no-explicit-any': 'off',
      '@typescript-eslint/no-unsafe-argument': 'off',
      '@typescript-eslint/no-unsafe-assignment': 'off',
      '@typescript-eslint/no-unsafe-call': 'off',
      '@typescript-eslint/no-unsafe-member-access': 'off',
      '@typescript-eslint/no-unsafe-return': 'off',
    },
  },
  {
    files: ['**/*.mjs', '**/*.js'],
    extends: [tseslint.configs.disableTypeChecked],
    languageOptions: { globals: globals.node },
  },
);
