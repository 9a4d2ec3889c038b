// The renderer's drawn images for one seed: the atlas and the slide's tiles. Drawing them is the
// largest part of the renderer's start-up, so the page starts it at once (prepareTextureImages,
// from web/src/embed/app.ts, before the physics core and PixiJS have loaded) in a worker on
// OffscreenCanvas (texture_worker.ts), and the renderer takes the result when it is created
// (takeTextureImages). Where workers or OffscreenCanvas are missing, or the worker fails, the
// same functions (texture_drawing.ts, loaded only then) draw on the page. For the default seed a built site carries the images baked as
// PNGs (scripts/bake_textures.mjs, texel-identical, keyed by the worker's content hash): they are
// fetched and decoded instead, far quicker than drawing them; failing that, they are drawn. No PixiJS here.
import { DEFAULT_SEED } from '../app/url_params';
// The worker script's URL; in a build its name carries its content hash (texture_worker-<hash>.js).
import WORKER_URL from './texture_worker.ts?worker&url';
import type { TextureImage } from './texture_source';

export interface TextureImages<T = TextureImage> {
  atlas: T;
  dust: T;
  broad: T;
  grain: T;
  wall: T;
}

// Started but not yet taken, by seed (each is taken once, by the renderer created for that seed).
const prepared = new Map<number, Promise<TextureImages>>();

/** Starts drawing the images for `seed` off the main thread, for a renderer created later. */
export function prepareTextureImages(seed: number): void {
  if (!prepared.has(seed)) prepared.set(seed, made(seed));
}

/** The images for `seed`: the prepared ones if any, else drawn now. */
export function takeTextureImages(seed: number): Promise<TextureImages> {
  const p = prepared.get(seed);
  prepared.delete(seed);
  return p ?? made(seed);
}

const IMAGE_NAMES = ['atlas', 'dust', 'broad', 'grain', 'wall'] as const satisfies readonly (keyof TextureImages)[];

/** The images for `seed`: the baked ones where the build has them, else drawn in the worker. */
function made(seed: number): Promise<TextureImages> {
  return baked(seed)?.catch(() => inWorker(seed)) ?? inWorker(seed);
}

/** The baked images of `seed`, if a build has them (the default seed only; not the dev server). */
function baked(seed: number): Promise<TextureImages> | null {
  const worker = new URL(WORKER_URL, import.meta.url);
  const hash = /texture_worker-([^/]+)\.js$/.exec(worker.pathname)?.[1];
  if (seed !== DEFAULT_SEED || !hash || typeof createImageBitmap === 'undefined') return null;
  const load = async (name: string): Promise<ImageBitmap> => {
    const res = await fetch(new URL(`textures-${hash}/${name}.png`, worker));
    if (!res.ok) throw new Error(`baked image ${name}: HTTP ${res.status}`);
    // Premultiplied and unconverted, as the worker's canvases are: the same texels upload.
    return createImageBitmap(await res.blob(), { premultiplyAlpha: 'premultiply', colorSpaceConversion: 'none' });
  };
  return Promise.all(IMAGE_NAMES.map(load)).then((b) => Object.fromEntries(IMAGE_NAMES.map((n, i) => [n, b[i]])) as unknown as TextureImages);
}

function inWorker(seed: number): Promise<TextureImages> {
  if (typeof Worker === 'undefined' || typeof OffscreenCanvas === 'undefined') return drawOnPage(seed);
  return new Promise<TextureImages>((resolve, reject) => {
    const worker = new Worker(new URL(WORKER_URL, import.meta.url), { type: 'module', name: 'phago-textures' });
    worker.onmessage = (e: MessageEvent<TextureImages<ImageBitmap>>) => {
      worker.terminate();
      resolve(e.data);
    };
    worker.onerror = (e) => {
      worker.terminate();
      reject(new Error(e.message || 'the texture worker failed'));
    };
    worker.postMessage(seed);
  }).catch(() => drawOnPage(seed)); // e.g. a CSP without worker-src: draw on the page
}

async function drawOnPage(seed: number): Promise<TextureImages> {
  const { drawTextureImages } = await import('./texture_drawing');
  return drawTextureImages(seed);
}
