// The renderer's drawn images for one seed: the atlas and the slide's tiles. Drawing them is the
// largest part of the renderer's start-up, so the page starts it at once (prepareTextureImages,
// from web/src/embed/app.ts, before the physics core and PixiJS have loaded) in a worker on
// OffscreenCanvas (texture_worker.ts), and the renderer takes the result when it is created
// (takeTextureImages). Where workers or OffscreenCanvas are missing, or the worker fails, the
// same functions draw on the page. No PixiJS here.
import { drawAtlasImage } from './atlas_image';
import { grainTile, illuminationTile, slideTile, wallShade, type Canvas2D } from './textures';
import type { TextureImage } from './texture_source';

export interface TextureImages<T = TextureImage> {
  atlas: T;
  dust: T;
  broad: T;
  grain: T;
  wall: T;
}

/** Draws every image for `seed` (on the page, or in the worker). */
export function drawTextureImages(seed: number): TextureImages<Canvas2D> {
  return { atlas: drawAtlasImage(seed), dust: slideTile(seed), broad: illuminationTile(seed), grain: grainTile(seed), wall: wallShade() };
}

// Started but not yet taken, by seed (each is taken once, by the renderer created for that seed).
const prepared = new Map<number, Promise<TextureImages>>();

/** Starts drawing the images for `seed` off the main thread, for a renderer created later. */
export function prepareTextureImages(seed: number): void {
  if (!prepared.has(seed)) prepared.set(seed, inWorker(seed));
}

/** The images for `seed`: the prepared ones if any, else drawn now. */
export function takeTextureImages(seed: number): Promise<TextureImages> {
  const p = prepared.get(seed);
  prepared.delete(seed);
  return p ?? inWorker(seed);
}

function inWorker(seed: number): Promise<TextureImages> {
  if (typeof Worker === 'undefined' || typeof OffscreenCanvas === 'undefined') return Promise.resolve(drawTextureImages(seed));
  return new Promise<TextureImages>((resolve, reject) => {
    const worker = new Worker(new URL('./texture_worker.ts', import.meta.url), { type: 'module', name: 'phago-textures' });
    worker.onmessage = (e: MessageEvent<TextureImages<ImageBitmap>>) => {
      worker.terminate();
      resolve(e.data);
    };
    worker.onerror = (e) => {
      worker.terminate();
      reject(new Error(e.message || 'the texture worker failed'));
    };
    worker.postMessage(seed);
  }).catch(() => drawTextureImages(seed)); // e.g. a CSP without worker-src: draw on the page
}
