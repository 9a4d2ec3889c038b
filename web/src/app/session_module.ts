// The session with everything it draws with (PixiJS, the renderer, the layers): loaded as its own
// chunk (web/src/embed/app.ts imports it dynamically), so the page's first script is small, the
// start screen shows at once and the wasm downloads and compiles while this chunk loads.
// Pixi's shader and uniform code without new Function(), so a strict Content-Security-Policy
// (no 'unsafe-eval', docs/embedding.md) works.
import 'pixi.js/unsafe-eval';

export { Session } from './session';
