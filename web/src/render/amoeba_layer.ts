// Amoeboid cells (neutrophils, thesis 3.2.2): the chain outline pushed out by the link radius,
// smoothed and filled translucent with a darker membrane; the interior drawn from the cell's own
// particles (their sizes and tints come from the core) blurred into a continuous cytoplasm, with
// crisp fine granules on top and a lobed nucleus (visual only). The leading edge stays clearer.
import { AlphaFilter, Container, Graphics, Particle, ParticleContainer, Rectangle, Sprite } from 'pixi.js';
import { KawaseBlurFilter } from 'pixi-filters';
import { AMOEBA_FLAG_MOVING, Section, type StateBuffer } from '../core/state_buffer';
import { resizeParticles } from './particle_pool';
import { hash01 } from './rng';
import { granule, softDot } from './textures';

/** Catmull-Rom points inserted per chain link, so the outline reads as a membrane, not a polygon. */
const SUBDIVISIONS = 3;
/** Cytoplasm blur radius in world units (scaled to pixels by the zoom each frame). */
const BLUR_WORLD = 0.55;
const NUCLEUS_LOBES = 4;
/** Lobes differ in size, as in a real segmented nucleus. */
const LOBE_SIZES = [0.85, 1.1, 1, 0.75];
/** Nucleus lobe tint: a slightly cool grey, darker than the cytoplasm. */
const NUCLEUS_TINT = 0xd2ced4;

interface CellLook {
  /** The update pass that last saw this cell. */
  pass: number;
  dirX: number;
  dirY: number;
  /** Nucleus centre, eased so it lags behind the body like a real nucleus. */
  nx: number;
  ny: number;
  lobes: Sprite[];
  strands: Sprite[];
}

export class AmoebaLayer {
  readonly view = new Container();
  private readonly body = new Graphics();
  private readonly membrane = new Graphics();
  private readonly cytoplasm = new Container();
  private readonly dots: ParticleContainer;
  private readonly nuclei = new Container();
  private readonly granules: ParticleContainer;
  private readonly blur = new KawaseBlurFilter({ strength: 4, quality: 3, clamp: false });
  private readonly dotTexture = softDot(64, 0.45);
  private readonly granuleTexture = granule();
  private readonly lobeTexture = softDot(64, 0.75);
  private readonly dotPool: Particle[] = [];
  private readonly granulePool: Particle[] = [];
  private readonly looks = new Map<number, CellLook>();
  private outline: number[] = [];
  private inner: number[] = [];
  private normals = new Float32Array(0);
  private ring = new Float32Array(0);
  private blurPx = 0;
  private pass = 0;
  private readonly lobeXY = new Float32Array(NUCLEUS_LOBES * 2);
  private readonly makeDot = () => new Particle({ texture: this.dotTexture, anchorX: 0.5, anchorY: 0.5 });
  private readonly makeGranule = () => new Particle({ texture: this.granuleTexture, anchorX: 0.5, anchorY: 0.5 });
  /** World-space box around all cells this frame, for the blur's area. */
  private readonly extent = { minX: 0, minY: 0, maxX: 0, maxY: 0 };
  private readonly area = new Rectangle();

  constructor() {
    this.body.blendMode = 'multiply';
    this.dots = new ParticleContainer({ dynamicProperties: { vertex: true, position: true, color: true, rotation: false, uvs: false } });
    this.granules = new ParticleContainer({ dynamicProperties: { vertex: true, position: true, color: true, rotation: false, uvs: false } });
    this.granules.blendMode = 'multiply';
    this.cytoplasm.addChild(this.dots);
    // Blur with normal blending into an offscreen target, then multiply the result onto the
    // scene in a last pass (Kawase's own intermediate passes must not multiply).
    this.cytoplasm.filters = [this.blur, new AlphaFilter({ alpha: 1, blendMode: 'multiply' })];
    // The nucleus sits over the blurred cytoplasm, soft-edged but sharper than it.
    this.view.addChild(this.body, this.cytoplasm, this.nuclei, this.granules, this.membrane);
  }

  update(s: StateBuffer, zoom: number, time: number, dt: number): void {
    const px = Math.min(24, Math.max(1, BLUR_WORLD * zoom));
    if (Math.abs(px - this.blurPx) > 0.25) {
      this.blurPx = px;
      this.blur.strength = px;
    }
    this.body.clear();
    this.membrane.clear();
    const e = this.extent;
    e.minX = e.minY = Infinity;
    e.maxX = e.maxY = -Infinity;
    const n = s.particleCount;
    resizeParticles(this.dots, this.dotPool, n, this.makeDot);
    resizeParticles(this.granules, this.granulePool, n, this.makeGranule);
    const pass = ++this.pass;
    for (let a = 0; a < s.amoebaCount; a++) {
      const look = this.look(s.amoebaId(a), s, a);
      look.pass = pass;
      this.drawCell(s, a, look, time, dt);
    }
    // Particle containers have no bounds of their own; the blur needs the area it covers.
    const pad = 3;
    const a = this.area, any = Number.isFinite(e.minX);
    a.x = any ? e.minX - pad : 0;
    a.y = any ? e.minY - pad : 0;
    a.width = any ? e.maxX - e.minX + 2 * pad : 0;
    a.height = any ? e.maxY - e.minY + 2 * pad : 0;
    this.cytoplasm.boundsArea = a;
    for (const [id, look] of this.looks) {
      if (look.pass === pass) continue; // the cell is gone (eaten, destroyed)
      for (const sp of [...look.lobes, ...look.strands]) sp.destroy();
      this.looks.delete(id);
    }
  }

  private look(id: number, s: StateBuffer, a: number): CellLook {
    let look = this.looks.get(id);
    if (!look) {
      const make = () => {
        const sp = new Sprite(this.lobeTexture);
        sp.anchor.set(0.5);
        sp.tint = NUCLEUS_TINT;
        sp.blendMode = 'multiply';
        this.nuclei.addChild(sp);
        return sp;
      };
      look = {
        pass: 0,
        dirX: 1,
        dirY: 0,
        nx: s.amoebaCentroidX(a),
        ny: s.amoebaCentroidY(a),
        lobes: Array.from({ length: NUCLEUS_LOBES }, make),
        strands: Array.from({ length: NUCLEUS_LOBES - 1 }, make),
      };
      this.looks.set(id, look);
    }
    return look;
  }

  private drawCell(s: StateBuffer, a: number, look: CellLook, time: number, dt: number): void {
    const f = s.f32;
    const cx = s.amoebaCentroidX(a), cy = s.amoebaCentroidY(a);
    const radius = Math.sqrt(Math.max(1, s.amoebaArea(a)) / Math.PI);

    // Heading: toward the goal while crawling, eased so the clear front does not flicker.
    if (s.amoebaFlags(a) & AMOEBA_FLAG_MOVING) {
      const gx = s.amoebaGoalX(a) - cx, gy = s.amoebaGoalY(a) - cy;
      const len = Math.hypot(gx, gy);
      if (len > 1e-3) {
        const k = 1 - Math.exp(-dt * 3);
        look.dirX += (gx / len - look.dirX) * k;
        look.dirY += (gy / len - look.dirY) * k;
      }
    }
    const dl = Math.hypot(look.dirX, look.dirY) || 1;
    const dx = look.dirX / dl, dy = look.dirY / dl;

    this.drawOutline(s, a);

    // Particles: soft dots (blurred into cytoplasm) and crisp granules, both fading at the front.
    const first = s.amoebaFirstParticle(a), count = s.amoebaParticleCount(a);
    const invR = 1 / radius;
    for (let i = first; i < first + count; i++) {
      const r = s.record(Section.Particles, i);
      const x = f[r]!, y = f[r + 1]!, pr = f[r + 2]!, tint = s.u32[r + 3]!;
      const along = ((x - cx) * dx + (y - cy) * dy) * invR;
      const front = smooth(0.2, 0.85, along);
      const red = tint & 0xff, green = (tint >>> 8) & 0xff, blue = (tint >>> 16) & 0xff;
      const lum = (red + green + blue) / 765;
      const dot = this.dotPool[i]!;
      dot.x = x;
      dot.y = y;
      dot.scaleX = dot.scaleY = (pr * 3.2) / 64;
      dot.color = packColor(tint, 0.8 - 0.7 * front);
      // A fixed per-particle offset breaks up the lattice LiquidFun fills a cell with.
      const g = this.granulePool[i]!;
      g.x = x + (hash01(i * 2 + 1) - 0.5) * pr * 1.6;
      g.y = y + (hash01(i * 2 + 2) - 0.5) * pr * 1.6;
      g.scaleX = g.scaleY = (pr * (lum < 0.6 ? 0.9 : 0.75)) / 32;
      g.color = packColor(tint, (lum < 0.6 ? 0.7 : 0.5) * (1 - 0.9 * front));
    }

    this.drawNucleus(look, cx, cy, dx, dy, radius, time, dt);
  }

  /** Outline = chain centres pushed out along the local normal by the link radius, then smoothed. */
  private drawOutline(s: StateBuffer, a: number): void {
    const f = s.f32;
    const n = s.amoebaVertexCount(a);
    if (n < 3) return;
    const first = s.amoebaFirstVertex(a), lr = s.amoebaLinkRadius(a);
    if (this.normals.length < n * 2) this.normals = new Float32Array(n * 2);
    const vx = (i: number) => f[s.record(Section.Vertices, first + ((i + n) % n))]!;
    const vy = (i: number) => f[s.record(Section.Vertices, first + ((i + n) % n)) + 1]!;
    const pts = this.outline, inner = this.inner;
    pts.length = inner.length = 0;
    if (this.ring.length < n * 2) this.ring = new Float32Array(n * 2);
    const ring = this.ring;
    for (let i = 0; i < n; i++) {
      // Counter-clockwise chain: the outward normal is the tangent turned clockwise.
      const tx = vx(i + 1) - vx(i - 1), ty = vy(i + 1) - vy(i - 1);
      const tl = Math.hypot(tx, ty) || 1;
      const nx = ty / tl, ny = -tx / tl;
      this.normals[i * 2] = nx;
      this.normals[i * 2 + 1] = ny;
      ring[i * 2] = vx(i) + nx * lr;
      ring[i * 2 + 1] = vy(i) + ny * lr;
    }
    catmullRom(ring, n, SUBDIVISIONS, pts);
    const e = this.extent;
    for (let i = 0; i < pts.length; i += 2) {
      e.minX = Math.min(e.minX, pts[i]!);
      e.maxX = Math.max(e.maxX, pts[i]!);
      e.minY = Math.min(e.minY, pts[i + 1]!);
      e.maxY = Math.max(e.maxY, pts[i + 1]!);
    }
    for (let i = 0; i < n; i++) {
      ring[i * 2]! -= this.normals[i * 2]! * lr * 0.45;
      ring[i * 2 + 1]! -= this.normals[i * 2 + 1]! * lr * 0.45;
    }
    catmullRom(ring, n, SUBDIVISIONS, inner);
    // Body: faint grey fill, a soft halo and a crisp dark membrane line (all multiplied).
    this.body
      .poly(pts, true)
      .fill({ color: 0xe9e7e2, alpha: 1 })
      // Two overlapping translucent strokes approximate a soft, out-of-focus halo.
      .stroke({ width: lr * 1.2, color: 0xc2bcb2, alpha: 0.22 })
      .poly(pts, true)
      .stroke({ width: lr * 0.7, color: 0xc2bcb2, alpha: 0.25 })
      .poly(pts, true)
      .stroke({ width: lr * 0.24, color: 0x6e6860, alpha: 0.6 });
    // The refractive bright line just inside the membrane.
    this.membrane.poly(inner, true).stroke({ width: lr * 0.3, color: 0xfffdf6, alpha: 0.35 });
  }

  /** A segmented nucleus: lobes on an arc behind the centre joined by thin strands, slowly writhing. */
  private drawNucleus(look: CellLook, cx: number, cy: number, dx: number, dy: number, radius: number, time: number, dt: number): void {
    const k = 1 - Math.exp(-dt * 1.5);
    look.nx += (cx - dx * radius * 0.18 - look.nx) * k;
    look.ny += (cy - dy * radius * 0.18 - look.ny) * k;
    const px = -dy, py = dx; // across the heading
    const span = radius * 0.62, lobeR = radius * 0.15;
    const pos = this.lobeXY;
    for (let i = 0; i < NUCLEUS_LOBES; i++) {
      const t = i / (NUCLEUS_LOBES - 1) - 0.5; // -0.5..0.5 across
      // A C-shaped arc opening toward the front, writhing slowly.
      const bend = -(t * t) * radius * 0.9 + Math.sin(time * 0.7 + i * 1.9) * radius * 0.06;
      const x = look.nx + px * t * span * 1.6 + dx * bend;
      const y = look.ny + py * t * span * 1.6 + dy * bend;
      pos[i * 2] = x;
      pos[i * 2 + 1] = y;
      const lobe = look.lobes[i]!;
      lobe.position.set(x, y);
      const wob = 1 + 0.12 * Math.sin(time * 0.9 + i * 2.3);
      const size = LOBE_SIZES[i % LOBE_SIZES.length]!;
      lobe.width = lobeR * 2.2 * wob * size;
      lobe.height = (lobeR * 2.7 * size) / wob;
      lobe.rotation = Math.atan2(py, px) + Math.sin(time * 0.5 + i) * 0.4;
      lobe.alpha = 0.9;
    }
    for (let i = 0; i < NUCLEUS_LOBES - 1; i++) {
      const st = look.strands[i]!;
      st.position.set((pos[i * 2]! + pos[i * 2 + 2]!) / 2, (pos[i * 2 + 1]! + pos[i * 2 + 3]!) / 2);
      st.width = st.height = lobeR * 0.6;
      st.alpha = 0.6;
    }
  }
}

const smooth = (e0: number, e1: number, x: number): number => {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
};

/** The buffer's tint is RGBA bytes r, g, b, a in memory order, which is Pixi's particle colour
 * layout (ABGR as a little-endian u32); only the alpha byte is replaced. */
function packColor(tint: number, alpha: number): number {
  return ((tint & 0xffffff) | (Math.round(Math.max(0, Math.min(1, alpha)) * 255) << 24)) >>> 0;
}

/** Closed uniform Catmull-Rom through `n` points of `ring`, `sub` samples per span, into `out`. */
function catmullRom(ring: Float32Array, n: number, sub: number, out: number[]): void {
  for (let i = 0; i < n; i++) {
    const i0 = ((i - 1 + n) % n) * 2, i1 = i * 2, i2 = ((i + 1) % n) * 2, i3 = ((i + 2) % n) * 2;
    for (let s = 0; s < sub; s++) {
      const t = s / sub, t2 = t * t, t3 = t2 * t;
      for (let c = 0; c < 2; c++) {
        const p0 = ring[i0 + c]!, p1 = ring[i1 + c]!, p2 = ring[i2 + c]!, p3 = ring[i3 + c]!;
        out.push(0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (-p0 + 3 * p1 - 3 * p2 + p3) * t3));
      }
    }
  }
}
