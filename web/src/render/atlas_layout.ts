// Where the atlas's images lie and what their texels mean: the layout the layers read, apart from
// the drawing (atlas_image.ts, textures*.ts, opl_images.ts), which a built site's default seed
// never runs on the page (its images are baked, texture_images.ts), so the drawing code loads
// only when it is needed.

export const ATLAS_SIZE = 1024;

/** Pixel rectangles of the atlas regions. */
export const REGIONS = {
  platelets: { x: 0, y: 0, w: 512, h: 512 },
  paramecium0: { x: 512, y: 0, w: 512, h: 224 },
  paramecium1: { x: 512, y: 232, w: 512, h: 224 },
  nucleus: { x: 512, y: 472, w: 176, h: 112 },
  vacuole: { x: 696, y: 472, w: 48, h: 48 },
  rosette: { x: 752, y: 472, w: 112, h: 112 },
  foodVacuole: { x: 872, y: 472, w: 48, h: 48 },
  cilium: { x: 928, y: 472, w: 16, h: 64 },
  white: { x: 952, y: 472, w: 16, h: 16 },
  arrow: { x: 512, y: 600, w: 64, h: 72 },
  chevron: { x: 584, y: 600, w: 64, h: 56 },
  danger: { x: 800, y: 600, w: 64, h: 72 },
  splat: { x: 0, y: 520, w: 64, h: 64 },
  lobe: { x: 72, y: 520, w: 64, h: 64 },
  granule: { x: 144, y: 520, w: 32, h: 32 },
  coccus: { x: 184, y: 520, w: 64, h: 64 },
  diplococcus: { x: 256, y: 520, w: 64, h: 64 },
  ring: { x: 328, y: 520, w: 128, h: 128 },
  puff: { x: 0, y: 656, w: 128, h: 128 },
  vesicle: { x: 400, y: 664, w: 96, h: 96 },
  membrane: { x: 136, y: 656, w: 256, h: 64 },
  blurred: { x: 0, y: 792, w: 128, h: 128 },
  bacillus: { x: 664, y: 600, w: 128, h: 48 },
} as const;
export type RegionName = keyof typeof REGIONS;
/** Horizontal step between the out-of-focus object images, from REGIONS.blurred. */
export const BLURRED_STEP = 136;
export const BLURRED_OBJECTS = 6;
export const PARAMECIUM_VARIANTS = 2;

/** Where the ring of the swallow cue's image lies, as a fraction of its half width. */
export const VESICLE_RING = 0.84;

/** Share of a coccus cell's half width covered by the single dot's radius. */
export const COCCUS_DOT_FRACTION = 0.8;

/** Pixels of the bacillus image's margin around the rod (transparent, for mipmaps and the outline). */
export const BACILLUS_MARGIN = 6;

/** Texel transmission per wave of OPL (opl_images.ts): 8-bit texels then resolve 0.0013 waves
 * near zero and reach 1.8 waves before they saturate. */
export const OPL_ENCODING = 3;

/** Layout of a body image: the inscribed ellipse's centre and semi-axes, pixels in its region. */
export interface BodyLayout {
  width: number;
  height: number;
  cx: number;
  cy: number;
  a: number;
  b: number;
}

export function bodyLayout(width: number, height: number, margin = 5): BodyLayout {
  return { width, height, cx: width / 2, cy: height / 2, a: width / 2 - margin, b: height / 2 - margin };
}

/** Layout of the paramecium body images in their regions. */
export function parameciumBody(): BodyLayout {
  return bodyLayout(REGIONS.paramecium0.w, REGIONS.paramecium0.h);
}
