// The one PNG decoder of the end-to-end tests: Playwright's screenshots (8-bit RGB or RGBA, not
// interlaced) into RGBA pixels, in Node with zlib, and the pixel measures the specs use.
import { inflateSync } from 'node:zlib';

interface Pixels {
  width: number;
  height: number;
  /** RGBA, 4 bytes a pixel, rows top to bottom. */
  data: Uint8Array;
}

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

function decodePng(png: Buffer): Pixels {
  if (png.length < 8 || SIGNATURE.some((b, i) => png[i] !== b)) throw new Error('not a PNG');
  let width = 0,
    height = 0,
    channels = 0;
  const idat: Buffer[] = [];
  for (let at = 8; at + 8 <= png.length;) {
    const length = png.readUInt32BE(at);
    const type = png.toString('latin1', at + 4, at + 8);
    const body = png.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const depth = body[8],
        colour = body[9],
        interlace = body[12];
      if (depth !== 8 || (colour !== 2 && colour !== 6) || interlace !== 0) {
        throw new Error(`unsupported PNG: bit depth ${depth}, colour type ${colour}, interlace ${interlace}`);
      }
      channels = colour === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    at += 12 + length;
  }
  if (!channels) throw new Error('PNG without IHDR');
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = new Uint8Array(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)]!;
    const src = y * (stride + 1) + 1;
    const out = y * stride;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? rows[out + x - channels]! : 0;
      const b = y > 0 ? rows[out - stride + x]! : 0;
      const c = x >= channels && y > 0 ? rows[out - stride + x - channels]! : 0;
      let v = raw[src + x]!;
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c,
          pa = Math.abs(p - a),
          pb = Math.abs(p - b),
          pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      } else if (filter !== 0) throw new Error(`bad PNG filter ${filter} in row ${y}`);
      rows[out + x] = v & 255;
    }
  }
  if (channels === 4) return { width, height, data: rows };
  const data = new Uint8Array(width * height * 4);
  for (let i = 0, j = 0; i < rows.length; i += 3, j += 4) {
    data[j] = rows[i]!;
    data[j + 1] = rows[i + 1]!;
    data[j + 2] = rows[i + 2]!;
    data[j + 3] = 255;
  }
  return { width, height, data };
}

export interface PixelStats {
  width: number;
  height: number;
  meanLuma: number;
  stdLuma: number;
  distinctColors: number;
  dominantShare: number;
  /** Of a 4 x 4 grid of tiles, how many have a luminance standard deviation above 3. */
  detailedTiles: number;
}

const luma = (d: Uint8Array, i: number) => 0.2126 * d[i]! + 0.7152 * d[i + 1]! + 0.0722 * d[i + 2]!;

/** How uniform a screenshot is: luminance spread, distinct colours (quantised to 5 bits per
 * channel), the share of the most common colour and how many tiles have detail. */
export function pixelStats(png: Buffer): PixelStats {
  const { width, height, data } = decodePng(png);
  const n = width * height;
  const hist = new Map<number, number>();
  let sum = 0,
    sum2 = 0;
  for (let i = 0; i < data.length; i += 4) {
    const l = luma(data, i);
    sum += l;
    sum2 += l * l;
    const key = ((data[i]! >> 3) << 10) | ((data[i + 1]! >> 3) << 5) | (data[i + 2]! >> 3);
    hist.set(key, (hist.get(key) ?? 0) + 1);
  }
  const mean = sum / n;
  let top = 0;
  for (const v of hist.values()) top = Math.max(top, v);
  let detailedTiles = 0;
  for (let ty = 0; ty < 4; ty++) {
    for (let tx = 0; tx < 4; tx++) {
      let ts = 0,
        ts2 = 0,
        tn = 0;
      for (let y = Math.floor((ty * height) / 4); y < Math.floor(((ty + 1) * height) / 4); y++) {
        for (let x = Math.floor((tx * width) / 4); x < Math.floor(((tx + 1) * width) / 4); x++) {
          const l = luma(data, (y * width + x) * 4);
          ts += l;
          ts2 += l * l;
          tn++;
        }
      }
      const tm = ts / Math.max(1, tn);
      if (Math.sqrt(Math.max(0, ts2 / Math.max(1, tn) - tm * tm)) > 3) detailedTiles++;
    }
  }
  return {
    detailedTiles,
    width,
    height,
    meanLuma: mean,
    stdLuma: Math.sqrt(Math.max(0, sum2 / n - mean * mean)),
    distinctColors: hist.size,
    dominantShare: top / n,
  };
}

/** Pixels of a screenshot that are clearly green (the hint arrows' colour; nothing in the
 * bright-field picture is saturated green). */
export function greenPixels(png: Buffer): number {
  const { data } = decodePng(png);
  let n = 0;
  for (let i = 0; i < data.length; i += 4) if (data[i + 1]! > data[i]! + 50 && data[i + 1]! > data[i + 2]! + 50) n++;
  return n;
}

/** Mean absolute difference of two same-sized screenshots' luminance, 0 … 255. */
export function meanAbsDifference(a: Buffer, b: Buffer): number {
  const p = decodePng(a),
    q = decodePng(b);
  if (p.width !== q.width || p.height !== q.height) throw new Error(`screenshots differ in size: ${p.width}x${p.height} against ${q.width}x${q.height}`);
  let sum = 0;
  for (let i = 0; i < p.data.length; i += 4) sum += Math.abs(luma(p.data, i) - luma(q.data, i));
  return sum / (p.width * p.height);
}

/** Mean chroma (max − min of r, g, b) over the picture: how far it is from grey. */
export function meanChroma(png: Buffer): number {
  const { data } = decodePng(png);
  let sum = 0;
  for (let i = 0; i < data.length; i += 4) sum += Math.max(data[i]!, data[i + 1]!, data[i + 2]!) - Math.min(data[i]!, data[i + 1]!, data[i + 2]!);
  return sum / (data.length / 4);
}

/** Mean luminance (0–255) of a screenshot's side bands (the outer `edge` of its width, left and
 * right, between the HUD at the top and the tip line) and of its middle (the central fifth each way). */
export function edgeAndMiddleLuminance(png: Buffer, edge = 0.05): { edges: number; middle: number } {
  const { width: w, height: h, data } = decodePng(png);
  const mean = (x0: number, x1: number, y0: number, y1: number) => {
    let sum = 0,
      n = 0;
    for (let y = Math.round(y0); y < Math.round(y1); y++)
      for (let x = Math.round(x0); x < Math.round(x1); x++) {
        sum += luma(data, (y * w + x) * 4);
        n++;
      }
    return sum / n;
  };
  const top = 90,
    bottom = h - 70;
  return {
    edges: (mean(0, w * edge, top, bottom) + mean(w * (1 - edge), w, top, bottom)) / 2,
    middle: mean(w * 0.4, w * 0.6, h * 0.4, h * 0.6),
  };
}

/** Pixels of a screenshot of the view that are clearly `hue` (the bright-field picture has no
 * saturated amber or red: amber is the consumption marker, red the danger arrow and warning),
 * between the HUD at the top (the score is amber too) and the tip line. */
export function saturatedPixels(png: Buffer, hue: 'amber' | 'red' | 'white'): number {
  const { width, height, data: d } = decodePng(png);
  const amber = (i: number) => d[i]! > 190 && d[i]! - d[i + 2]! > 110 && d[i + 1]! > 90 && d[i]! - d[i + 1]! > 30;
  const red = (i: number) => d[i]! > 170 && d[i]! - d[i + 1]! > 90 && d[i]! - d[i + 2]! > 90;
  // The markers' text fill (marker_text.ts): no slide or object is this white.
  const white = (i: number) => d[i]! > 245 && d[i + 1]! > 245 && d[i + 2]! > 245;
  const is = hue === 'amber' ? amber : hue === 'red' ? red : white;
  let n = 0;
  for (let i = width * 4 * 90; i < width * 4 * (height - 70); i += 4) if (is(i)) n++;
  return n;
}

export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Pixels inside `rect`, and outside it, whose colour differs between two same-sized screenshots
 * by more than PNG and compositing noise. */
export function changedPixels(a: Buffer, b: Buffer, rect: Rect): { inside: number; outside: number } {
  const p = decodePng(a),
    q = decodePng(b);
  if (p.width !== q.width || p.height !== q.height) throw new Error(`screenshots differ in size: ${p.width}x${p.height} against ${q.width}x${q.height}`);
  let inside = 0,
    outside = 0;
  for (let i = 0; i < p.data.length; i += 4) {
    const d = Math.max(Math.abs(p.data[i]! - q.data[i]!), Math.abs(p.data[i + 1]! - q.data[i + 1]!), Math.abs(p.data[i + 2]! - q.data[i + 2]!));
    if (d <= 8) continue;
    const x = (i / 4) % p.width,
      y = Math.floor(i / 4 / p.width);
    if (x >= rect.x && x < rect.x + rect.w && y >= rect.y && y < rect.y + rect.h) inside++;
    else outside++;
  }
  return { inside, outside };
}
