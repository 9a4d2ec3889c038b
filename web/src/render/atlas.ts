// One atlas for every object image, so each layer is one draw call: red cells, the paramecium
// (two variants and its organelles), cilia, the amoeba's membrane profile, cytoplasm splats,
// granules, nucleus lobes, cocci, absorption cues, out-of-focus objects and the on-world markers.
// The image is drawn by atlas_image.ts (off the main thread when it can, texture_images.ts);
// this makes the texture, a frame per region and the UV lookups.
import { Rectangle, Texture } from './pixi';
import { ATLAS_SIZE, BLURRED_OBJECTS, BLURRED_STEP, PARAMECIUM_VARIANTS, REGIONS, parameciumBody, type RegionName } from './atlas_layout';
import type { EllipseUV } from './paramecium';
import { toTexture, type TextureImage } from './texture_source';

export { ATLAS_SIZE, BLURRED_STEP, PARAMECIUM_VARIANTS, REGIONS, type RegionName } from './atlas_layout';

export interface Atlas {
  texture: Texture;
  /** A sub-texture per region (for particles and sprites). */
  frames: Record<RegionName, Texture>;
  /** The out-of-focus object images. */
  blurred: Texture[];
  /** UV rectangle of a region: u0, v0, width, height in UV units. */
  uv(name: RegionName): { u: number; v: number; w: number; h: number };
  /** The inscribed ellipse of a paramecium variant, in UV units. */
  paramecium(variant: number): EllipseUV;
}

/** The atlas texture from its drawn image (atlas_image.ts). */
export function buildAtlas(image: TextureImage): Atlas {
  const R = REGIONS;
  const body = parameciumBody();
  const texture = toTexture(image, { minified: true });
  const frame = (x: number, y: number, w: number, h: number) => new Texture({ source: texture.source, frame: new Rectangle(x, y, w, h) });
  const frames = Object.fromEntries((Object.keys(R) as RegionName[]).map((k) => [k, frame(R[k].x, R[k].y, R[k].w, R[k].h)])) as Record<RegionName, Texture>;
  const blurred = Array.from({ length: BLURRED_OBJECTS }, (_, i) => frame(R.blurred.x + i * BLURRED_STEP, R.blurred.y, R.blurred.w, R.blurred.h));
  const S = ATLAS_SIZE;
  return {
    texture,
    frames,
    blurred,
    uv: (name) => ({ u: R[name].x / S, v: R[name].y / S, w: R[name].w / S, h: R[name].h / S }),
    paramecium: (variant) => {
      const r = variant % PARAMECIUM_VARIANTS === 0 ? R.paramecium0 : R.paramecium1;
      return { cu: (r.x + body.cx) / S, cv: (r.y + body.cy) / S, ru: body.a / S, rv: body.b / S };
    },
  };
}
