// The paramecium's geometry, shared by its texture (textures_paramecium.ts) and its mesh
// (rigid_cell_layer.ts), so the drawn body, its cilia and its organelles agree. Pure functions,
// no Pixi: tested in Node (paramecium.test.ts).
//
// Frames. The core puts a rigid cell's outer satellites on an ellipse at parametric angles
// t = 2πi/n (satellite 0 and n/2 are the ends of the major axis, docs/state-buffer.md). The
// texture holds the body on the inscribed ellipse of its region: texture angle θ = 0 is the
// anterior end (the image's right), θ = π/2 the oral side (the image's top). A cell shows its
// texture either way round (`turned`: a half turn, so the end that leads is the anterior one) and
// either side up (`mirrored`: seen from the other side), so θ = s·(t + f·π) with s = ±1, f ∈ {0, 1}.

export const TAU = Math.PI * 2;

/** Wraps an angle into (-π, π]. */
export function wrapAngle(a: number): number {
  a = a % TAU;
  if (a > Math.PI) a -= TAU;
  else if (a <= -Math.PI) a += TAU;
  return a;
}

const bell = (x: number, w: number): number => Math.exp(-((x / w) ** 2));

/** Where the oral groove meets the outline (texture angle) and how deep it notches it. */
export const GROOVE_ANGLE = 1.05;
const GROOVE_DEPTH = 0.075;
const GROOVE_WIDTH = 0.32;

/**
 * The body's outline inside its ellipse, as a fraction (≤ 1) of the ellipse radius at texture
 * angle θ: a slipper rather than an egg. The anterior half is a little narrower, the posterior end
 * more pointed (tapered just beside the tip), and the oral groove notches the oral side.
 */
export function silhouette(theta: number): number {
  const t = wrapAngle(theta);
  const c = Math.cos(t),
    s = Math.sin(t);
  const anteriorNarrowing = 0.07 * Math.max(0, c) * s * s;
  const d = Math.abs(wrapAngle(t - Math.PI)); // angle from the posterior tip
  const taper = 0.085 * bell(d - 0.62, 0.36);
  const groove = GROOVE_DEPTH * bell(t - GROOVE_ANGLE, GROOVE_WIDTH);
  return 1 - anteriorNarrowing - taper - groove;
}

/** How a cell shows its texture: half-turned (f = 1) and/or mirrored (s = -1). */
export interface Orientation {
  turned: boolean;
  mirrored: boolean;
}

/** Texture angle of the physical parametric angle t. */
export function textureAngle(t: number, o: Orientation): number {
  const a = t + (o.turned ? Math.PI : 0);
  return o.mirrored ? -a : a;
}

/** A texture region's inscribed ellipse in UV units (v runs down the image). */
export interface EllipseUV {
  cu: number;
  cv: number;
  ru: number;
  rv: number;
}

/** UV of the outline vertex at physical parametric angle t, onto the region's ellipse. */
export function outlineUV(t: number, o: Orientation, e: EllipseUV, out: Float32Array, at: number): void {
  const th = textureAngle(t, o);
  out[at] = e.cu + e.ru * Math.cos(th);
  out[at + 1] = e.cv - e.rv * Math.sin(th);
}

/**
 * Maps a point given in texture-frame units (x along the long axis toward the anterior end, y
 * toward the oral side, both in ellipse radii) into the physical frame of the cell (x toward
 * satellite 0, y toward satellite n/4), for an orientation.
 */
export function toPhysical(x: number, y: number, o: Orientation, out: { x: number; y: number }): { x: number; y: number } {
  const k = o.turned ? -1 : 1;
  out.x = k * x;
  out.y = k * (o.mirrored ? -y : y);
  return out;
}

/** Arc length of the ellipse (1, aspect) from parametric angle 0 to t, sampled on a table. */
function arcTable(aspect: number, steps: number): Float64Array {
  const table = new Float64Array(steps + 1);
  let s = 0;
  for (let i = 1; i <= steps; i++) {
    const t = ((i - 0.5) / steps) * TAU;
    s += Math.hypot(Math.sin(t), aspect * Math.cos(t)) * (TAU / steps);
    table[i] = s;
  }
  return table;
}

/** One cilium's fixed place on the outline. */
export interface CiliumSite {
  /** Physical parametric angle of its base. */
  t: number;
  /** Position from the anterior end to the posterior one along either side, 0 … 1 (for the wave). */
  along: number;
  /** Length factor: longer in the oral groove and the posterior (caudal) tuft. */
  length: number;
  /** +1 when increasing t (counter-clockwise) runs toward the posterior end here, else -1: the sense
   * of the effective stroke along the outline. */
  rear: number;
}

/**
 * Places `count` cilia evenly by arc length around an ellipse of the given aspect (minor/major).
 * `along` and `length` are in the texture frame of the orientation, so a half-turned cell keeps
 * its caudal tuft at its posterior end.
 */
export function ciliaSites(count: number, aspect: number, o: Orientation): CiliumSite[] {
  const steps = 720;
  const table = arcTable(aspect, steps);
  const total = table[steps]!;
  const out: CiliumSite[] = [];
  let k = 0;
  for (let j = 0; j < count; j++) {
    const target = ((j + 0.5) / count) * total;
    while (k < steps && table[k + 1]! < target) k++;
    const f = (target - table[k]!) / (table[k + 1]! - table[k]! || 1);
    const t = ((k + f) / steps) * TAU;
    const th = wrapAngle(textureAngle(t, o));
    const along = Math.abs(th) / Math.PI;
    const tuft = bell(Math.abs(th) - Math.PI, 0.28);
    const oral = bell(th - GROOVE_ANGLE, 0.3);
    out.push({ t, along, length: 1 + 0.9 * tuft + 0.35 * oral, rear: (th > 0 ? 1 : -1) * (o.mirrored ? -1 : 1) });
  }
  return out;
}

/** Share of a beat cycle spent on the fast effective stroke. */
const EFFECTIVE = 0.32;
const smoothstep = (x: number): number => x * x * (3 - 2 * x);

/**
 * A cilium's pose at beat phase φ (cycles; any real): `angle` of its base segment from the outline
 * normal toward the rear (radians) and `bend` of its tip segment relative to the base. The
 * effective stroke is fast and straight; the recovery stroke slow, with the cilium curled forward
 * near the surface (Sleigh's description of ciliary beating).
 */
export function ciliumPose(phase: number, out: { angle: number; bend: number }): { angle: number; bend: number } {
  const p = phase - Math.floor(phase);
  if (p < EFFECTIVE) {
    const s = smoothstep(p / EFFECTIVE);
    out.angle = -0.75 + 1.65 * s;
    out.bend = 0.15 * Math.sin(Math.PI * s);
  } else {
    const s = smoothstep((p - EFFECTIVE) / (1 - EFFECTIVE));
    out.angle = 0.9 - 1.65 * s;
    out.bend = -1.0 * Math.sin(Math.PI * s);
  }
  return out;
}

/** Metachronal waves along each side of the body at a time: crests per side. */
const WAVES_PER_SIDE = 5;

/**
 * Beat phase (cycles) of a cilium at `along` (0 anterior … 1 posterior) at time `time` (s):
 * a wave of beats travelling toward the rear end of the swimming direction. `reverse` swims
 * anterior-last (the avoiding reaction): the wave runs the other way.
 */
export function beatPhase(along: number, beats: number, reverse: boolean): number {
  const wave = WAVES_PER_SIDE * (reverse ? 1 - along : along);
  return beats - wave;
}

/** A contractile vacuole's cycle (0 … 1 of its period): filling slowly, emptying fast. Returns its
 * fill 0 … 1 (1 = largest, just before systole). */
export function vacuoleFill(cycle: number): number {
  const p = cycle - Math.floor(cycle);
  const systole = 0.12;
  if (p < 1 - systole) return smoothstep(p / (1 - systole));
  return 1 - smoothstep((p - (1 - systole)) / systole);
}

/** The organelles drawn as separate quads, in texture-frame units (ellipse radii). */
export const ORGANELLES = {
  /** Macronucleus: centred on the kernel (physics), half extents along and across the body. */
  nucleus: { x: 0.02, y: -0.04, hx: 0.3, hy: 0.5 },
  /** The two contractile vacuoles, on the aboral side, a quarter of the length from each end. */
  vacuoles: [
    { x: 0.5, y: -0.36 },
    { x: -0.52, y: -0.34 },
  ],
  /** Largest vacuole radius and its canal rosette's radius, in minor-axis radii. */
  vacuoleRadius: 0.17,
  rosetteRadius: 0.5,
  /** Food vacuoles carried round by cyclosis: a loop through the endoplasm. */
  cyclosis: { rx: 0.55, ry: 0.36, count: 3, radius: 0.13 },
} as const;
