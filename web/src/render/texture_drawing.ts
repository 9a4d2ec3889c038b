// Draws the renderer's images for one seed (the atlas and the slide's tiles) on 2D canvases: the
// texture worker's job (texture_worker.ts), and the page's where the worker cannot run
// (texture_images.ts loads this module only then). No PixiJS here.
import { drawAtlasImage } from './atlas_image';
import type { TextureImages } from './texture_images';
import { grainTile, illuminationTile, slideTile, wallShade, type Canvas2D } from './textures';

/** Draws every image for `seed` (on the page, or in the worker). */
export function drawTextureImages(seed: number): TextureImages<Canvas2D> {
  return { atlas: drawAtlasImage(seed), dust: slideTile(seed), broad: illuminationTile(seed), grain: grainTile(seed), wall: wallShade() };
}
