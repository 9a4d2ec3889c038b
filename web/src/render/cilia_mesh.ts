// The paramecium's cilia in the rigid cell mesh (rigid_cell_layer.ts): each a strip of three
// vertex pairs (base, bend, tip) along the silhouette, posed each frame from a table of the beat
// (paramecium.ts gives the sites, the beat and its waves).
import { beatPhase, ciliumPose, TAU, type CiliumSite } from './paramecium';

/** Cilium length (world units at full scale) and the thinnest it is drawn, in CSS pixels. */
export const CILIUM_LENGTH = 0.42;
export const CILIUM_WIDTH = 0.07;
export const CILIUM_MIN_PX = 1.4;
export const CILIA_ALPHA = 0.3;
/** The beat as a table over one cycle: cos and sin of the base segment's angle and of the tip's
 * (base angle plus bend), so a frame's cilia cost no trigonometry. */
const POSE_STEPS = 128;
const POSES = (() => {
  const out = new Float32Array(POSE_STEPS * 4);
  const pose = { angle: 0, bend: 0 };
  for (let i = 0; i < POSE_STEPS; i++) {
    ciliumPose(i / POSE_STEPS, pose);
    out[i * 4] = Math.cos(pose.angle);
    out[i * 4 + 1] = Math.sin(pose.angle);
    out[i * 4 + 2] = Math.cos(pose.angle + pose.bend);
    out[i * 4 + 3] = Math.sin(pose.angle + pose.bend);
  }
  return out;
})();

/** Vertices a cilium takes in the mesh. */
export const CILIUM_VERTICES = 6;

/** Writes the cilia at `sites` (their bases at fraction `bases` of the outline radius from the
 * centre) into the mesh from vertex `v`, on the smoothed outline `ring` of `m` points round
 * (cx, cy): `length` world units long, `beats` cycles of the beat so far, `ciliumWidth` world units
 * wide, in colour `ca`. */
export function writeCilia(
  pos: Float32Array,
  col: Uint32Array,
  v: number,
  sites: readonly CiliumSite[],
  bases: Float32Array,
  ring: Float32Array,
  m: number,
  cx: number,
  cy: number,
  length: number,
  beats: number,
  ciliumWidth: number,
  ca: number,
): void {
  for (let j = 0; j < sites.length; j++) {
    const site = sites[j]!;
    const kf = (site.t / TAU) * m;
    const k0 = Math.floor(kf) % m,
      k1 = (k0 + 1) % m,
      fr = kf - Math.floor(kf);
    const x0 = ring[k0 * 2]!,
      y0 = ring[k0 * 2 + 1]!,
      x1 = ring[k1 * 2]!,
      y1 = ring[k1 * 2 + 1]!;
    let tx = x1 - x0,
      ty = y1 - y0;
    const tl = Math.hypot(tx, ty) || 1;
    tx /= tl;
    ty /= tl;
    const nx = ty,
      ny = -tx; // outward: the counter-clockwise tangent turned clockwise
    const rx = tx * site.rear,
      ry = ty * site.rear;
    const sil = bases[j]!;
    const px = x0 + (x1 - x0) * fr,
      py = y0 + (y1 - y0) * fr;
    const baseX = cx + (px - cx) * sil,
      baseY = cy + (py - cy) * sil;
    const phase = beatPhase(site.along, beats, false);
    const q = (((Math.floor((phase - Math.floor(phase)) * POSE_STEPS) % POSE_STEPS) + POSE_STEPS) % POSE_STEPS) * 4;
    const len = length * site.length;
    const c1 = POSES[q]!,
      s1 = POSES[q + 1]!,
      c2 = POSES[q + 2]!,
      s2 = POSES[q + 3]!;
    const d1x = nx * c1 + rx * s1,
      d1y = ny * c1 + ry * s1;
    const d2x = nx * c2 + rx * s2,
      d2y = ny * c2 + ry * s2;
    const midX = baseX + d1x * len * 0.55,
      midY = baseY + d1y * len * 0.55;
    const tipX = midX + d2x * len * 0.45,
      tipY = midY + d2y * len * 0.45;
    const hw = ciliumWidth / 2;
    // Three pairs of vertices across the cilium: base, bend, tip (narrower).
    const o = v * 2;
    let sx = -d1y * hw,
      sy = d1x * hw;
    pos[o] = baseX - sx;
    pos[o + 1] = baseY - sy;
    pos[o + 2] = baseX + sx;
    pos[o + 3] = baseY + sy;
    sx = -(d1y + d2y) * 0.5 * hw;
    sy = (d1x + d2x) * 0.5 * hw;
    pos[o + 4] = midX - sx;
    pos[o + 5] = midY - sy;
    pos[o + 6] = midX + sx;
    pos[o + 7] = midY + sy;
    sx = -d2y * hw * 0.6;
    sy = d2x * hw * 0.6;
    pos[o + 8] = tipX - sx;
    pos[o + 9] = tipY - sy;
    pos[o + 10] = tipX + sx;
    pos[o + 11] = tipY + sy;
    col[v] = col[v + 1] = col[v + 2] = col[v + 3] = col[v + 4] = col[v + 5] = ca;
    v += 6;
  }
}

/** The UVs and indices of `count` cilia from vertex `first`, their triangles from index `t`
 * (`cil`: the atlas region of one); returns the next index. */
export function ciliaTopology(
  uvs: Float32Array,
  ind: Uint32Array,
  t: number,
  first: number,
  count: number,
  cil: { u: number; v: number; w: number; h: number },
): number {
  for (let j = 0; j < count; j++) {
    const v = first + j * CILIUM_VERTICES;
    const us = [cil.u, cil.u + cil.w];
    const vs = [cil.v + cil.h, cil.v + cil.h * 0.45, cil.v];
    for (let p = 0; p < 3; p++) {
      uvs[(v + 2 * p) * 2] = us[0]!;
      uvs[(v + 2 * p) * 2 + 1] = vs[p]!;
      uvs[(v + 2 * p + 1) * 2] = us[1]!;
      uvs[(v + 2 * p + 1) * 2 + 1] = vs[p]!;
    }
    for (let p = 0; p < 2; p++) {
      const a = v + 2 * p;
      ind.set([a, a + 1, a + 3, a, a + 3, a + 2], t);
      t += 6;
    }
  }
  return t;
}
