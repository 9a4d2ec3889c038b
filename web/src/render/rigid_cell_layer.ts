// Rigid cells (soft bodies of kind 1) drawn as paramecia (thesis 3.2.1, 4.1.1): one mesh for all
// of them, one draw call. Per cell:
// - the body: a fan from the outline's centroid to the outer satellites pushed out by the
//   satellite radius (Fig. 3.8; along the outline's normal, so slender cells keep round ends),
//   with a Catmull-Rom midpoint between neighbours, texture-mapped by
//   parametric angle onto the body image's ellipse (satellite 0 and n/2 are the long axis' ends),
//   so the image deforms and shrinks with the body;
// - organelles as quads in the body's frame: the macronucleus on the physics kernel (it jiggles
//   inside the body), two contractile vacuoles that fill slowly and empty fast while their canal
//   rosettes do the opposite, and food vacuoles carried round by cyclosis;
// - a fringe of cilia on the outline (two segments each), beating in metachronal waves that run
//   toward the rear, faster when the cell swims; a caudal tuft and longer oral cilia.
// When the core swaps a cell's front to the opposite end (it heads back), the body image
// cross-fades to its half-turned mapping over about half a second, so the anterior end leads
// again; the physical ellipse is symmetric, so only the inclusions move.
// Absorbed cells (stages 2, 3) keep drawing at their scale inside the amoeba, their cilia slowing
// and fading, and pale as they are digested.
import { Container } from './pixi';
import type { StateBuffer } from '../core/state_buffer';
import { Section, SoftBodyKind, SoftBodyWord, Stage, VertexWord } from '../core/state_layout';
import type { Atlas, RegionName } from './atlas';
import { ciliaSites, ORGANELLES, outlineUV, silhouette, TAU, textureAngle, vacuoleFill, type CiliumSite, type EllipseUV, type Orientation } from './paramecium';
import { hash01 } from './rng';
import { white } from './colour';
import { TransmissionMesh } from './transmission_mesh';
import { CILIA_ALPHA, CILIUM_LENGTH, CILIUM_MIN_PX, CILIUM_VERTICES, CILIUM_WIDTH, ciliaTopology, writeCilia } from './cilia_mesh';
import { smooth } from './smooth';

/** Cilia per unit of outline length. */
const CILIA_PER_UNIT = 5.5;
const CILIA_MIN = 24;
const CILIA_MAX = 280;
/** Seconds of the cross-fade when the front swaps ends. */
const TURN_SECONDS = 0.55;
/** Organelle quads per orientation: nucleus, 2 vacuoles, 2 rosettes, cyclosis food vacuoles. */
const QUADS = 1 + 2 + 2 + ORGANELLES.cyclosis.count;
/** Contractile vacuole period, seconds (they alternate). */
const VACUOLE_PERIOD = 5.5;
/** Cyclosis: seconds per round of the food vacuoles. */
const CYCLOSIS_PERIOD = 28;

interface CellLook {
  pass: number;
  variant: number;
  mirrored: boolean;
  /** Cross-fade weight of the half-turned mapping, eased toward the current front. */
  turn: number;
  /** Ciliary beat cycles so far, and the centroid a frame ago (speed sets the beat rate). */
  beats: number;
  lastX: number;
  lastY: number;
  speed: number;
  phase: number;
  sites: [CiliumSite[], CiliumSite[]];
  /** Per site and orientation: where its base sits, as a fraction of the outline radius. */
  bases: [Float32Array, Float32Array];
}

/** Where one cell's vertices lie in the shared mesh (set by the topology pass). */
interface Block {
  record: number;
  look: CellLook;
  n: number;
  /** First vertex of the body sets (A then B), of the cilia, and the cilia count. */
  setA: number;
  setB: number;
  cilia: number;
  ciliaCount: number;
}

const setVertices = (n: number): number => 1 + 2 * n + QUADS * 4;

export interface ViewRect {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export interface RigidCellOptions {
  reducedMotion: boolean;
}

export class RigidCellLayer {
  readonly view = new Container();
  private readonly mesh: TransmissionMesh;
  private readonly looks = new Map<number, CellLook>();
  private blocks: Block[] = [];
  private signature: number | null = null;
  private pass = 0;
  private lastTime = -1;
  /** Scratch: the smoothed outline ring of the cell being written (x, y per point). */
  private ring = new Float32Array(0);
  private readonly orient: [Orientation, Orientation] = [
    { turned: false, mirrored: false },
    { turned: true, mirrored: false },
  ];

  constructor(private readonly atlas: Atlas) {
    this.mesh = new TransmissionMesh(atlas.texture);
    this.view.addChild(this.mesh.mesh);
  }

  /** Writes every rigid cell into the mesh. `time`: simulated seconds; `zoom`: CSS px per unit
   * (cilia keep a visible width); `view`: the world rectangle on screen (cells off it collapse). */
  update(s: StateBuffer, time: number, zoom: number, view: ViewRect, options: RigidCellOptions): void {
    this.ensureTopology(s);
    const dt = this.lastTime < 0 ? 0 : Math.min(0.25, Math.max(0, time - this.lastTime));
    this.lastTime = time;
    if (this.blocks.length === 0) return;
    const widthWorld = Math.max(CILIUM_WIDTH, CILIUM_MIN_PX / zoom);
    const thin = Math.min(1, (CILIUM_WIDTH * zoom) / CILIUM_MIN_PX);
    const ciliaAlpha = CILIA_ALPHA * (0.7 + 0.3 * thin);
    for (const b of this.blocks) this.writeCell(s, b, time, dt, widthWorld, ciliaAlpha, view, options);
    this.mesh.uploadPositions();
    this.mesh.uploadColors();
  }

  private writeCell(
    s: StateBuffer,
    b: Block,
    time: number,
    dt: number,
    ciliumWidth: number,
    ciliaAlpha: number,
    view: ViewRect,
    options: RigidCellOptions,
  ): void {
    const f = s.f32,
      u = s.u32,
      mesh = this.mesh,
      pos = mesh.positions,
      col = mesh.colors;
    const r = s.record(Section.SoftBodies, b.record);
    const first = u[r + SoftBodyWord.firstVertex]!,
      n = b.n,
      m = 2 * n;
    const kx = f[r + SoftBodyWord.kernelX]!,
      ky = f[r + SoftBodyWord.kernelY]!,
      satR = f[r + SoftBodyWord.satelliteRadius]!;
    const halfLength = f[r + SoftBodyWord.restRadius]!;
    const stage = u[r + SoftBodyWord.stage]!,
      scale = f[r + SoftBodyWord.scale]!;
    const look = b.look;
    const setEnd = b.cilia + b.ciliaCount * CILIUM_VERTICES;

    // Off screen: collapse the block (no fill, no cilia arithmetic).
    const margin = halfLength + 2;
    if (kx < view.minX - margin || kx > view.maxX + margin || ky < view.minY - margin || ky > view.maxY + margin) {
      collapse(pos, b.setA, setEnd, kx, ky);
      look.lastX = kx;
      look.lastY = ky;
      return;
    }

    // The outline: satellites pushed out from the kernel, Catmull-Rom midpoints between them.
    if (this.ring.length < m * 2) this.ring = new Float32Array(m * 2);
    const ring = this.ring;
    const vOff = s.record(Section.Vertices, 0),
      vStride = s.stride(Section.Vertices);
    // Pushed out along the outline's normal (from the neighbours), not radially from the kernel:
    // on a slender ellipse a radial push pinches the ends into points.
    let cx = 0,
      cy = 0;
    const w0 = vOff + first * vStride;
    for (let i = 0; i < n; i++) {
      const w = w0 + i * vStride,
        wp = w0 + ((i + n - 1) % n) * vStride,
        wn = w0 + ((i + 1) % n) * vStride;
      const tx = f[wn + VertexWord.x]! - f[wp + VertexWord.x]!,
        ty = f[wn + VertexWord.y]! - f[wp + VertexWord.y]!;
      const out = satR / (Math.hypot(tx, ty) || 1);
      ring[4 * i] = f[w + VertexWord.x]! + ty * out;
      ring[4 * i + 1] = f[w + VertexWord.y]! - tx * out;
      cx += ring[4 * i]!;
      cy += ring[4 * i + 1]!;
    }
    cx /= n;
    cy /= n;
    for (let i = 0; i < n; i++) {
      const a = 4 * ((i + n - 1) % n),
        p = 4 * i,
        c = 4 * ((i + 1) % n),
        d = 4 * ((i + 2) % n);
      ring[p + 2] = (9 * (ring[p]! + ring[c]!) - ring[a]! - ring[d]!) / 16;
      ring[p + 3] = (9 * (ring[p + 1]! + ring[c + 1]!) - ring[a + 1]! - ring[d + 1]!) / 16;
    }
    // The body frame: half the long axis (toward satellite 0) and half the short one (toward n/4).
    const q = m / 4,
      h = m / 2;
    const ax = (ring[0]! - ring[h * 2]!) / 2,
      ay = (ring[1]! - ring[h * 2 + 1]!) / 2;
    const bx = (ring[q * 2]! - ring[3 * q * 2]!) / 2,
      by = (ring[q * 2 + 1]! - ring[3 * q * 2 + 1]!) / 2;
    const bLen = Math.hypot(bx, by) || 1;

    // Motion: speed (eased) sets the beat rate; the front sets which way round the image shows.
    const moved = Math.hypot(cx - look.lastX, cy - look.lastY);
    look.lastX = cx;
    look.lastY = cy;
    if (dt > 0) look.speed += (Math.min(6, moved / dt) - look.speed) * (1 - Math.exp(-dt * 3));
    const inside = stage >= Stage.Absorbed;
    const activity = inside ? 0.25 : stage === Stage.Absorbing ? 0.6 : 1;
    const motion = options.reducedMotion ? 0 : 1;
    const rate = (1.3 + 1.6 * Math.min(1, look.speed / 3)) * activity;
    look.beats += rate * dt * motion;
    const turnedNow = s.softBodyFrontIndex(b.record) !== 0;
    const target = turnedNow ? 1 : 0;
    const step = options.reducedMotion ? 1 : dt / TURN_SECONDS;
    look.turn = look.turn < target ? Math.min(target, look.turn + step) : Math.max(target, look.turn - step);

    // Digestion pales the body; inside a cell the cilia fade.
    const fade = stage === Stage.Consuming ? 0.45 + 0.55 * smooth(0.2, 0.75, scale) : 1;
    const ciliaFade = stage === Stage.Consuming ? 0.25 * smooth(0.3, 0.8, scale) : inside ? 0.45 : 1;

    const wA = (1 - smoothTurn(look.turn)) * fade,
      wB = smoothTurn(look.turn) * fade;
    const orient = this.orient;
    orient[0].mirrored = orient[1].mirrored = look.mirrored;
    for (let o = 0; o < 2; o++) {
      const start = o === 0 ? b.setA : b.setB;
      const weight = o === 0 ? wA : wB;
      if (weight <= 0.002) {
        collapse(pos, start, start + setVertices(n), cx, cy);
        continue;
      }
      const c = white(weight);
      // Fan: centre, then the ring.
      pos[start * 2] = cx;
      pos[start * 2 + 1] = cy;
      col[start] = c;
      for (let k = 0; k < m; k++) {
        const v = start + 1 + k;
        pos[v * 2] = ring[k * 2]!;
        pos[v * 2 + 1] = ring[k * 2 + 1]!;
        col[v] = c;
      }
      // Organelles, in the texture frame of this orientation: x toward the anterior end (ex),
      // y toward the oral side (ey), both in ellipse radii.
      const or = orient[o]!;
      const k = or.turned ? -1 : 1,
        sm = or.mirrored ? -1 : 1;
      const exX = ax * k,
        exY = ay * k,
        eyX = bx * k * sm,
        eyY = by * k * sm;
      let v = start + 1 + m;
      const N = ORGANELLES.nucleus;
      // The macronucleus rides on the kernel.
      v = this.quad(v, kx + exX * N.x + eyX * N.y, ky + exY * N.x + eyY * N.y, exX * N.hx, exY * N.hx, eyX * N.hy, eyY * N.hy, c);
      const exL = Math.hypot(exX, exY) || 1,
        eyL = Math.hypot(eyX, eyY) || 1;
      const ux = exX / exL,
        uy = exY / exL,
        wx = eyX / eyL,
        wy = eyY / eyL;
      for (let j = 0; j < 2; j++) {
        const at = ORGANELLES.vacuoles[j]!;
        const fill = motion ? vacuoleFill(time / VACUOLE_PERIOD + look.phase + j * 0.5) : 0.6;
        const px = cx + exX * at.x + eyX * at.y,
          py = cy + exY * at.x + eyY * at.y;
        const rv = ORGANELLES.vacuoleRadius * bLen * (0.2 + 0.8 * fill);
        v = this.quad(v, px, py, ux * rv, uy * rv, wx * rv, wy * rv, white(weight * (0.35 + 0.65 * fill)));
        const rr = ORGANELLES.rosetteRadius * bLen;
        v = this.quad(v, px, py, ux * rr, uy * rr, wx * rr, wy * rr, white(weight * (0.15 + 0.6 * (1 - fill))));
      }
      const C = ORGANELLES.cyclosis;
      const rf = C.radius * bLen;
      for (let j = 0; j < C.count; j++) {
        const a = (motion ? time / CYCLOSIS_PERIOD : 0) * TAU + look.phase * TAU + (j / C.count) * TAU;
        const fx = C.rx * Math.cos(a) - 0.05,
          fy = C.ry * Math.sin(a);
        v = this.quad(v, cx + exX * fx + eyX * fy, cy + exY * fx + eyY * fy, ux * rf, uy * rf, wx * rf, wy * rf, white(weight * 0.85));
      }
    }

    // Cilia along the silhouette of the orientation that shows most.
    const shown = look.turn >= 0.5 ? 1 : 0;
    const sites = look.sites[shown],
      bases = look.bases[shown];
    const length = CILIUM_LENGTH * scale;
    const ca = white(ciliaAlpha * ciliaFade);
    writeCilia(pos, col, b.cilia, sites, bases, ring, m, cx, cy, length, look.beats + look.phase, ciliumWidth, ca);
  }

  /** Writes a quad centred at (x, y) with half-axes e (image right) and f (image up). */
  private quad(v: number, x: number, y: number, ex: number, ey: number, fx: number, fy: number, c: number): number {
    const pos = this.mesh.positions,
      col = this.mesh.colors;
    // Corners in the order the topology's UVs use: (-e,-f), (+e,-f), (+e,+f), (-e,+f).
    pos[v * 2] = x - ex - fx;
    pos[v * 2 + 1] = y - ey - fy;
    pos[v * 2 + 2] = x + ex - fx;
    pos[v * 2 + 3] = y + ey - fy;
    pos[v * 2 + 4] = x + ex + fx;
    pos[v * 2 + 5] = y + ey + fy;
    pos[v * 2 + 6] = x - ex + fx;
    pos[v * 2 + 7] = y - ey + fy;
    col[v] = col[v + 1] = col[v + 2] = col[v + 3] = c;
    return v + 4;
  }

  /** (Re)builds the mesh when rigid cells appear, vanish or change their satellite counts. */
  private ensureTopology(s: StateBuffer): void {
    const pass = ++this.pass;
    let sig = 0x811c9dc5,
      count = 0;
    for (let i = 0; i < s.softBodyCount; i++) {
      if (s.softBodyKind(i) !== SoftBodyKind.RigidCell) continue;
      count++;
      sig = Math.imul(sig ^ s.softBodyId(i), 16777619);
      sig = Math.imul(sig ^ s.softBodyVertexCount(i), 16777619);
      sig = Math.imul(sig ^ i, 16777619);
    }
    sig = Math.imul(sig ^ count, 16777619);
    if (sig === this.signature) return;
    this.signature = sig;

    const blocks: Block[] = [];
    let verts = 0,
      idx = 0;
    for (let i = 0; i < s.softBodyCount; i++) {
      if (s.softBodyKind(i) !== SoftBodyKind.RigidCell) continue;
      const id = s.softBodyId(i),
        n = s.softBodyVertexCount(i);
      if (n < 8 || n % 2 !== 0) continue; // the core always gives an even ring of at least 8
      const look = this.look(s, i, id, n, pass);
      const ciliaCount = look.sites[0].length;
      const block: Block = { record: i, look, n, setA: verts, setB: verts + setVertices(n), cilia: verts + 2 * setVertices(n), ciliaCount };
      blocks.push(block);
      verts = block.cilia + ciliaCount * CILIUM_VERTICES;
      idx += 2 * (2 * n + QUADS * 2) * 3 + ciliaCount * 4 * 3;
    }
    for (const [id, look] of this.looks) if (look.pass !== pass) this.looks.delete(id);
    this.blocks = blocks;
    const mesh = this.mesh;
    mesh.allocate(verts, idx);
    const uvs = mesh.uvs,
      ind = mesh.indices;
    let t = 0;
    const quadUV = (v: number, name: RegionName): void => {
      const r = this.atlas.uv(name);
      // (-e,-f) is the image's bottom left (v down), then bottom right, top right, top left.
      uvs.set([r.u, r.v + r.h, r.u + r.w, r.v + r.h, r.u + r.w, r.v, r.u, r.v], v * 2);
      ind.set([v, v + 1, v + 2, v, v + 2, v + 3], t);
      t += 6;
    };
    const cil = this.atlas.uv('cilium');
    for (const b of blocks) {
      const m = 2 * b.n;
      const ellipse: EllipseUV = this.atlas.paramecium(b.look.variant);
      for (let o = 0; o < 2; o++) {
        const start = o === 0 ? b.setA : b.setB;
        const or: Orientation = { turned: o === 1, mirrored: b.look.mirrored };
        uvs[start * 2] = ellipse.cu;
        uvs[start * 2 + 1] = ellipse.cv;
        for (let k = 0; k < m; k++) {
          outlineUV((k / m) * TAU, or, ellipse, uvs, (start + 1 + k) * 2);
          ind[t++] = start;
          ind[t++] = start + 1 + k;
          ind[t++] = start + 1 + ((k + 1) % m);
        }
        let v = start + 1 + m;
        quadUV(v, 'nucleus');
        v += 4;
        for (let j = 0; j < 2; j++) {
          quadUV(v, 'vacuole');
          quadUV(v + 4, 'rosette');
          v += 8;
        }
        for (let j = 0; j < ORGANELLES.cyclosis.count; j++, v += 4) quadUV(v, 'foodVacuole');
      }
      t = ciliaTopology(uvs, ind, t, b.cilia, b.ciliaCount, cil);
    }
    mesh.uploadUVs();
    mesh.uploadIndices();
  }

  private look(s: StateBuffer, i: number, id: number, n: number, pass: number): CellLook {
    let look = this.looks.get(id);
    if (!look || look.sites[0].length === 0) {
      // The cell's full-size proportions from its outline now: its aspect sets where cilia sit.
      const halfLength = s.softBodyRestRadius(i) / Math.max(0.05, s.softBodyScale(i));
      const aspect = estimateAspect(s, i, n);
      const b = halfLength * aspect;
      const perimeter = Math.PI * (3 * (halfLength + b) - Math.sqrt((3 * halfLength + b) * (halfLength + 3 * b)));
      const count = Math.max(CILIA_MIN, Math.min(CILIA_MAX, Math.round(perimeter * CILIA_PER_UNIT)));
      const mirrored = hash01(id * 5 + 2) < 0.5;
      const turned = s.softBodyFrontIndex(i) !== 0;
      look = {
        pass,
        variant: hash01(id * 3 + 1) < 0.5 ? 0 : 1,
        mirrored,
        turn: turned ? 1 : 0,
        beats: hash01(id * 11 + 3) * 10,
        lastX: s.softBodyKernelX(i),
        lastY: s.softBodyKernelY(i),
        speed: 0,
        phase: hash01(id * 17 + 9),
        sites: [ciliaSites(count, aspect, { turned: false, mirrored }), ciliaSites(count, aspect, { turned: true, mirrored })],
        bases: [new Float32Array(0), new Float32Array(0)],
      };
      for (let o = 0; o < 2; o++) {
        const or: Orientation = { turned: o === 1, mirrored };
        look.bases[o] = Float32Array.from(look.sites[o]!, (site) => silhouette(textureAngle(site.t, or)) - 0.012);
      }
      this.looks.set(id, look);
    }
    look.pass = pass;
    return look;
  }
}

/** Minor/major axis ratio of a rigid cell's outline (satellite 0 ↔ n/2 against n/4 ↔ 3n/4, plus
 * the satellites' own radius). */
function estimateAspect(s: StateBuffer, i: number, n: number): number {
  const first = s.softBodyFirstVertex(i);
  const d = (a: number, b: number) => Math.hypot(s.vertexX(first + a) - s.vertexX(first + b), s.vertexY(first + a) - s.vertexY(first + b));
  const q = Math.floor(n / 4),
    sr = 2 * s.softBodySatelliteRadius(i);
  // Satellite centres lie inside the outline by a satellite radius at each end.
  const major = d(0, n / 2) + sr,
    minor = (d(q, q + n / 2) + d(q + 1, (q + 1 + n / 2) % n)) / 2 + sr;
  return major > 1e-3 ? Math.min(1, Math.max(0.15, minor / major)) : 0.42;
}

/** Puts vertices [from, to) on one point: nothing of them is drawn. (Its own function, so the
 * per-frame path stays free of branches taken only now and then.) */
function collapse(pos: Float32Array, from: number, to: number, x: number, y: number): void {
  for (let v = from; v < to; v++) {
    pos[v * 2] = x;
    pos[v * 2 + 1] = y;
  }
}

const smoothTurn = (x: number): number => smooth(0, 1, x);
