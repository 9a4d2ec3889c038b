// Every image the renderer uses, drawn procedurally on 2D canvases from a seed (nothing is
// fetched). Colours meant for `multiply` blending are transmissions: 1 = lets all light through,
// so a texel darkens what lies under it the way a stained or refractive object absorbs light.
// The images of objects share one atlas (atlas_image.ts) so whole layers batch into one draw call;
// the slide's repeating tiles stay separate textures (they need repeat addressing). No PixiJS
// here: the drawing runs in a worker on OffscreenCanvas when it can (texture_images.ts), and
// texture_source.ts makes the textures.
import { BACILLUS_MARGIN, BLURRED_OBJECTS, COCCUS_DOT_FRACTION } from './atlas_layout';
import { createRng, gauss, range, type Rng } from './rng';
import { smooth } from './smooth';

type Rgb = readonly [number, number, number];

/** A canvas on the page, or an OffscreenCanvas in a worker. */
export type Canvas2D = HTMLCanvasElement | OffscreenCanvas;
export type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

export function canvas2d(w: number, h: number): [Canvas2D, Ctx2D] {
  const c: Canvas2D = typeof document !== 'undefined' ? document.createElement('canvas') : new OffscreenCanvas(w, h);
  c.width = w;
  c.height = h;
  // eslint-disable-next-line @typescript-eslint/no-unnecessary-type-assertion -- on the union tsc sees RenderingContext
  const ctx = c.getContext('2d') as Ctx2D | null;
  if (!ctx) throw new Error('2D canvas is unavailable, textures cannot be drawn');
  return [c, ctx];
}

const mix = (a: number, b: number, t: number): number => a + (b - a) * t;
const bell = (x: number, centre: number, width: number): number => Math.exp(-(((x - centre) / width) ** 2));

/** Tileable value noise in about [-1, 1]: octaves of random lattices that wrap at `size`. */
function tileNoise(size: number, lattices: readonly number[], rng: Rng): Float32Array {
  const out = new Float32Array(size * size);
  let total = 0;
  for (const [o, n] of lattices.entries()) {
    const amp = 1 / (o + 1);
    total += amp;
    const grid = Float32Array.from({ length: n * n }, () => rng() * 2 - 1);
    const cell = size / n;
    for (let y = 0; y < size; y++) {
      const gy = y / cell,
        y0 = Math.floor(gy),
        ty = smooth(0, 1, gy - y0);
      for (let x = 0; x < size; x++) {
        const gx = x / cell,
          x0 = Math.floor(gx),
          tx = smooth(0, 1, gx - x0);
        const a = grid[(y0 % n) * n + (x0 % n)]!,
          b = grid[(y0 % n) * n + ((x0 + 1) % n)]!;
        const c = grid[((y0 + 1) % n) * n + (x0 % n)]!,
          d = grid[((y0 + 1) % n) * n + ((x0 + 1) % n)]!;
        out[y * size + x]! += amp * mix(mix(a, b, tx), mix(c, d, tx), ty);
      }
    }
  }
  for (let i = 0; i < out.length; i++) out[i]! /= total;
  return out;
}

/** Draws `fn` at (x, y) and at its wrapped copies so a repeating tile shows no seams. */
function wrapped(size: number, x: number, y: number, r: number, fn: (x: number, y: number) => void): void {
  for (const dx of [-size, 0, size])
    for (const dy of [-size, 0, size]) if (x + dx > -r && x + dx < size + r && y + dy > -r && y + dy < size + r) fn(x + dx, y + dy);
}

/** The slide itself: faint mottling of the mounting medium, dust specks and a few fibres. */
export function slideTile(seed: number, size = 512): Canvas2D {
  const rng = createRng(seed ^ 0x51d3);
  const [c, ctx] = canvas2d(size, size);
  const noise = tileNoise(size, [8, 16, 32, 64], rng);
  const img = ctx.createImageData(size, size);
  for (let i = 0; i < noise.length; i++) {
    const n = noise[i]!;
    const p = i * 4;
    // Lighter patches as white, darker ones as a brownish grey, both barely visible.
    if (n > 0) img.data.set([255, 253, 246, Math.round(n * 16)], p);
    else img.data.set([96, 86, 70, Math.round(-n * 20)], p);
  }
  ctx.putImageData(img, 0, 0);
  // Dust: small soft dark specks of varied size; a few are slightly out of focus (ringed).
  for (let k = 0; k < 90; k++) {
    const x = rng() * size,
      y = rng() * size;
    const r = 0.6 + rng() ** 3 * 3.2;
    const a = range(rng, 0.08, 0.32);
    wrapped(size, x, y, r * 2, (px, py) => {
      const g = ctx.createRadialGradient(px, py, 0, px, py, r * 1.6);
      g.addColorStop(0, `rgba(60,52,44,${a})`);
      g.addColorStop(0.55, `rgba(60,52,44,${a * 0.6})`);
      g.addColorStop(1, 'rgba(60,52,44,0)');
      ctx.fillStyle = g;
      ctx.beginPath();
      ctx.arc(px, py, r * 1.6, 0, Math.PI * 2);
      ctx.fill();
    });
  }
  for (let k = 0; k < 10; k++) {
    const x = rng() * size,
      y = rng() * size,
      r = range(rng, 4, 11);
    wrapped(size, x, y, r, (px, py) => {
      const g = ctx.createRadialGradient(px, py, 0, px, py, r);
      g.addColorStop(0, 'rgba(255,255,250,0.10)');
      g.addColorStop(0.6, 'rgba(70,62,52,0.07)');
      g.addColorStop(0.8, 'rgba(70,62,52,0.09)');
      g.addColorStop(1, 'rgba(70,62,52,0)');
      ctx.fillStyle = g;
      ctx.beginPath();
      ctx.arc(px, py, r, 0, Math.PI * 2);
      ctx.fill();
    });
  }
  ctx.lineCap = 'round';
  for (let k = 0; k < 4; k++) {
    let x = rng() * size,
      y = rng() * size,
      a = rng() * Math.PI * 2;
    ctx.strokeStyle = `rgba(70,62,52,${range(rng, 0.05, 0.1)})`;
    ctx.lineWidth = range(rng, 0.6, 1.4);
    ctx.beginPath();
    ctx.moveTo(x, y);
    for (let s = 0; s < 12; s++) {
      a += gauss(rng) * 0.35;
      x += Math.cos(a) * 4;
      y += Math.sin(a) * 4;
      ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
  return c;
}

/** Broad, very low-contrast unevenness of illumination and medium thickness (tiles too). */
export function illuminationTile(seed: number, size = 256): Canvas2D {
  const rng = createRng(seed ^ 0x77a1);
  const [c, ctx] = canvas2d(size, size);
  const noise = tileNoise(size, [2, 4, 8], rng);
  const img = ctx.createImageData(size, size);
  for (let i = 0; i < noise.length; i++) {
    const n = noise[i]!;
    if (n > 0) img.data.set([255, 254, 248, Math.round(n * 30)], i * 4);
    else img.data.set([120, 110, 92, Math.round(-n * 34)], i * 4);
  }
  ctx.putImageData(img, 0, 0);
  return c;
}

/** Film grain: per-pixel random light and dark specks around mid alpha, shifted every frame. */
export function grainTile(seed: number, size = 256): Canvas2D {
  const rng = createRng(seed ^ 0x6a11);
  const [c, ctx] = canvas2d(size, size);
  const img = ctx.createImageData(size, size);
  for (let i = 0; i < size * size; i++) {
    const n = gauss(rng);
    const light = n > 0;
    img.data.set(light ? [255, 252, 244] : [40, 36, 30], i * 4);
    img.data[i * 4 + 3] = Math.min(255, Math.round(Math.abs(n) * 22));
  }
  ctx.putImageData(img, 0, 0);
  return c;
}

/** Four variants of a red blood cell (the thesis's "platelet"), 2 x 2 cells of `cell` px at
 * (ox, oy), each an inscribed disc: translucent amber-grey body, darker refractive rim, lighter
 * biconcave centre (stronger than the others: it follows the mobile kernel, the fan's centre). */
export function drawPlatelets(ctx: Ctx2D, ox0: number, oy0: number, seed: number, cell = 256): void {
  const rng = createRng(seed ^ 0x9a7e);
  const img = ctx.createImageData(cell * 2, cell * 2);
  const grain = tileNoise(cell, [16, 32], rng);
  const body: Rgb = [0.915, 0.88, 0.83];
  const pale: Rgb = [0.985, 0.975, 0.955];
  const rim: Rgb = [0.69, 0.645, 0.59];
  for (let v = 0; v < 4; v++) {
    const ox = (v % 2) * cell,
      oy = Math.floor(v / 2) * cell;
    const pallorR = range(rng, 0.28, 0.4);
    const pallorX = range(rng, -0.06, 0.06),
      pallorY = range(rng, -0.06, 0.06);
    const rimW = range(rng, 0.045, 0.065),
      rimAt = range(rng, 0.895, 0.915);
    const rimK = range(rng, 0.75, 1);
    const harm = 2 + Math.floor(rng() * 3),
      phase = rng() * 6.3,
      wob = range(rng, 0.01, 0.025);
    for (let y = 0; y < cell; y++) {
      for (let x = 0; x < cell; x++) {
        const u = (x + 0.5) / (cell / 2) - 1,
          w = (y + 0.5) / (cell / 2) - 1;
        const r = Math.hypot(u, w) * (1 + wob * Math.sin(harm * Math.atan2(w, u) + phase));
        const alpha = 1 - smooth(0.955, 0.985, r);
        if (alpha <= 0) continue;
        const rp = Math.hypot(u - pallorX, w - pallorY) / pallorR;
        const pallor = 1 - smooth(0.2, 1.2, rp);
        const slope = 0.35 * bell(rp, 1.15, 0.35); // the biconcave slope reads as a faint ring
        const rimT = Math.min(1, rimK * (bell(r, rimAt, rimW) + 0.5 * smooth(0.9, 0.96, r)));
        const n = grain[y * cell + x]! * 0.025;
        const p = ((oy + y) * cell * 2 + ox + x) * 4;
        for (let ch = 0; ch < 3; ch++) {
          let t = mix(body[ch]!, pale[ch]!, pallor);
          t = mix(t, body[ch]! - 0.04, slope);
          t = mix(t, rim[ch]!, rimT) + n;
          img.data[p + ch] = Math.round(Math.min(1, t) * 255);
        }
        img.data[p + 3] = Math.round(alpha * 255);
      }
    }
  }
  ctx.putImageData(img, ox0, oy0);
}

/** Agar as cocci: a single dark refractile dot at (ox, oy) and a pair (diplococcus) at (px, py),
 * `cell` px each, for multiply blending. */
export function drawCocci(ctx: Ctx2D, ox: number, oy: number, px: number, py: number, cell = 64): void {
  const dot = (x: number, y: number, r: number): void => {
    const g = ctx.createRadialGradient(x - r * 0.2, y - r * 0.2, 0, x, y, r);
    g.addColorStop(0, 'rgb(150,144,136)');
    g.addColorStop(0.45, 'rgb(92,86,78)');
    g.addColorStop(0.85, 'rgb(58,54,48)');
    g.addColorStop(1, 'rgba(58,54,48,0)');
    ctx.fillStyle = g;
    ctx.beginPath();
    ctx.arc(x, y, r, 0, Math.PI * 2);
    ctx.fill();
  };
  const h = cell / 2;
  const r = h * COCCUS_DOT_FRACTION;
  dot(ox + h, oy + h, r);
  dot(px + h - r * 0.47, py + h, r * 0.5);
  dot(px + h + r * 0.47, py + h, r * 0.5);
}

/** A bacterium (bacillus) in bright field: a pale refractile rod with a dark outline and a faint
 * bright core along its axis, for multiply blending; the rod fills the `w` × `h` region but for
 * BACILLUS_MARGIN on every side. */
export function drawBacillus(ctx: Ctx2D, ox: number, oy: number, w: number, h: number): void {
  const m = BACILLUS_MARGIN;
  const r = h / 2 - m;
  const rod = (inset: number): void => {
    const rr = r - inset;
    ctx.beginPath();
    ctx.moveTo(ox + m + r, oy + m + inset);
    ctx.lineTo(ox + w - m - r, oy + m + inset);
    ctx.arc(ox + w - m - r, oy + h / 2, rr, -Math.PI / 2, Math.PI / 2);
    ctx.lineTo(ox + m + r, oy + h - m - inset);
    ctx.arc(ox + m + r, oy + h / 2, rr, Math.PI / 2, (3 * Math.PI) / 2);
    ctx.closePath();
  };
  rod(0);
  ctx.fillStyle = 'rgb(66,62,56)';
  ctx.fill();
  rod(r * 0.32);
  ctx.fillStyle = 'rgb(214,210,200)';
  ctx.fill();
  rod(r * 0.62);
  ctx.fillStyle = 'rgb(240,238,232)';
  ctx.fill();
}

/** A soft round spot, white so a tint gives it any colour: nucleus lobes. */
export function drawSoftDot(ctx: Ctx2D, ox: number, oy: number, size = 64, hardness = 0.35): void {
  const h = size / 2;
  const g = ctx.createRadialGradient(ox + h, oy + h, 0, ox + h, oy + h, h);
  g.addColorStop(0, 'rgba(255,255,255,1)');
  g.addColorStop(hardness, 'rgba(255,255,255,0.85)');
  g.addColorStop(1, 'rgba(255,255,255,0)');
  ctx.fillStyle = g;
  ctx.fillRect(ox, oy, size, size);
}

/** A Gaussian splat (alpha exp(-r²/2σ²), σ = a quarter of the half size, cut smoothly at the
 * edge), white: cytoplasm particles. Multiplied on, overlapping splats add their absorbance, so
 * the particles read as one continuous, blurred cytoplasm with no filter pass. */
export function drawSplat(ctx: Ctx2D, ox: number, oy: number, size = 64): void {
  const img = ctx.createImageData(size, size);
  const h = size / 2;
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - h, y + 0.5 - h) / h;
      const a = Math.exp(-(r * r) / (2 * 0.36 * 0.36)) * (1 - smooth(0.8, 1, r));
      const p = (y * size + x) * 4;
      img.data[p] = img.data[p + 1] = img.data[p + 2] = 255;
      img.data[p + 3] = Math.round(a * 255);
    }
  ctx.putImageData(img, ox, oy);
}

/** A crisp small granule with a lighter core (refractile), white for tinting. */
export function drawGranule(ctx: Ctx2D, ox: number, oy: number, size = 32): void {
  const h = size / 2;
  const g = ctx.createRadialGradient(ox + h, oy + h, 0, ox + h, oy + h, h * 0.9);
  g.addColorStop(0, 'rgba(255,255,255,0.55)');
  g.addColorStop(0.55, 'rgba(255,255,255,1)');
  g.addColorStop(0.8, 'rgba(255,255,255,0.9)');
  g.addColorStop(1, 'rgba(255,255,255,0)');
  ctx.fillStyle = g;
  ctx.fillRect(ox, oy, size, size);
}

/** Out-of-focus objects for the depth layer, `size` px each, `step` px apart from (ox, oy):
 * defocused red cells, debris and small clusters. Drawn with normal blending, low contrast,
 * already soft (they are never in focus). */
export function drawBlurredObjects(ctx: Ctx2D, ox: number, oy: number, step: number, seed: number, size = 128): void {
  const rng = createRng(seed ^ 0x3b0f);
  const h = size / 2;
  for (let v = 0; v < BLURRED_OBJECTS; v++) {
    ctx.save();
    ctx.translate(ox + v * step, oy);
    ctx.beginPath();
    ctx.rect(0, 0, size, size);
    ctx.clip();
    const blob = (x: number, y: number, r: number, rgb: string, a: number): void => {
      const g = ctx.createRadialGradient(x, y, 0, x, y, r);
      g.addColorStop(0, `rgba(${rgb},${a})`);
      g.addColorStop(0.5, `rgba(${rgb},${a * 0.6})`);
      g.addColorStop(1, `rgba(${rgb},0)`);
      ctx.fillStyle = g;
      ctx.beginPath();
      ctx.arc(x, y, r, 0, Math.PI * 2);
      ctx.fill();
    };
    if (v < 3) {
      // A defocused red cell: bright centre, blurred dark annulus, faint outer halo.
      const g = ctx.createRadialGradient(h, h, 0, h, h, h);
      g.addColorStop(0, 'rgba(255,252,244,0.22)');
      g.addColorStop(0.35, 'rgba(255,252,244,0.08)');
      g.addColorStop(0.55, 'rgba(96,86,72,0.16)');
      g.addColorStop(0.72, 'rgba(96,86,72,0.2)');
      g.addColorStop(0.86, 'rgba(255,252,244,0.06)');
      g.addColorStop(1, 'rgba(255,252,244,0)');
      ctx.fillStyle = g;
      ctx.fillRect(0, 0, size, size);
    } else if (v < 5) {
      // Debris: a few overlapping dark smudges.
      for (let k = 0; k < 5; k++) blob(h + gauss(rng) * h * 0.2, h + gauss(rng) * h * 0.2, range(rng, h * 0.25, h * 0.55), '84,76,64', range(rng, 0.07, 0.14));
    } else {
      // A small cluster of defocused cocci: light cores, dark soft rims.
      for (let k = 0; k < 6; k++) {
        const x = h + gauss(rng) * h * 0.25,
          y = h + gauss(rng) * h * 0.25;
        blob(x, y, h * 0.22, '70,62,52', 0.16);
        blob(x, y, h * 0.1, '255,252,244', 0.12);
      }
    }
    ctx.restore();
  }
}

/** Shading across the dish wall, from the wall face (u = 0) into the dish (u = 1), for multiply:
 * the dark edge of the chamber and a thin refractive line just inside it. */
export function wallShade(width = 256): Canvas2D {
  const [c, ctx] = canvas2d(width, 4);
  const g = ctx.createLinearGradient(0, 0, width, 0);
  g.addColorStop(0, 'rgba(60,54,46,0.85)');
  g.addColorStop(0.04, 'rgba(80,72,62,0.55)');
  g.addColorStop(0.1, 'rgba(150,140,124,0.25)');
  g.addColorStop(0.35, 'rgba(200,192,178,0.1)');
  g.addColorStop(1, 'rgba(255,255,255,0)');
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, width, 4);
  return c;
}
