// Textures from drawn images: a canvas drawn on the page, or an ImageBitmap the texture worker
// made (texture_images.ts). Both keep the canvas's own premultiplied texels, so either uploads the
// same picture.
import { CanvasSource, ImageSource, Texture } from './pixi';

export type TextureImage = HTMLCanvasElement | OffscreenCanvas | ImageBitmap;

export interface TextureUse {
  repeat?: boolean;
  /** For textures shown much smaller than drawn (they would shimmer); trilinear sampling costs
   * fill rate, which a software rasteriser feels, so textures that are magnified skip it. */
  minified?: boolean;
}

export function toTexture(image: TextureImage, use: TextureUse = {}): Texture {
  const options = {
    autoGenerateMipmaps: !!use.minified,
    scaleMode: 'linear',
    addressMode: use.repeat ? 'repeat' : 'clamp-to-edge',
  } as const;
  const source =
    typeof ImageBitmap !== 'undefined' && image instanceof ImageBitmap
      ? new ImageSource({ resource: image, ...options })
      : new CanvasSource({ resource: image as HTMLCanvasElement, ...options });
  return new Texture({ source });
}
