// Platelets (red blood cells, thesis 3.2.1): every platelet is a fan of triangles around its
// kernel, one vertex per outer satellite pushed outward by the satellite radius (Fig. 3.8), mapped
// onto the inscribed circle of a square texture. Between two satellites one more vertex sits on a
// Catmull-Rom curve through them, so a squeezed platelet bends smoothly instead of showing a
// zigzag of chords; where a squeezed platelet's satellites still make a pointed corner, the corner
// is rounded (rim.ts `roundCorners`; a round platelet is left exactly as it is). All platelets share one geometry and the atlas, so they cost one draw call.
// The fan's centre is the (mobile) kernel and maps to the texture's pale centre, so the central
// pallor follows the kernel as it moves.
import { Container } from './pixi';
import type { StateBuffer } from '../core/state_buffer';
import { Section, SoftBodyKind, SoftBodyWord, VertexWord } from '../core/state_layout';
import type { Atlas } from './atlas';
import { roundCorners, selfCrossings, sharpestTurn as sharpestTurnOf } from './rim';
import { hash01 } from './rng';
import { white } from './colour';
import { TransmissionMesh } from './transmission_mesh';

/** How far the outline's push-out varies around a platelet, as a fraction of the satellite radius:
 * the thesis (4.1.1) found perfectly round platelets too regular. */
const IRREGULARITY = 0.45;
/** A drawn outline point turning more than this (degrees) is a pointed corner (a squeezed cell's
 * satellites can make one) and is rounded; a round platelet's points turn 360 / (2 × satellites). */
const CORNER_LIMIT = 20;
/** Passes of rounding at most (each stops early once no point turns past the limit): three left a
 * tightly squeezed cell's corner at about 35°; eight bring every squeezed cell seen under 30°. */
const CORNER_PASSES = 8;

export class PlateletLayer {
  readonly view = new Container();
  private readonly mesh: TransmissionMesh;
  /** Per vertex: the push-out factor that makes each platelet slightly irregular. */
  private push = new Float32Array(0);
  /** Soft-body record index of each drawn platelet; rebuilt when the topology changes. */
  private records: number[] = [];
  private signature: number | null = null;
  /** Per platelet: satellites 0 and n/2 as last drawn (raw), to skip unmoved platelets. */
  private last = new Float32Array(0);
  private scratch = new Float64Array(0);
  /** Outline vertices of each drawn platelet (after its centre vertex), in mesh order. */
  private outlineSizes: number[] = [];

  constructor(private readonly atlas: Atlas) {
    this.mesh = new TransmissionMesh(atlas.texture);
    this.view.addChild(this.mesh.mesh);
  }

  update(s: StateBuffer): void {
    const rebuilt = this.ensureTopology(s);
    const f = s.f32,
      u = s.u32,
      pos = this.mesh.positions,
      push = this.push;
    const vOff = s.record(Section.Vertices, 0),
      vStride = s.stride(Section.Vertices);
    // Resting platelets sleep in the physics and do not move: only the vertex range that changed
    // goes to the GPU.
    let lo = rebuilt ? 0 : Infinity,
      hi = rebuilt ? pos.length / 2 : -1;
    let p = 0;
    for (let k = 0; k < this.records.length; k++) {
      const r = s.record(Section.SoftBodies, this.records[k]!);
      const first = u[r + SoftBodyWord.firstVertex]!,
        n = u[r + SoftBodyWord.vertexCount]!;
      const kx = f[r + SoftBodyWord.kernelX]!,
        ky = f[r + SoftBodyWord.kernelY]!,
        satR = f[r + SoftBodyWord.satelliteRadius]!;
      const start = p;
      const end = p + 1 + 2 * n;
      // Unmoved: its kernel and two opposite satellites are bit for bit where they were (exact
      // for sleeping bodies; an awake body never keeps all three still).
      const w0 = vOff + first * vStride,
        wh = vOff + (first + (n >> 1)) * vStride,
        last = this.last;
      if (
        !rebuilt &&
        pos[p * 2] === kx &&
        pos[p * 2 + 1] === ky &&
        last[k * 4] === f[w0 + VertexWord.x] &&
        last[k * 4 + 1] === f[w0 + VertexWord.y] &&
        last[k * 4 + 2] === f[wh + VertexWord.x] &&
        last[k * 4 + 3] === f[wh + VertexWord.y]
      ) {
        p = end;
        continue;
      }
      last[k * 4] = f[w0 + VertexWord.x]!;
      last[k * 4 + 1] = f[w0 + VertexWord.y]!;
      last[k * 4 + 2] = f[wh + VertexWord.x]!;
      last[k * 4 + 3] = f[wh + VertexWord.y]!;
      if (start < lo) lo = start;
      if (end > hi) hi = end;
      pos[p * 2] = kx;
      pos[p * 2 + 1] = ky;
      const ring = p + 1; // satellites at ring + 2i, midpoints at ring + 2i + 1
      for (let i = 0; i < n; i++) {
        const w = vOff + (first + i) * vStride,
          q = ring + 2 * i;
        const x = f[w + VertexWord.x]!,
          y = f[w + VertexWord.y]!;
        const dx = x - kx,
          dy = y - ky;
        const out = (satR * push[q]!) / (Math.hypot(dx, dy) || 1);
        pos[q * 2] = x + dx * out;
        pos[q * 2 + 1] = y + dy * out;
      }
      for (let i = 0; i < n; i++) {
        const a = ring + 2 * ((i + n - 1) % n),
          b = ring + 2 * i,
          c = ring + 2 * ((i + 1) % n),
          d = ring + 2 * ((i + 2) % n);
        const m = b + 1;
        pos[m * 2] = (9 * (pos[b * 2]! + pos[c * 2]!) - pos[a * 2]! - pos[d * 2]!) / 16;
        pos[m * 2 + 1] = (9 * (pos[b * 2 + 1]! + pos[c * 2 + 1]!) - pos[a * 2 + 1]! - pos[d * 2 + 1]!) / 16;
      }
      this.roundOutline(pos, ring, 2 * n);
      p = end;
    }
    if (hi > lo) this.mesh.uploadPositions(lo, hi);
  }

  /** Rounds the pointed corners of the `m` outline vertices from `first` (rim.ts). */
  private roundOutline(pos: Float32Array, first: number, m: number): void {
    if (this.scratch.length < m * 2) this.scratch = new Float64Array(m * 2);
    roundCorners(pos.subarray(first * 2, (first + m) * 2), m, CORNER_LIMIT, CORNER_PASSES, this.scratch);
  }

  /** Platelets the last upload drew whose outline crosses itself or whose fan from the kernel
   * turns over (a triangle wound clockwise: the outline is not star-shaped about the kernel, and
   * the fan overlaps itself, drawn darker as a tab), and how many it drew. O(outline²) each: for
   * the inspection API. */
  rimReport(): { platelets: number; folded: number; sharpestTurn: number } {
    const pos = this.mesh.positions;
    let p = 0,
      folded = 0,
      sharpestTurn = 0;
    for (const m of this.outlineSizes) {
      const kx = pos[p * 2]!,
        ky = pos[p * 2 + 1]!;
      let turned = false;
      for (let k = 0; k < m && !turned; k++) {
        const a = (p + 1 + k) * 2,
          b = (p + 1 + ((k + 1) % m)) * 2;
        turned = (pos[a]! - kx) * (pos[b + 1]! - ky) - (pos[a + 1]! - ky) * (pos[b]! - kx) < 0;
      }
      const outline = pos.subarray((p + 1) * 2, (p + 1 + m) * 2);
      if (turned || selfCrossings(outline, m) > 0) folded++;
      sharpestTurn = Math.max(sharpestTurn, sharpestTurnOf(outline, m));
      p += 1 + m;
    }
    return { platelets: this.outlineSizes.length, folded, sharpestTurn };
  }

  /** (Re)builds the shared geometry when platelets or their satellite counts change; returns
   * whether it did. */
  private ensureTopology(s: StateBuffer): boolean {
    // A hash of ids and vertex counts, so the per-frame check allocates nothing.
    let sig = 0x811c9dc5,
      m = 0;
    for (let i = 0; i < s.softBodyCount; i++) {
      if (s.softBodyKind(i) !== SoftBodyKind.Platelet) continue;
      this.records[m++] = i;
      sig = Math.imul(sig ^ s.softBodyId(i), 16777619);
      sig = Math.imul(sig ^ s.softBodyVertexCount(i), 16777619);
    }
    this.records.length = m;
    sig = Math.imul(sig ^ m, 16777619);
    if (sig === this.signature) return false;
    this.signature = sig;
    this.last = new Float32Array(this.records.length * 4);
    this.outlineSizes = this.records.map((i) => 2 * s.softBodyVertexCount(i));

    let verts = 0,
      tris = 0;
    for (const i of this.records) {
      verts += 2 * s.softBodyVertexCount(i) + 1;
      tris += 2 * s.softBodyVertexCount(i);
    }
    const mesh = this.mesh;
    mesh.allocate(verts, tris * 3);
    this.push = new Float32Array(verts);
    const uvs = mesh.uvs,
      indices = mesh.indices;
    mesh.colors.fill(white(1));
    const region = this.atlas.uv('platelets');
    let v = 0,
      t = 0;
    for (const i of this.records) {
      const id = s.softBodyId(i),
        n = s.softBodyVertexCount(i);
      const cell = Math.floor(hash01(id) * 4);
      const ru = region.w / 4,
        rv = region.h / 4; // each variant fills a quarter of the region
      const cu = region.u + ru * (1 + 2 * (cell % 2)),
        cv = region.v + rv * (1 + 2 * Math.floor(cell / 2));
      const phase2 = hash01(id * 7 + 1) * Math.PI * 2,
        phase3 = hash01(id * 13 + 5) * Math.PI * 2;
      const centre = v;
      uvs[v * 2] = cu;
      uvs[v * 2 + 1] = cv;
      v++;
      const m = 2 * n; // outer vertices: satellites and the midpoints between them
      for (let k = 0; k < m; k++, v++) {
        // Outer vertex k (even k: a satellite) sits at texture angle 2πk/m, counter-clockwise;
        // texture v runs downward.
        const a = (k / m) * Math.PI * 2;
        uvs[v * 2] = cu + ru * Math.cos(a);
        uvs[v * 2 + 1] = cv - rv * Math.sin(a);
        this.push[v] = 1 + IRREGULARITY * (0.6 * Math.sin(2 * a + phase2) + 0.4 * Math.sin(3 * a + phase3));
        indices[t++] = centre;
        indices[t++] = centre + 1 + k;
        indices[t++] = centre + 1 + ((k + 1) % m);
      }
    }
    mesh.uploadUVs();
    mesh.uploadColors();
    mesh.uploadIndices();
    return true;
  }
}
