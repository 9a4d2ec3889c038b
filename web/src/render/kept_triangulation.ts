// The fill triangulation an amoeboid cell keeps from frame to frame (amoeba_layer.ts): ear
// clipping is redone only when the kept one no longer covers the outline.

/** Twice the signed area of triangle (a, b, c) of the flat point list. */
function cross(p: Float64Array, a: number, b: number, c: number): number {
  return (p[b * 2]! - p[a * 2]!) * (p[c * 2 + 1]! - p[a * 2 + 1]!) - (p[b * 2 + 1]! - p[a * 2 + 1]!) * (p[c * 2]! - p[a * 2]!);
}

/** Winds every triangle counter-clockwise (ear clipping may give either orientation). */
export function orient(p: Float64Array, tris: Uint32Array, count: number): void {
  for (let k = 0; k < count; k += 3) {
    if (cross(p, tris[k]!, tris[k + 1]!, tris[k + 2]!) < 0) {
      const t = tris[k + 1]!;
      tris[k + 1] = tris[k + 2]!;
      tris[k + 2] = t;
    }
  }
}

/** A triangulation of a polygon stays a cover without overlaps while no triangle turns over
 * (a locally orientation-preserving map of a disc with a simple boundary is one-to-one). */
export function stillValid(p: Float64Array, tris: Uint32Array, count: number): boolean {
  if (count === 0) return false;
  for (let k = 0; k < count; k += 3) if (cross(p, tris[k]!, tris[k + 1]!, tris[k + 2]!) <= 1e-9) return false;
  return true;
}
