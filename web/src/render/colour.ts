// Packing of colours into the u32 layout shared by the state buffer's particle tints, Pixi's
// particle colours and the transmission mesh's vertex colours: bytes r, g, b, a in memory order
// (so `c & 0xff` is red). Pure (no Pixi), tested in colour.test.ts.

/** Tint saturation boost for cytoplasm particles. */
const CHROMA = 1.4;

/** RGBA bytes r, g, b, a in memory order as one little-endian u32 (the state buffer's tint layout). */
export function rgba(r: number, g: number, b: number, a: number): number {
  const q = (v: number) => Math.max(0, Math.min(255, Math.round(v * 255)));
  return (q(r) | (q(g) << 8) | (q(b) << 16) | (q(a) << 24)) >>> 0;
}

/** Opaque white with opacity `a`: the texel as drawn, faded. */
export function white(a: number): number {
  return (0xffffff | (Math.max(0, Math.min(255, Math.round(a * 255))) << 24)) >>> 0;
}

/** The buffer's tint is RGBA bytes r, g, b, a in memory order, which is Pixi's particle colour
 * layout (ABGR as a little-endian u32); only the alpha byte is replaced. */
export function packColor(tint: number, alpha: number): number {
  return ((tint & 0xffffff) | (Math.round(Math.max(0, Math.min(1, alpha)) * 255) << 24)) >>> 0;
}

/** `packColor` with the tint's chroma (distance from its grey) scaled by CHROMA, so grown
 * cytoplasm (another tint) stays distinct after its splats blend. */
export function boosted(tint: number, alpha: number): number {
  const r = tint & 0xff,
    g = (tint >>> 8) & 0xff,
    b = (tint >>> 16) & 0xff;
  const l = (r + g + b) / 3;
  const q = (c: number) => Math.max(0, Math.min(255, Math.round(l + (c - l) * CHROMA)));
  return (q(r) | (q(g) << 8) | (q(b) << 16) | (Math.round(Math.max(0, Math.min(1, alpha)) * 255) << 24)) >>> 0;
}
