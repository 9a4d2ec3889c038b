// The atlas image: every object image in one picture, so each layer is one draw call (atlas.ts
// makes the texture and its frames). Pure drawing on a 2D canvas, no PixiJS, so it can run in a
// worker on an OffscreenCanvas (texture_worker.ts). Regions are padded with transparent texels,
// so mipmaps do not bleed between them.
import { createRng } from './rng';
import { membraneProfile } from './membrane';
import { drawBacillusOpl, drawMembraneOpl, drawParameciumOpl, drawRedCellOpl, drawSplatOpl } from './opl_images';
import { ATLAS_SIZE, BACILLUS_MARGIN, BLURRED_STEP, REGIONS, VESICLE_RING, parameciumBody } from './atlas_layout';
import {
  canvas2d,
  drawBacillus,
  drawBlurredObjects,
  drawCocci,
  drawGranule,
  drawPlatelets,
  drawSoftDot,
  drawSplat,
  type Canvas2D,
  type Ctx2D,
} from './textures';
import { drawCilium, drawFoodVacuole, drawNucleus, drawParameciumBody, drawRosette, drawVacuole } from './textures_paramecium';
import { smooth } from './smooth';

const bell = (x: number, c: number, w: number): number => Math.exp(-(((x - c) / w) ** 2));

function drawMembrane(ctx: Ctx2D, ox: number, oy: number, w: number, h: number): void {
  const img = ctx.createImageData(w, h);
  for (let x = 0; x < w; x++) {
    const t = membraneProfile((x + 0.5) / w);
    for (let y = 0; y < h; y++) {
      const p = (y * w + x) * 4;
      img.data[p] = Math.round(t[0] * 255);
      img.data[p + 1] = Math.round(t[1] * 255);
      img.data[p + 2] = Math.round(t[2] * 255);
      img.data[p + 3] = 255;
    }
  }
  ctx.putImageData(img, ox, oy);
}

/** The ripple of an absorption's start: a thin soft ring (white; tinted by its particle). */
function drawRing(ctx: Ctx2D, ox: number, oy: number, size: number): void {
  const img = ctx.createImageData(size, size);
  const h = size / 2;
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - h, y + 0.5 - h) / h;
      const a = bell(r, 0.8, 0.07) + 0.25 * bell(r, 0.68, 0.1) * (1 - smooth(0.9, 1, r));
      const p = (y * size + x) * 4;
      img.data[p] = img.data[p + 1] = img.data[p + 2] = 255;
      img.data[p + 3] = Math.round(Math.min(1, a) * 255 * (1 - smooth(0.94, 1, r)));
    }
  ctx.putImageData(img, ox, oy);
}

/** The swallow cue (swallow_rules.ts): a refractile ring, a dark rim with a bright line just
 * inside it, as the edge of a vesicle shows in bright field. Drawn over the picture (not
 * multiplied), so its bright line can lighten the cytoplasm. In the OPL image (`rim` 0.45) the rim
 * is a thin ring of about 0.27 waves, a red cell's, and the line inside it one of none: dark
 * field's edge response would glare at the bright-field rim's 0.57 waves. */
function drawVesicle(ctx: Ctx2D, ox: number, oy: number, size: number, rim: number): void {
  const img = ctx.createImageData(size, size);
  const h = size / 2;
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - h, y + 0.5 - h) / h;
      const dark = bell(r, VESICLE_RING, 0.055),
        light = 0.8 * bell(r, VESICLE_RING - 0.14, 0.06);
      const a = Math.min(1, dark + light) * (1 - smooth(0.95, 1, r));
      const grey = (dark * rim + light) / Math.max(1e-6, dark + light);
      const p = (y * size + x) * 4;
      img.data[p] = img.data[p + 1] = img.data[p + 2] = Math.round(grey * 255);
      img.data[p + 3] = Math.round(a * 255);
    }
  ctx.putImageData(img, ox, oy);
}

/** The dissolving puff when something is consumed: a soft, cloudy, uneven blob (white). */
function drawPuff(ctx: Ctx2D, ox: number, oy: number, size: number, seed: number): void {
  const rng = createRng(seed ^ 0x9f2);
  const img = ctx.createImageData(size, size);
  const h = size / 2;
  const lumps = Array.from({ length: 9 }, () => [(rng() - 0.5) * 0.9, (rng() - 0.5) * 0.9, 0.2 + rng() * 0.25]);
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const u = (x + 0.5 - h) / h,
        v = (y + 0.5 - h) / h;
      const r = Math.hypot(u, v);
      let a = 0.55 * Math.exp(-(r * r) / (2 * 0.3 * 0.3));
      for (const [lx, ly, lr] of lumps) a += 0.3 * Math.exp(-((u - lx!) ** 2 + (v - ly!) ** 2) / (2 * lr! * lr!));
      a *= 1 - smooth(0.75, 1, r);
      const p = (y * size + x) * 4;
      img.data[p] = img.data[p + 1] = img.data[p + 2] = 255;
      img.data[p + 3] = Math.round(Math.min(1, a) * 255);
    }
  ctx.putImageData(img, ox, oy);
}

/** The green arrow over an absorbable rigid cell (or, in `danger` red, over a cell that can eat
 * the player: Agar.io's colour rule), pointing down, with a dark outline. */
function drawArrow(ctx: Ctx2D, ox: number, oy: number, w: number, h: number, danger = false): void {
  ctx.save();
  ctx.translate(ox + w / 2, oy);
  const path = new Path2D();
  path.moveTo(-9, 6);
  path.lineTo(9, 6);
  path.lineTo(9, h * 0.5);
  path.lineTo(20, h * 0.5);
  path.lineTo(0, h - 6);
  path.lineTo(-20, h * 0.5);
  path.lineTo(-9, h * 0.5);
  path.closePath();
  ctx.lineJoin = 'round';
  ctx.strokeStyle = danger ? 'rgba(48,6,6,0.9)' : 'rgba(8,40,16,0.9)';
  ctx.lineWidth = 5;
  ctx.stroke(path);
  const g = ctx.createLinearGradient(0, 6, 0, h - 6);
  g.addColorStop(0, danger ? '#ff8a7a' : '#7df08f');
  g.addColorStop(1, danger ? '#d91e1e' : '#1fae45');
  ctx.fillStyle = g;
  ctx.fill(path);
  ctx.restore();
}

/** The consumption marker: an amber chevron pointing down at an absorbed object. */
function drawChevron(ctx: Ctx2D, ox: number, oy: number, w: number, h: number): void {
  ctx.save();
  ctx.translate(ox + w / 2, oy);
  const path = new Path2D();
  path.moveTo(-22, 8);
  path.lineTo(0, h - 10);
  path.lineTo(22, 8);
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  ctx.strokeStyle = 'rgba(40,24,0,0.9)';
  ctx.lineWidth = 11;
  ctx.stroke(path);
  ctx.strokeStyle = '#ffc93c';
  ctx.lineWidth = 6;
  ctx.stroke(path);
  ctx.restore();
}

/** What the atlas's texels say: how much light passes (bright field), or the optical path length
 * (opl_images.ts: the other imaging modes), region for region in the same layout, so the layers'
 * meshes and particles draw either without a change. */
export type AtlasKind = 'transmission' | 'opl';

/** Draws every region of the atlas for `seed` on a new ATLAS_SIZE² canvas (an OffscreenCanvas in
 * a worker). Pure drawing, no PixiJS: texture_worker.ts runs it off the main thread. The OPL atlas
 * redraws the bodies (red cells, paramecia, the amoeba's membrane band) as optical path lengths;
 * the small things keep their bright-field images, whose absorbance stands for their OPL. */
export function drawAtlasImage(seed: number, kind: AtlasKind = 'transmission'): Canvas2D {
  const [c, ctx] = canvas2d(ATLAS_SIZE, ATLAS_SIZE);
  const R = REGIONS;
  const opl = kind === 'opl';
  const body = parameciumBody();
  if (opl) {
    drawRedCellOpl(ctx, R.platelets.x, R.platelets.y, seed, R.platelets.w / 2);
    drawParameciumOpl(ctx, R.paramecium0.x, R.paramecium0.y, body, seed ^ 0x9a1);
    drawParameciumOpl(ctx, R.paramecium1.x, R.paramecium1.y, body, seed ^ 0x3c7);
  } else {
    drawPlatelets(ctx, R.platelets.x, R.platelets.y, seed, R.platelets.w / 2);
    drawParameciumBody(ctx, R.paramecium0.x, R.paramecium0.y, body, seed ^ 0x9a1);
    drawParameciumBody(ctx, R.paramecium1.x, R.paramecium1.y, body, seed ^ 0x3c7);
  }
  drawNucleus(ctx, R.nucleus.x, R.nucleus.y, R.nucleus.w, R.nucleus.h, seed);
  drawVacuole(ctx, R.vacuole.x, R.vacuole.y, R.vacuole.w);
  drawRosette(ctx, R.rosette.x, R.rosette.y, R.rosette.w, seed);
  drawFoodVacuole(ctx, R.foodVacuole.x, R.foodVacuole.y, R.foodVacuole.w, seed);
  drawCilium(ctx, R.cilium.x, R.cilium.y, R.cilium.w, R.cilium.h);
  ctx.fillStyle = '#fff';
  ctx.fillRect(R.white.x, R.white.y, R.white.w, R.white.h);
  drawArrow(ctx, R.arrow.x, R.arrow.y, R.arrow.w, R.arrow.h);
  drawChevron(ctx, R.chevron.x, R.chevron.y, R.chevron.w, R.chevron.h);
  drawArrow(ctx, R.danger.x, R.danger.y, R.danger.w, R.danger.h, true);
  if (opl) drawSplatOpl(ctx, R.splat.x, R.splat.y, R.splat.w);
  else drawSplat(ctx, R.splat.x, R.splat.y, R.splat.w);
  drawSoftDot(ctx, R.lobe.x, R.lobe.y, R.lobe.w, 0.75);
  drawGranule(ctx, R.granule.x, R.granule.y, R.granule.w);
  drawCocci(ctx, R.coccus.x, R.coccus.y, R.diplococcus.x, R.diplococcus.y, R.coccus.w);
  if (opl) drawBacillusOpl(ctx, R.bacillus.x, R.bacillus.y, R.bacillus.w, R.bacillus.h, BACILLUS_MARGIN);
  else drawBacillus(ctx, R.bacillus.x, R.bacillus.y, R.bacillus.w, R.bacillus.h);
  drawRing(ctx, R.ring.x, R.ring.y, R.ring.w);
  drawPuff(ctx, R.puff.x, R.puff.y, R.puff.w, seed);
  drawVesicle(ctx, R.vesicle.x, R.vesicle.y, R.vesicle.w, opl ? 0.45 : 0.18);
  if (opl) drawMembraneOpl(ctx, R.membrane.x, R.membrane.y, R.membrane.w, R.membrane.h);
  else drawMembrane(ctx, R.membrane.x, R.membrane.y, R.membrane.w, R.membrane.h);
  drawBlurredObjects(ctx, R.blurred.x, R.blurred.y, BLURRED_STEP, seed, R.blurred.w);

  return c;
}
