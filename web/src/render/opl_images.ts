// The specimen's optical path length (OPL) as images, for the imaging modes other than bright
// field (docs/optics.md). OPL = thickness × (refractive index − the medium's), here in waves of
// green light (550 nm). The renderer draws the focal plane's very meshes and particles with these
// images in place of the bright-field ones (same atlas layout, atlas_image.ts), into a render
// texture, and one full-screen pass per mode turns the OPL into the picture (optics_pass.ts).
//
// Encoding: a texel holds the transmission exp(-OPL_ENCODING · opl). The focal plane is drawn
// with multiply blending, and a product of exponentials is the exponential of the sum, so
// overlapping objects add their OPLs exactly as light crossing both would; the pass reads
// opl = -ln(T) / OPL_ENCODING. Pure drawing on 2D canvases, no PixiJS; profiles tested in
// opl_images.test.ts.
import { OPL_ENCODING, type BodyLayout } from './atlas_layout';
import { BAND_INSIDE, BAND_OUTSIDE } from './membrane';
import { silhouette } from './paramecium';
import { createRng, range } from './rng';
import type { Ctx2D } from './textures';
import { smooth } from './smooth';

/** Peak OPLs, waves at 550 nm (tunable; docs/optics.md derives them). */
export interface OplDef {
  /** A red cell's thickest ring: 2.6 µm of haemoglobin solution, Δn ≈ 0.055 (0.26 waves). */
  redCell: number;
  /** The amoeba's thin lamella at its edge (the cytoplasm particles add the body's bulk). */
  amoebaEdge: number;
  /** The dense cortex just inside the membrane, over the lamella. */
  amoebaCortex: number;
  /** The paramecium's middle (scaled down with the cell, as the thesis scaled its size). */
  paramecium: number;
  /** Endoplasm granules of the paramecium, each. */
  parameciumGranule: number;
  /** A bacillus on its axis: a rod about 1 µm thick, cytoplasm n ≈ 1.39 against water's 1.333
   * (Δn ≈ 0.055), so 0.1 waves; across it the thickness of a cylinder, solid, not the
   * bright-field image's outline. */
  bacillus: number;
  /** The cytoplasm splat's grey (its tint and fade come from the particle, as in bright field):
   * below 1 each splat adds OPL of its own, the dense cytoplasm's bulk. */
  splatGrey: number;
}

export const DEFAULT_OPL: OplDef = {
  redCell: 0.26,
  amoebaEdge: 0.09,
  amoebaCortex: 0.06,
  paramecium: 0.45,
  parameciumGranule: 0.05,
  bacillus: 0.1,
  splatGrey: 0.7,
};

const bell = (x: number, c: number, w: number): number => Math.exp(-(((x - c) / w) ** 2));

/** The texel (transmission, 0 … 1) that encodes `opl` waves. */
export function oplTexel(opl: number): number {
  return Math.exp(-OPL_ENCODING * Math.max(0, opl));
}

/** A red cell's thickness at ρ = r / R (0 centre … 1 rim), as a share of its thickest: the
 * biconcave disc of Evans & Fung (1972), h = √(1−ρ²)(C0 + C2ρ² + C4ρ⁴) with C0 = 0.81,
 * C2 = 7.83, C4 = −4.39 µm (R = 3.91 µm): 0.81 µm in the middle, 2.6 µm at ρ ≈ 0.7. */
export function redCellThickness(rho: number): number {
  const r2 = Math.min(1, rho * rho);
  return (Math.sqrt(1 - r2) * (0.81 + 7.83 * r2 - 4.39 * r2 * r2)) / RED_CELL_PEAK;
}
const RED_CELL_PEAK = (() => {
  let m = 0;
  for (let i = 0; i <= 1000; i++) {
    const r2 = (i / 1000) ** 2;
    m = Math.max(m, Math.sqrt(1 - r2) * (0.81 + 7.83 * r2 - 4.39 * r2 * r2));
  }
  return m;
})();

/** The amoeba's OPL across its membrane band (u = 0 outside … 1 inside, as membrane.ts's
 * profile): nothing outside, the lamella rising over the outline to its thickness, the cortex a
 * little denser just inside; the band's inner end is the fill's OPL under the cytoplasm. */
export function membraneOpl(u: number, def: OplDef = DEFAULT_OPL): number {
  const d = BAND_OUTSIDE - u * (BAND_OUTSIDE + BAND_INSIDE); // link radii, positive outside
  return def.amoebaEdge * smooth(0.12, -0.45, d) + def.amoebaCortex * bell(d, -0.3, 0.2);
}

/** Writes `opl` (waves) as an opaque texel. */
function put(data: Uint8ClampedArray, p: number, opl: number, alpha = 1): void {
  const t = Math.round(oplTexel(opl) * 255);
  data[p] = data[p + 1] = data[p + 2] = t;
  data[p + 3] = Math.round(alpha * 255);
}

/** Four red cells (the thesis's "platelets") in 2 × 2 cells of `cell` px at (ox, oy), as the
 * bright-field variants (textures.ts drawPlatelets): each the inscribed disc, biconcave, with a
 * slightly different, off-centre dimple. */
export function drawRedCellOpl(ctx: Ctx2D, ox0: number, oy0: number, seed: number, cell = 256, def: OplDef = DEFAULT_OPL): void {
  const rng = createRng(seed ^ 0x0b1c);
  const img = ctx.createImageData(cell * 2, cell * 2);
  for (let v = 0; v < 4; v++) {
    const ox = (v % 2) * cell,
      oy = Math.floor(v / 2) * cell;
    const dx = range(rng, -0.05, 0.05),
      dy = range(rng, -0.05, 0.05);
    const peak = def.redCell * range(rng, 0.9, 1.1);
    for (let y = 0; y < cell; y++) {
      for (let x = 0; x < cell; x++) {
        const u = (x + 0.5) / (cell / 2) - 1,
          w = (y + 0.5) / (cell / 2) - 1;
        const r = Math.hypot(u, w);
        if (r > 1) continue;
        // The dimple follows the kernel a little off the middle; the rim stays on the outline.
        const rho = Math.min(1, Math.hypot(u - dx * (1 - r), w - dy * (1 - r)));
        put(img.data, ((oy + y) * cell * 2 + ox + x) * 4, peak * redCellThickness(rho * 0.985) * smooth(1, 0.97, r));
      }
    }
  }
  ctx.putImageData(img, ox0, oy0);
}

/** A paramecium body on its region's ellipse (the bright-field body's layout and outline,
 * textures_paramecium.ts): an ellipsoid dome, the oral groove a furrow, endoplasm granules. */
export function drawParameciumOpl(ctx: Ctx2D, ox: number, oy: number, L: BodyLayout, seed: number, def: OplDef = DEFAULT_OPL): void {
  const rng = createRng(seed ^ 0x0b2d);
  const { width: W, height: H, cx, cy, a: A, b: B } = L;
  const opl = new Float32Array(W * H);
  const cover = new Float32Array(W * H);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const ex = (x + 0.5 - cx) / A,
        ey = -(y + 0.5 - cy) / B;
      const rho = Math.hypot(ex, ey);
      const sil = silhouette(Math.atan2(ey, ex));
      const q = rho / sil;
      if (q > 1.02) continue;
      const i = y * W + x;
      cover[i] = smooth(1.02, 0.99, q);
      opl[i] = def.paramecium * Math.sqrt(Math.max(0, 1 - Math.min(1, q) ** 2));
    }
  }
  // Endoplasm granules and food particles: small dense spots inside the clear ectoplasm.
  for (let k = 0; k < 420; k++) {
    const t = rng() * Math.PI * 2,
      q = Math.sqrt(rng()) * 0.78;
    const gx = cx + Math.cos(t) * q * A * silhouette(t),
      gy = cy - Math.sin(t) * q * B * silhouette(t);
    const r = range(rng, 1.2, 2.6),
      g = def.parameciumGranule * range(rng, 0.5, 1.2);
    for (let y = Math.floor(gy - 2 * r); y <= gy + 2 * r; y++)
      for (let x = Math.floor(gx - 2 * r); x <= gx + 2 * r; x++) {
        if (x < 0 || y < 0 || x >= W || y >= H) continue;
        opl[y * W + x]! += g * Math.exp(-((x + 0.5 - gx) ** 2 + (y + 0.5 - gy) ** 2) / (r * r));
      }
  }
  const img = ctx.createImageData(W, H);
  for (let i = 0; i < W * H; i++) if (cover[i]! > 0) put(img.data, i * 4, opl[i]!, cover[i]);
  ctx.putImageData(img, ox, oy);
}

/** A cytoplasm splat (textures.ts drawSplat's Gaussian) in `def.splatGrey`, so it adds OPL. */
export function drawSplatOpl(ctx: Ctx2D, ox: number, oy: number, size = 64, def: OplDef = DEFAULT_OPL): void {
  const img = ctx.createImageData(size, size);
  const h = size / 2,
    g = Math.round(def.splatGrey * 255);
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - h, y + 0.5 - h) / h;
      const p = (y * size + x) * 4;
      img.data[p] = img.data[p + 1] = img.data[p + 2] = g;
      img.data[p + 3] = Math.round(Math.exp(-(r * r) / (2 * 0.36 * 0.36)) * (1 - smooth(0.8, 1, r)) * 255);
    }
  ctx.putImageData(img, ox, oy);
}

/** A rod's thickness at distance `d` from its axis segment, as a share of its radius's: a
 * cylinder with hemispherical caps, √(1 − (d/r)²), softened over the outermost 3 %. */
export function rodThickness(d: number, r: number): number {
  const q = Math.min(1, d / r);
  return Math.sqrt(1 - q * q) * smooth(1, 0.97, q);
}

/** A bacterium (bacillus) as OPL, in the region of textures.ts drawBacillus (the rod fills `w` × `h`
 * but for `margin` px on every side): the solid rod whose thickness rodThickness gives. */
export function drawBacillusOpl(ctx: Ctx2D, ox: number, oy: number, w: number, h: number, margin: number, def: OplDef = DEFAULT_OPL): void {
  const img = ctx.createImageData(w, h);
  const r = h / 2 - margin,
    x0 = margin + r,
    x1 = w - margin - r;
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const cx = Math.min(x1, Math.max(x0, x + 0.5));
      const t = rodThickness(Math.hypot(x + 0.5 - cx, y + 0.5 - h / 2), r);
      if (t > 0) put(img.data, (y * w + x) * 4, def.bacillus * t);
    }
  ctx.putImageData(img, ox, oy);
}

/** The amoeba's membrane band (membraneOpl across, constant along). */
export function drawMembraneOpl(ctx: Ctx2D, ox: number, oy: number, w: number, h: number, def: OplDef = DEFAULT_OPL): void {
  const img = ctx.createImageData(w, h);
  for (let x = 0; x < w; x++) {
    const o = membraneOpl((x + 0.5) / w, def);
    for (let y = 0; y < h; y++) put(img.data, (y * w + x) * 4, o);
  }
  ctx.putImageData(img, ox, oy);
}
