// The paramecium's images, drawn on 2D canvases from a seed, as transmissions for `multiply`
// (1 = lets all light through). A wet mount shows it as a clear, faintly blue-grey slipper: a
// darker refractive rim with a bright line inside it, a clear ectoplasm striated by trichocysts,
// rows of cilia bases on the pellicle, a granular endoplasm with food vacuoles, and the oral groove
// running from the anterior end on one side back to the cytostome. The macronucleus, the two
// contractile vacuoles with their canals and the circulating food vacuoles are separate images
// (quads in the mesh), because they move or pulse.
import type { BodyLayout } from './atlas_layout';
import { GROOVE_ANGLE, silhouette } from './paramecium';
import { createRng, gauss, range, type Rng } from './rng';
import type { Ctx2D } from './textures';
import { smooth } from './smooth';

type Rgb = readonly [number, number, number];

const bell = (x: number, centre: number, width: number): number => Math.exp(-(((x - centre) / width) ** 2));
const mix = (a: number, b: number, t: number): number => a + (b - a) * t;

/** Smooth value noise on a small lattice, for mottling inside a region (not tileable). */
function valueNoise(w: number, h: number, cell: number, rng: Rng): (x: number, y: number) => number {
  const gw = Math.ceil(w / cell) + 2,
    gh = Math.ceil(h / cell) + 2;
  const grid = Float32Array.from({ length: gw * gh }, () => rng() * 2 - 1);
  return (x, y) => {
    const gx = x / cell,
      gy = y / cell,
      x0 = Math.floor(gx),
      y0 = Math.floor(gy);
    const tx = smooth(0, 1, gx - x0),
      ty = smooth(0, 1, gy - y0);
    const a = grid[y0 * gw + x0]!,
      b = grid[y0 * gw + x0 + 1]!,
      c = grid[(y0 + 1) * gw + x0]!,
      d = grid[(y0 + 1) * gw + x0 + 1]!;
    return mix(mix(a, b, tx), mix(c, d, tx), ty);
  };
}

const BEZIER_SAMPLES = 24;

/** Points of the quadratic Bézier a-b-c at t = i / BEZIER_SAMPLES (sampled once per image, not
 * per pixel), for bezierDistance. */
function bezierSamples(a: readonly number[], b: readonly number[], c: readonly number[]): Float64Array {
  const out = new Float64Array(2 * (BEZIER_SAMPLES + 1));
  for (let i = 0; i <= BEZIER_SAMPLES; i++) {
    const t = i / BEZIER_SAMPLES,
      u = 1 - t;
    out[2 * i] = u * u * a[0]! + 2 * u * t * b[0]! + t * t * c[0]!;
    out[2 * i + 1] = u * u * a[1]! + 2 * u * t * b[1]! + t * t * c[1]!;
  }
  return out;
}

/** Distance from p to the sampled curve (bezierSamples), and the curve parameter there; written
 * to `out` (no allocation per pixel). */
function bezierDistance(px: number, py: number, samples: Float64Array, out: Float64Array): void {
  let best = Infinity,
    bestT = 0;
  for (let i = 0; i <= BEZIER_SAMPLES; i++) {
    const d = (samples[2 * i]! - px) ** 2 + (samples[2 * i + 1]! - py) ** 2;
    if (d < best) {
      best = d;
      bestT = i / BEZIER_SAMPLES;
    }
  }
  out[0] = Math.sqrt(best);
  out[1] = bestT;
}

/**
 * One paramecium body on `ctx` at (ox, oy) in a width × height region (the long axis across).
 * `variant` changes the seeded inclusions, not the anatomy.
 */
export function drawParameciumBody(ctx: Ctx2D, ox: number, oy: number, L: BodyLayout, seed: number): void {
  const rng = createRng(seed);
  const { width: W, height: H, cx, cy, a: A, b: B } = L;
  const img = ctx.createImageData(W, H);
  const fine = valueNoise(W, H, 5, rng),
    coarse = valueNoise(W, H, 22, rng);
  const endo: Rgb = [0.9, 0.918, 0.94];
  const ecto: Rgb = [0.952, 0.965, 0.978];
  const rim: Rgb = [0.46, 0.5, 0.56];
  const groove: Rgb = [0.76, 0.8, 0.85];
  // The oral groove in normalised ellipse coordinates (x toward the anterior end, y toward the
  // oral side): from the outline beside the anterior end obliquely back to the cytostome.
  const gStart = [Math.cos(GROOVE_ANGLE) * 0.93, Math.sin(GROOVE_ANGLE) * 0.9];
  const gBend = [0.36, 0.5];
  const gEnd = [0.04, 0.2];
  const perimeter = Math.PI * (3 * (A + B) - Math.sqrt((3 * A + B) * (A + 3 * B)));
  const grooveCurve = bezierSamples([gStart[0]! * A, gStart[1]! * B], [gBend[0]! * A, gBend[1]! * B], [gEnd[0]! * A, gEnd[1]! * B]);
  const nearest = new Float64Array(2);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const ex = (x + 0.5 - cx) / A,
        ey = -(y + 0.5 - cy) / B; // ey toward the oral side (image top)
      const rho = Math.hypot(ex, ey);
      const t = Math.atan2(ey, ex);
      const sil = silhouette(t);
      // Distance inside the outline in pixels, to first order (the gradient of rho).
      const g = Math.hypot(ex / A, ey / B) / Math.max(rho, 1e-4);
      const d = (sil - rho) / Math.max(g, 1e-6);
      const p = (y * W + x) * 4;
      if (d < -1.5) continue;
      const cover = smooth(-1.2, 1.0, d);
      // Zones: clear ectoplasm under the pellicle, granular endoplasm inside.
      const inner = smooth(9, 20, d);
      const rgb = [mix(ecto[0], endo[0], inner), mix(ecto[1], endo[1], inner), mix(ecto[2], endo[2], inner)];
      let dark = 0; // extra absorbance, all channels
      // Endoplasm mottling and fine granular texture.
      dark += inner * (0.022 * coarse(x, y) + 0.02 * fine(x, y));
      // Pellicle: longitudinal kinety rows (faint lines along the body, slightly spiralled).
      const m = ey / Math.sqrt(Math.max(0.02, 1 - Math.min(1, ex * ex))) + 0.12 * ex;
      const rows = Math.cos(Math.asin(Math.max(-1, Math.min(1, m))) * 34);
      dark += 0.018 * smooth(3, 8, d) * Math.pow(0.5 + 0.5 * rows, 12);
      // Trichocysts: a palisade of short radial lines in the ectoplasm.
      const palisade = Math.pow(0.5 + 0.5 * Math.cos(((t / (Math.PI * 2)) * perimeter * (Math.PI * 2)) / 3.2), 6);
      dark += 0.05 * palisade * bell(d, 9, 3.2);
      // Oral groove: a shallow shaded funnel, its ridge darker.
      bezierDistance(ex * A, ey * B, grooveCurve, nearest);
      const gd = nearest[0]!,
        gt = nearest[1]!;
      const gw = mix(19, 6, gt);
      const gIn = bell(gd, 0, gw) * smooth(0, 6, d);
      for (let c = 0; c < 3; c++) rgb[c] = mix(rgb[c]!, groove[c]!, 0.85 * gIn);
      // Its ridge: a dark line along one edge, a light one along the other (relief).
      const side = (ex * A - gBend[0]! * A) * (gEnd[1]! - gStart[1]!) * B - (ey * B - gBend[1]! * B) * (gEnd[0]! - gStart[0]!) * A;
      const edge = bell(gd, gw * 1.05, 1.8) * smooth(0, 6, d);
      if (side > 0) dark += 0.24 * edge;
      else dark -= 0.06 * edge;
      // Rim: a dark refractive band at the outline, a bright line just inside it.
      const rimT = 0.92 * bell(d, 2.0, 1.7);
      const bright = 0.7 * bell(d, 5.2, 1.2);
      for (let c = 0; c < 3; c++) {
        let v = rgb[c]! - dark;
        v = mix(v, 1, bright);
        v = mix(v, rim[c]!, rimT);
        img.data[p + c] = Math.round(Math.max(0, Math.min(1, v)) * 255);
      }
      img.data[p + 3] = Math.round(cover * 255);
    }
  }
  ctx.putImageData(img, ox, oy);

  // Inclusions, painted only where the body is (source-atop keeps its alpha).
  ctx.save();
  ctx.translate(ox, oy);
  ctx.beginPath();
  ctx.rect(0, 0, W, H);
  ctx.clip();
  ctx.globalCompositeOperation = 'source-atop';
  const inside = (ex: number, ey: number, margin: number): boolean => Math.hypot(ex, ey) < silhouette(Math.atan2(ey, ex)) - margin;
  const px = (ex: number): number => cx + ex * A;
  const py = (ey: number): number => cy - ey * B;

  // The cytopharynx: a curved tube from the cytostome into the body, a food vacuole forming at its end.
  ctx.lineCap = 'round';
  ctx.strokeStyle = 'rgba(70,80,92,0.36)';
  ctx.lineWidth = 7;
  ctx.beginPath();
  ctx.moveTo(px(gEnd[0]!), py(gEnd[1]!));
  ctx.quadraticCurveTo(px(-0.05), py(0.12), px(-0.14), py(-0.02));
  ctx.stroke();
  ctx.strokeStyle = 'rgba(248,250,252,0.45)';
  ctx.lineWidth = 2.5;
  ctx.stroke();

  // Food vacuoles: round, a thin dark rim, a faintly amber interior with dark remains of bacteria.
  const vacuoles: [number, number, number][] = [];
  for (let k = 0, tries = 0; k < 9 && tries < 400; tries++) {
    const ex = range(rng, -0.82, 0.7),
      ey = range(rng, -0.6, 0.6);
    const r = range(rng, 5.5, 13) * (rng() < 0.2 ? 1.35 : 1);
    if (!inside(ex, ey, 0.2 + r / B)) continue;
    if (Math.hypot((ex - 0.02) / 0.34, (ey + 0.04) / 0.5) < 1) continue; // the macronucleus sits here
    if (vacuoles.some(([x, y, q]) => Math.hypot((x - ex) * A, (y - ey) * B) < q + r + 3)) continue;
    vacuoles.push([ex, ey, r]);
    k++;
  }
  for (const [ex, ey, r] of vacuoles) {
    const x = px(ex),
      y = py(ey);
    const fill = ctx.createRadialGradient(x - r * 0.25, y - r * 0.25, 0, x, y, r);
    fill.addColorStop(0, 'rgba(240,236,222,0.75)');
    fill.addColorStop(0.75, 'rgba(222,214,196,0.7)');
    fill.addColorStop(1, 'rgba(205,198,182,0.7)');
    ctx.fillStyle = fill;
    ctx.beginPath();
    ctx.arc(x, y, r, 0, Math.PI * 2);
    ctx.fill();
    ctx.strokeStyle = 'rgba(70,72,78,0.5)';
    ctx.lineWidth = 1.3;
    ctx.stroke();
    const specks = Math.floor(range(rng, 1, 6));
    for (let s = 0; s < specks; s++) {
      const a = rng() * Math.PI * 2,
        q = Math.sqrt(rng()) * r * 0.6;
      ctx.fillStyle = `rgba(60,56,50,${range(rng, 0.35, 0.6)})`;
      ctx.beginPath();
      ctx.arc(x + Math.cos(a) * q, y + Math.sin(a) * q, range(rng, 0.9, 2), 0, Math.PI * 2);
      ctx.fill();
    }
  }

  // Granules: many small dark dots in the endoplasm, denser toward the posterior; a few
  // refractile ones (dark ring, bright core).
  for (let k = 0; k < 900; k++) {
    const ex = range(rng, -0.95, 0.9),
      ey = range(rng, -0.85, 0.85);
    if (!inside(ex, ey, 0.12)) continue;
    if (rng() < 0.35 * smooth(-0.5, 0.8, ex)) continue; // thinner toward the anterior end
    const x = px(ex) + gauss(rng) * 0.5,
      y = py(ey) + gauss(rng) * 0.5;
    const r = 0.7 + rng() ** 2.5 * 2.1;
    if (rng() < 0.1) {
      ctx.fillStyle = 'rgba(60,66,74,0.45)';
      ctx.beginPath();
      ctx.arc(x, y, r + 0.9, 0, Math.PI * 2);
      ctx.fill();
      ctx.fillStyle = 'rgba(250,251,252,0.7)';
      ctx.beginPath();
      ctx.arc(x - 0.3, y - 0.3, r * 0.55, 0, Math.PI * 2);
      ctx.fill();
    } else {
      ctx.fillStyle = `rgba(64,70,78,${range(rng, 0.18, 0.45)})`;
      ctx.beginPath();
      ctx.arc(x, y, r, 0, Math.PI * 2);
      ctx.fill();
    }
  }
  ctx.restore();
}

/** The macronucleus (with the micronucleus in its notch): a large bean of finely granular
 * chromatin, a warmer grey than the body, soft-edged. */
export function drawNucleus(ctx: Ctx2D, ox: number, oy: number, w: number, h: number, seed: number): void {
  const rng = createRng(seed ^ 0x2c1);
  const img = ctx.createImageData(w, h);
  const grain = valueNoise(w, h, 3, rng),
    blot = valueNoise(w, h, 12, rng);
  const a = w / 2 - 4,
    b = h / 2 - 4;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const ex = (x + 0.5 - w / 2) / a,
        ey = (y + 0.5 - h / 2) / b;
      // A bean: an ellipse with a notch on one long side.
      const notch = 0.22 * bell(ex, 0.05, 0.35) * smooth(0.2, 1, -ey);
      const r = Math.hypot(ex, ey * (1 + 0.08 * ex)) + notch;
      const d = (1 - r) * Math.min(a, b);
      if (d < -1.5) continue;
      const p = (y * w + x) * 4;
      const cover = smooth(-1, 4, d);
      const n = 0.045 * grain(x, y) + 0.03 * blot(x, y);
      const rimT = 0.35 * bell(d, 2.5, 2);
      const base: Rgb = [0.85, 0.84, 0.82];
      for (let c = 0; c < 3; c++) {
        const v = mix(base[c]! - n, [0.66, 0.66, 0.66][c]!, rimT);
        img.data[p + c] = Math.round(Math.max(0, Math.min(1, v)) * 255);
      }
      img.data[p + 3] = Math.round(cover * 230);
    }
  }
  ctx.putImageData(img, ox, oy);
  // Micronucleus: small and dense, in the notch.
  const mx = ox + w / 2 + a * 0.08,
    my = oy + h / 2 - b * 0.72;
  const g = ctx.createRadialGradient(mx, my, 0, mx, my, 8);
  g.addColorStop(0, 'rgba(120,116,112,0.95)');
  g.addColorStop(0.7, 'rgba(135,130,126,0.85)');
  g.addColorStop(1, 'rgba(150,146,140,0)');
  ctx.fillStyle = g;
  ctx.beginPath();
  ctx.arc(mx, my, 8, 0, Math.PI * 2);
  ctx.fill();
}

/** The contractile vacuole itself: a clear vesicle with a crisp dark rim (scaled as it fills). */
export function drawVacuole(ctx: Ctx2D, ox: number, oy: number, size: number): void {
  const h = size / 2,
    r = h - 4;
  const g = ctx.createRadialGradient(ox + h, oy + h, 0, ox + h, oy + h, h);
  const k = r / h;
  g.addColorStop(0, 'rgba(246,249,252,0.35)');
  g.addColorStop(k * 0.8, 'rgba(240,245,250,0.4)');
  g.addColorStop(k * 0.93, 'rgba(92,102,116,0.85)');
  g.addColorStop(k, 'rgba(70,80,94,0.9)');
  g.addColorStop(Math.min(1, k + 0.08), 'rgba(160,170,180,0.35)');
  g.addColorStop(1, 'rgba(160,170,180,0)');
  ctx.fillStyle = g;
  ctx.fillRect(ox, oy, size, size);
}

/** The canal rosette around a contractile vacuole: radiating spindle-shaped collecting canals. */
export function drawRosette(ctx: Ctx2D, ox: number, oy: number, size: number, seed: number): void {
  const rng = createRng(seed ^ 0x51e);
  const h = size / 2;
  const canals = 8 + Math.floor(rng() * 4);
  ctx.save();
  ctx.translate(ox + h, oy + h);
  ctx.lineCap = 'round';
  for (let k = 0; k < canals; k++) {
    const a = (k / canals) * Math.PI * 2 + gauss(rng) * 0.12;
    const len = h * range(rng, 0.72, 0.95);
    const bendA = gauss(rng) * 0.3;
    // A spindle: a faint wall and a clear lumen along a gently bent path.
    for (const [w, col] of [
      [3.8, 'rgba(92,104,118,0.5)'],
      [1.8, 'rgba(244,248,252,0.6)'],
    ] as const) {
      ctx.strokeStyle = col;
      ctx.lineWidth = w;
      ctx.beginPath();
      ctx.moveTo(Math.cos(a) * h * 0.16, Math.sin(a) * h * 0.16);
      const mx = Math.cos(a + bendA) * len * 0.55,
        my = Math.sin(a + bendA) * len * 0.55;
      ctx.quadraticCurveTo(mx, my, Math.cos(a + bendA * 1.6) * len, Math.sin(a + bendA * 1.6) * len);
      ctx.stroke();
    }
  }
  ctx.restore();
}

/** A circulating food vacuole (cyclosis): like the static ones, drawn on its own. */
export function drawFoodVacuole(ctx: Ctx2D, ox: number, oy: number, size: number, seed: number): void {
  const rng = createRng(seed ^ 0xf00d);
  const h = size / 2,
    r = h - 3;
  const x = ox + h,
    y = oy + h;
  const fill = ctx.createRadialGradient(x - r * 0.3, y - r * 0.3, 0, x, y, r);
  fill.addColorStop(0, 'rgba(236,230,214,0.55)');
  fill.addColorStop(1, 'rgba(206,196,176,0.6)');
  ctx.fillStyle = fill;
  ctx.beginPath();
  ctx.arc(x, y, r, 0, Math.PI * 2);
  ctx.fill();
  ctx.strokeStyle = 'rgba(70,72,78,0.6)';
  ctx.lineWidth = 1.6;
  ctx.stroke();
  for (let s = 0; s < 5; s++) {
    const a = rng() * Math.PI * 2,
      q = Math.sqrt(rng()) * r * 0.6;
    ctx.fillStyle = `rgba(58,54,48,${range(rng, 0.4, 0.7)})`;
    ctx.beginPath();
    ctx.arc(x + Math.cos(a) * q, y + Math.sin(a) * q, range(rng, 1.2, 2.6), 0, Math.PI * 2);
    ctx.fill();
  }
}

/** One cilium: a soft dark line, base at the bottom of the region, fading toward the tip. */
export function drawCilium(ctx: Ctx2D, ox: number, oy: number, w: number, h: number): void {
  const img = ctx.createImageData(w, h);
  for (let y = 0; y < h; y++) {
    const along = 1 - (y + 0.5) / h; // 0 at the base (bottom), 1 at the tip (top)
    const fade = (1 - smooth(0.55, 1, along)) * smooth(0, 0.08, along + 0.04);
    for (let x = 0; x < w; x++) {
      const across = Math.abs(x + 0.5 - w / 2) / (w / 2);
      const a = fade * bell(across, 0, 0.42);
      const p = (y * w + x) * 4;
      img.data[p] = 72;
      img.data[p + 1] = 78;
      img.data[p + 2] = 86;
      img.data[p + 3] = Math.round(a * 255);
    }
  }
  ctx.putImageData(img, ox, oy);
}
