// Worker entry: draws the renderer's images for a seed on OffscreenCanvas (texture_drawing.ts)
// and hands them back as ImageBitmaps (transferred, not copied).
import { drawTextureImages } from './texture_drawing';

self.onmessage = (e: MessageEvent<number>) => {
  const images = drawTextureImages(e.data);
  const bitmaps = Object.fromEntries(Object.entries(images).map(([k, c]) => [k, (c as OffscreenCanvas).transferToImageBitmap()]));
  (self as unknown as Worker).postMessage(bitmaps, Object.values(bitmaps));
};
