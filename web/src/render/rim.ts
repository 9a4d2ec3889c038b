// The amoeba rim's geometry (amoeba_layer.ts draws it): the chain centres smoothed into a closed
// curve, then offset outward along its normals. An outward offset folds wherever the curve bends
// inward more tightly than the offset distance (the trailing edge of a crawl, a dent where a
// pellet enters): the raw offset crosses itself in a small loop, and a band drawn on it shows
// shards and needles. `offsetClosed` cuts every such loop at its crossing, so the rim stays a
// simple curve at any bend (the offset of a sharp dent becomes a rounded fillet). The red cells'
// outlines (platelet_layer.ts) get their pointed corners rounded by `roundCorners`. Pure, tested
// in rim.test.ts.

/** Binomial passes of `lowPassClosed`: each multiplies a wave along the chain of wavelength λ
 * links by (1 + cos 2π/λ) / 2, so 4 passes (a Gaussian of σ ≈ 1.4 links) keep 0.4 % of a 3-link
 * ripple, 6 % of a 4-link one, 18 % of a 5-link one, 53 % of an 8-link one and 90 % of a 20-link
 * lobe. */
export const LOW_PASS_PASSES = 4;

/** Twice the signed area of the closed polygon `p` (n points; positive counter-clockwise). */
function doubleArea(p: ArrayLike<number>, n: number): number {
  let a = 0;
  for (let i = 0, j = n - 1; i < n; j = i++) a += p[j * 2]! * p[i * 2 + 1]! - p[i * 2]! * p[j * 2 + 1]!;
  return a;
}

/** The closed counter-clockwise chain `ring` (n points) low-passed in place, keeping its area:
 * `passes` times every point moves to (previous + 2 × itself + next) / 4, then the whole chain
 * moves along its normals by the area lost or gained over the perimeter. Folds a few links wide
 * (the cortex cell's crenellated rear: slots two link radii wide, teeth 3–4 links apart) are
 * drawn as a smooth or gently wrinkled edge; the broad front and real lobes keep their shape.
 * Drawing only: the physics never sees it. `scratch` holds at least 2n numbers. */
export function lowPassClosed(ring: Float64Array, n: number, passes: number, scratch: Float64Array): void {
  if (n < 4 || passes <= 0) return;
  const area = doubleArea(ring, n);
  for (let pass = 0; pass < passes; pass++) {
    for (let i = 0; i < n * 2; i++) scratch[i] = ring[i]!;
    for (let i = 0; i < n; i++) {
      const a = ((i - 1 + n) % n) * 2,
        b = i * 2,
        c = ((i + 1) % n) * 2;
      ring[b] = (scratch[a]! + 2 * scratch[b]! + scratch[c]!) / 4;
      ring[b + 1] = (scratch[a + 1]! + 2 * scratch[b + 1]! + scratch[c + 1]!) / 4;
    }
  }
  // The area back, to first order: a move δ along the normals adds δ × perimeter.
  let perimeter = 0;
  for (let i = 0; i < n * 2; i++) scratch[i] = ring[i]!;
  for (let i = 0; i < n; i++) {
    const j = ((i + 1) % n) * 2;
    perimeter += Math.hypot(scratch[j]! - scratch[i * 2]!, scratch[j + 1]! - scratch[i * 2 + 1]!);
  }
  const delta = (area - doubleArea(ring, n)) / 2 / Math.max(perimeter, 1e-9);
  for (let i = 0; i < n; i++) {
    const a = ((i - 1 + n) % n) * 2,
      c = ((i + 1) % n) * 2;
    const tx = scratch[c]! - scratch[a]!,
      ty = scratch[c + 1]! - scratch[a + 1]!;
    const l = Math.hypot(tx, ty) || 1;
    ring[i * 2] = scratch[i * 2]! + (ty / l) * delta;
    ring[i * 2 + 1] = scratch[i * 2 + 1]! - (tx / l) * delta;
  }
}

/** Closed uniform Catmull-Rom through `n` points of `ring`, `sub` samples per span, into `out`
 * (n * sub points). */
export function smoothClosed(ring: ArrayLike<number>, n: number, sub: number, out: Float64Array): void {
  let o = 0;
  for (let i = 0; i < n; i++) {
    const i0 = ((i - 1 + n) % n) * 2,
      i1 = i * 2,
      i2 = ((i + 1) % n) * 2,
      i3 = ((i + 2) % n) * 2;
    for (let s = 0; s < sub; s++) {
      const t = s / sub,
        t2 = t * t,
        t3 = t2 * t;
      for (let c = 0; c < 2; c++) {
        const p0 = ring[i0 + c]!,
          p1 = ring[i1 + c]!,
          p2 = ring[i2 + c]!,
          p3 = ring[i3 + c]!;
        out[o++] = 0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
      }
    }
  }
}

/** Outward unit normals of the counter-clockwise closed curve `p` (m points) into `nrm`: the
 * central-difference tangent turned clockwise. */
export function normalsClosed(p: ArrayLike<number>, m: number, nrm: Float64Array): void {
  for (let i = 0; i < m; i++) {
    const a = ((i - 1 + m) % m) * 2,
      b = ((i + 1) % m) * 2;
    const tx = p[b]! - p[a]!,
      ty = p[b + 1]! - p[a + 1]!;
    const l = Math.sqrt(tx * tx + ty * ty) || 1;
    nrm[i * 2] = ty / l;
    nrm[i * 2 + 1] = -tx / l;
  }
}

/** Scratch of offsetClosed: per scan position, how many segments ahead a crossing is looked for
 * (0: none, no shrunk segment lies within reach). */
let near = new Int32Array(0);

/** How many segments ahead a fold's crossing is looked for, per offset distance over the mean
 * segment length (a fold of a curve bent back on itself spans about 2 offsets each way), beyond
 * the shrunk segments ahead: a slot narrower than two offsets (the cortex's trailing folds) folds
 * along its whole depth, so its loop is longer than the offset alone suggests. */
const FOLD_REACH = 3;

/** The closed curve `p` (m points, counter-clockwise) offset by `d` along the normals `nrm`,
 * into `out` (m points, same indexing), with every local fold cut: where segment i crosses a
 * later segment j within reach, the points i+1 … j all move onto the crossing point, so the
 * loop between them collapses (zero-length segments, never a turned-over one). */
export function offsetClosed(p: ArrayLike<number>, nrm: ArrayLike<number>, m: number, d: number, out: Float64Array): void {
  let perimeter = 0,
    start = 0;
  for (let i = 0; i < m; i++) {
    out[i * 2] = p[i * 2]! + nrm[i * 2]! * d;
    out[i * 2 + 1] = p[i * 2 + 1]! + nrm[i * 2 + 1]! * d;
    const j = ((i + 1) % m) * 2;
    const ex = p[j]! - p[i * 2]!,
      ey = p[j + 1]! - p[i * 2 + 1]!;
    perimeter += Math.sqrt(ex * ex + ey * ey);
    if (p[i * 2]! > p[start * 2]!) start = i;
  }
  if (m < 4 || d <= 0) return;
  // The scan starts at the rightmost point: on the convex hull, so never inside a fold.
  const reach = Math.min(m - 3, Math.ceil((FOLD_REACH * d * m) / Math.max(perimeter, 1e-9)) + 2);
  // A fold needs the offset to shrink segments to nothing (d × curvature ≥ 1): only segments
  // within reach before one shrunk below half its length (in scan order) are searched, up to
  // reach past the last of the shrunk segments that follow each other within reach.
  if (near.length < m) near = new Int32Array(m);
  let next = Infinity,
    last = Infinity;
  for (let k = m - 1; k >= 0; k--) {
    const i = (start + k) % m,
      i1 = (i + 1) % m;
    const px = p[i1 * 2]! - p[i * 2]!,
      py = p[i1 * 2 + 1]! - p[i * 2 + 1]!;
    const ox = out[i1 * 2]! - out[i * 2]!,
      oy = out[i1 * 2 + 1]! - out[i * 2 + 1]!;
    if (ox * px + oy * py < 0.5 * (px * px + py * py)) {
      if (next - k > reach + 1) last = k;
      next = k;
    }
    near[k] = next - k <= reach + 1 ? Math.min(last - k + reach, m >> 1) : 0;
  }
  for (let k = 0; k < m; k++) {
    if (!near[k]) continue;
    const i = (start + k) % m,
      i1 = (i + 1) % m;
    const ax = out[i * 2]!,
      ay = out[i * 2 + 1]!,
      bx = out[i1 * 2]!,
      by = out[i1 * 2 + 1]!;
    const x0 = Math.min(ax, bx),
      x1 = Math.max(ax, bx),
      y0 = Math.min(ay, by),
      y1 = Math.max(ay, by);
    // The farthest crossing within reach: it swallows any smaller loops nested before it.
    let hit = -1,
      hx = 0,
      hy = 0;
    for (let s = 2, far = near[k]!; s <= far && k + s < m; s++) {
      const j = (i + s) % m,
        j1 = (j + 1) % m;
      const cx = out[j * 2]!,
        cy = out[j * 2 + 1]!,
        dx = out[j1 * 2]!,
        dy = out[j1 * 2 + 1]!;
      if ((cx < x0 && dx < x0) || (cx > x1 && dx > x1) || (cy < y0 && dy < y0) || (cy > y1 && dy > y1)) continue;
      const t = segmentCrossing(ax, ay, bx, by, cx, cy, dx, dy);
      if (t >= 0) {
        hit = s;
        hx = ax + (bx - ax) * t;
        hy = ay + (by - ay) * t;
      }
    }
    if (hit < 0) continue;
    for (let s = 1; s <= hit; s++) {
      const q = (i + s) % m;
      out[q * 2] = hx;
      out[q * 2 + 1] = hy;
    }
    k += hit - 1; // go on from the segment that leaves the crossing
  }
}

/** Where segment ab crosses segment cd, as the fraction along ab, or -1 when they do not meet
 * (parallel segments never count). */
function segmentCrossing(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): number {
  const rx = bx - ax,
    ry = by - ay,
    sx = dx - cx,
    sy = dy - cy;
  const den = rx * sy - ry * sx;
  if (Math.abs(den) < 1e-12) return -1;
  const qx = cx - ax,
    qy = cy - ay;
  const t = (qx * sy - qy * sx) / den,
    u = (qx * ry - qy * rx) / den;
  return t >= 0 && t <= 1 && u >= 0 && u <= 1 ? t : -1;
}

/** Pairs of non-adjacent segments of the closed polygon `p` (m points) that properly cross:
 * 0 for a simple polygon. Repeated consecutive points (collapsed folds) count as one. O(m²): for
 * tests and the inspection API, not per frame. */
export function selfCrossings(p: ArrayLike<number>, m: number): number {
  const xs: number[] = [],
    ys: number[] = [];
  for (let i = 0; i < m; i++) {
    const x = p[i * 2]!,
      y = p[i * 2 + 1]!;
    const k = xs.length - 1;
    if (k >= 0 && Math.abs(x - xs[k]!) < 1e-7 && Math.abs(y - ys[k]!) < 1e-7) continue;
    xs.push(x);
    ys.push(y);
  }
  while (xs.length > 1 && Math.abs(xs[0]! - xs[xs.length - 1]!) < 1e-7 && Math.abs(ys[0]! - ys[ys.length - 1]!) < 1e-7) {
    xs.pop();
    ys.pop();
  }
  const n = xs.length;
  let crossings = 0;
  const eps = 1e-9;
  for (let i = 0; i < n; i++) {
    const i1 = (i + 1) % n;
    for (let j = i + 2; j < n; j++) {
      const j1 = (j + 1) % n;
      if (j1 === i) continue;
      const rx = xs[i1]! - xs[i]!,
        ry = ys[i1]! - ys[i]!,
        sx = xs[j1]! - xs[j]!,
        sy = ys[j1]! - ys[j]!;
      const den = rx * sy - ry * sx;
      if (Math.abs(den) < 1e-12) continue;
      const qx = xs[j]! - xs[i]!,
        qy = ys[j]! - ys[i]!;
      const t = (qx * sy - qy * sx) / den,
        u = (qx * ry - qy * rx) / den;
      if (t > eps && t < 1 - eps && u > eps && u < 1 - eps) crossings++;
    }
  }
  return crossings;
}

/** The sharpest turn of the closed polygon `p` (m points) at one point, degrees (0 = straight,
 * 180 = doubled back). */
export function sharpestTurn(p: ArrayLike<number>, m: number): number {
  let worst = 0;
  for (let i = 0; i < m; i++) {
    const a = ((i - 1 + m) % m) * 2,
      b = i * 2,
      c = ((i + 1) % m) * 2;
    const ux = p[b]! - p[a]!,
      uy = p[b + 1]! - p[a + 1]!,
      vx = p[c]! - p[b]!,
      vy = p[c + 1]! - p[b + 1]!;
    const lu = Math.hypot(ux, uy),
      lv = Math.hypot(vx, vy);
    if (lu < 1e-9 || lv < 1e-9) continue;
    const cos = Math.max(-1, Math.min(1, (ux * vx + uy * vy) / (lu * lv)));
    worst = Math.max(worst, (Math.acos(cos) * 180) / Math.PI);
  }
  return worst;
}

/** Rounds the pointed corners of the closed polygon `p` (m points) in place: `passes` times,
 * every point whose turn exceeds `limitDeg` moves to (previous + 2 × itself + next) / 4, which
 * spreads its turn over its neighbours. Points that turn less stay exactly where they are, so a
 * smooth outline is untouched. `scratch` holds at least 2m numbers. */
export function roundCorners(p: Float32Array | Float64Array, m: number, limitDeg: number, passes: number, scratch: Float64Array): void {
  const cosLimit = Math.cos((limitDeg * Math.PI) / 180);
  for (let pass = 0; pass < passes; pass++) {
    let moved = false;
    for (let i = 0; i < m * 2; i++) scratch[i] = p[i]!;
    for (let i = 0; i < m; i++) {
      const a = ((i - 1 + m) % m) * 2,
        b = i * 2,
        c = ((i + 1) % m) * 2;
      const ux = scratch[b]! - scratch[a]!,
        uy = scratch[b + 1]! - scratch[a + 1]!;
      const vx = scratch[c]! - scratch[b]!,
        vy = scratch[c + 1]! - scratch[b + 1]!;
      const lu = ux * ux + uy * uy,
        lv = vx * vx + vy * vy;
      if (lu < 1e-18 || lv < 1e-18) continue;
      if (ux * vx + uy * vy >= cosLimit * Math.sqrt(lu * lv)) continue;
      p[b] = (scratch[a]! + 2 * scratch[b]! + scratch[c]!) / 4;
      p[b + 1] = (scratch[a + 1]! + 2 * scratch[b + 1]! + scratch[c + 1]!) / 4;
      moved = true;
    }
    if (!moved) return;
  }
}
