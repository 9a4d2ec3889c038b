// Amoeboid cells (neutrophils, thesis 3.2.2): the chain centres low-passed (folds a few links wide
// drawn smooth, area kept) and smoothed, offset outward by the
// link radius with every fold cut (rim.ts, so the rim stays simple at any bend), and drawn as one
// mesh (multiplied): a band across the outline carrying the soft halo, the dark membrane line and
// the refractive bright line just inside it (one texture profile), and the body's fill,
// triangulated by ear clipping inside the band. The interior is drawn from the
// cell's own particles (sizes and tints chosen in cytoplasm.ts from their ids and generations) as Gaussian splats multiplied on: their
// absorbances add, so they read as one continuous, blurred cytoplasm without a filter pass, and
// particles of another tint (grown by consumption) keep it. Over them crisp fine granules and a
// lobed nucleus (visual only). Particles toward the heading fade, so the leading edge stays clear.
import { Container } from './pixi';
import earcut from 'earcut';
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag, ParticleWord, Section, VertexWord } from '../core/state_layout';
import type { Atlas } from './atlas';
import { BAND_INSIDE, BAND_OUTSIDE } from './membrane';
import type { ParticleBatch } from './particle_batch';
import { hash01 } from './rng';
import { boosted, packColor, white } from './colour';
import { particleSizeFactor, particleTint } from './cytoplasm';
import { applyRipples, Ripples, ripplesOn } from './membrane_ripple';
import { LOW_PASS_PASSES, lowPassClosed, normalsClosed, offsetClosed, selfCrossings, sharpestTurn, smoothClosed } from './rim';
import { TransmissionMesh } from './transmission_mesh';
import { SegmentedNucleus } from './amoeba_nucleus';
import { orient, stillValid } from './kept_triangulation';
import { smooth } from './smooth';

/** Catmull-Rom points inserted per chain link, so the outline reads as a membrane, not a polygon. */
const SUBDIVISIONS = 3;
/** Splat radius per drawn particle radius, and its peak opacity in the body. */
const SPLAT_SCALE = 3.2;
const SPLAT_ALPHA = 0.3;
/** Radius of the crisp dots drawn when the blur effect is off, per drawn particle radius. */
const DOT_SCALE = 1.05;

interface CellLook {
  pass: number;
  /** The fill's last triangulation (edge point indices), kept while it stays valid. */
  tris: Uint32Array;
  triCount: number;
  dirX: number;
  dirY: number;
  /** Nucleus centre, eased so it lags behind the body like a real nucleus. */
  nx: number;
  ny: number;
}

export interface AmoebaOptions {
  /** Soft, blended cytoplasm (splats) rather than crisp dots. */
  blur: boolean;
  reducedMotion: boolean;
  /** The membrane ripple on contact (membrane_ripple.ts): off with the juice effects off. */
  juice: boolean;
}

/** What the last frame drew of the amoeba rims (window.phago.snapshot().rims). */
export interface RimReport {
  cells: number;
  points: number;
  /** Crossings within the drawn curves (the band's outer edge, the membrane line, the fill's
   * edge), summed over cells: 0 when every rim is a simple curve. */
  crossings: number;
  /** The sharpest turn of any cell's chain of link centres, degrees. */
  sharpestChainTurn: number;
  /** Red cells (platelet layer) drawn, and how many of them are drawn folded: an outline that
   * crosses itself or a fan from the kernel that turns over. */
  platelets: number;
  plateletFolds: number;
  /** The sharpest turn of any red cell's drawn outline, degrees (a pointed corner turns sharply). */
  plateletSharpestTurn: number;
}

export class AmoebaLayer {
  readonly view = new Container();
  private readonly mesh: TransmissionMesh;
  private readonly looks = new Map<number, CellLook>();
  private ring = new Float64Array(0);
  private ringScratch = new Float64Array(0);
  private curve = new Float64Array(0);
  private normals = new Float64Array(0);
  private edge = new Float64Array(0);
  private flat = new Float64Array(0);
  /** Per cell drawn last frame: its first band vertex and point count. */
  private readonly drawn: number[] = [];
  /** One cell's particle tints and drawn radii this frame (scratch). */
  private tints = new Uint32Array(0);
  private sizes = new Float32Array(0);
  private pass = 0;
  private readonly ripples = new Ripples();
  private arc = new Float64Array(0);
  private lastEvents = -1;
  private blur = true;
  private readonly nucleus = new SegmentedNucleus();
  private readonly bandU0: number;
  private readonly bandU1: number;
  private readonly bandULine: number;
  private readonly bandV: number;

  constructor(private readonly atlas: Atlas) {
    this.mesh = new TransmissionMesh(atlas.texture);
    this.view.addChild(this.mesh.mesh);
    const r = atlas.uv('membrane'),
      texel = 1 / atlas.texture.source.width;
    this.bandU0 = r.u + texel * 0.5;
    this.bandU1 = r.u + r.w - texel * 0.5;
    this.bandV = r.v + r.h / 2;
    this.bandULine = this.bandU0 + ((this.bandU1 - this.bandU0) * BAND_OUTSIDE) / (BAND_OUTSIDE + BAND_INSIDE);
  }

  /** Takes one step's contacts (the loop calls it after every step): each starts a ripple on its
   * cell's outline; with `on` false (effects off or reduced motion) none start. */
  takeEvents(s: StateBuffer, on: boolean): void {
    if (!on || s.frame === this.lastEvents) return;
    this.lastEvents = s.frame;
    for (let i = 0; i < s.eventCount; i++) {
      if (ripplesOn(s.eventType(i))) this.ripples.add(s.eventCell(i), { x: s.eventX(i), y: s.eventY(i), start: s.time });
    }
  }

  /** `cytoplasm`: a stable batch for splats and granules; `batch`: the dynamic one (nucleus). */
  update(s: StateBuffer, cytoplasm: ParticleBatch, batch: ParticleBatch, time: number, dt: number, options: AmoebaOptions): void {
    if (options.blur !== this.blur) {
      this.blur = options.blur;
      cytoplasm.markChanged();
    }
    const pass = ++this.pass;
    const ripple = options.juice && !options.reducedMotion;
    if (ripple) this.ripples.prune(time);
    else this.ripples.clear();
    // Outline points of all cells this frame, to size the mesh.
    let points = 0,
      cells = 0;
    for (let a = 0; a < s.amoebaCount; a++) {
      const n = s.amoebaVertexCount(a);
      if (n >= 3) {
        points += n * SUBDIVISIONS;
        cells++;
      }
    }
    const mesh = this.mesh;
    // Per point three band vertices (the band's outer edge, the membrane line, the inner edge),
    // then per cell a centre, after all points. Indices: the band (4 triangles per point) and the
    // fill (a fan of one triangle per point, or fewer ear-clipped ones padded with degenerate
    // triangles).
    if (mesh.allocate(points * 3 + cells, points * 15)) {
      mesh.colors.fill(white(1));
      const us = [this.bandU0, this.bandULine, this.bandU1];
      for (let v = 0; v < mesh.vertexCount; v++) {
        mesh.uvs[v * 2] = v < points * 3 ? us[v % 3]! : this.bandU1;
        mesh.uvs[v * 2 + 1] = this.bandV;
      }
      mesh.uploadUVs();
      mesh.uploadColors();
    }
    let vertex = 0,
      centre = points * 3,
      index = 0;
    this.drawn.length = 0;
    for (let a = 0; a < s.amoebaCount; a++) {
      const look = this.look(s.amoebaId(a), s, a);
      look.pass = pass;
      const m = this.drawOutline(s, a, look, vertex, centre, index, ripple ? time : NaN);
      if (m > 0) {
        this.drawn.push(vertex, m);
        vertex += m * 3;
        centre++;
      }
      index += m * 15;
      this.drawInterior(s, a, look, cytoplasm, batch, time, dt, options);
    }
    mesh.indices.fill(0, index);
    if (points > 0) {
      mesh.uploadPositions();
      mesh.uploadIndices();
    }
    for (const [id, look] of this.looks) if (look.pass !== pass) this.looks.delete(id); // eaten, destroyed
  }

  /** The rims the last frame drew, checked for crossings (O(points²): for inspection only), and
   * the sharpest bend of the chains they were drawn from (`s`: the state that frame drew). */
  rimReport(s: StateBuffer): Omit<RimReport, 'platelets' | 'plateletFolds' | 'plateletSharpestTurn'> {
    const pos = this.mesh.positions,
      d = this.drawn;
    let points = 0,
      crossings = 0,
      sharpestChainTurn = 0;
    for (let c = 0; c < d.length; c += 2) {
      const vertex = d[c]!,
        m = d[c + 1]!;
      points += m;
      const curve = new Float64Array(m * 2);
      for (let role = 0; role < 3; role++) {
        for (let i = 0; i < m; i++) {
          curve[i * 2] = pos[(vertex + i * 3 + role) * 2]!;
          curve[i * 2 + 1] = pos[(vertex + i * 3 + role) * 2 + 1]!;
        }
        crossings += selfCrossings(curve, m);
      }
    }
    for (let a = 0; a < s.amoebaCount; a++) {
      const n = s.amoebaVertexCount(a);
      if (n < 3) continue;
      const vOff = s.record(Section.Vertices, s.amoebaFirstVertex(a)),
        vStride = s.stride(Section.Vertices);
      const chain = new Float64Array(n * 2);
      for (let i = 0; i < n; i++) {
        chain[i * 2] = s.f32[vOff + i * vStride + VertexWord.x]!;
        chain[i * 2 + 1] = s.f32[vOff + i * vStride + VertexWord.y]!;
      }
      sharpestChainTurn = Math.max(sharpestChainTurn, sharpestTurn(chain, n));
    }
    return { cells: d.length / 2, points, crossings, sharpestChainTurn };
  }

  private look(id: number, s: StateBuffer, a: number): CellLook {
    let look = this.looks.get(id);
    if (!look) {
      look = { pass: 0, tris: new Uint32Array(0), triCount: 0, dirX: 1, dirY: 0, nx: s.amoebaCentroidX(a), ny: s.amoebaCentroidY(a) };
      this.looks.set(id, look);
    }
    return look;
  }

  private drawInterior(
    s: StateBuffer,
    a: number,
    look: CellLook,
    cyto: ParticleBatch,
    batch: ParticleBatch,
    time: number,
    dt: number,
    options: AmoebaOptions,
  ): void {
    const f = s.f32,
      u = s.u32;
    const cx = s.amoebaCentroidX(a),
      cy = s.amoebaCentroidY(a);
    const radius = Math.sqrt(Math.max(1, s.amoebaArea(a)) / Math.PI);

    // Heading: toward the goal while crawling, eased so the clear front does not flicker.
    if (s.amoebaFlags(a) & AmoebaFlag.Moving) {
      const gx = s.amoebaGoalX(a) - cx,
        gy = s.amoebaGoalY(a) - cy;
      const len = Math.hypot(gx, gy);
      if (len > 1e-3) {
        const k = 1 - Math.exp(-dt * 3);
        look.dirX += (gx / len - look.dirX) * k;
        look.dirY += (gy / len - look.dirY) * k;
      }
    }
    const dl = Math.hypot(look.dirX, look.dirY) || 1;
    const dx = look.dirX / dl,
      dy = look.dirY / dl;

    const frames = this.atlas.frames;
    const splat = options.blur ? frames.splat : frames.lobe;
    const splatPx = splat.frame.width;
    const granulePx = frames.granule.frame.width;
    const first = s.amoebaFirstParticle(a),
      count = s.amoebaParticleCount(a);
    const invR = 1 / radius;
    // Cytoplasm: one splat per particle; then the granules over all of them.
    if (this.tints.length < count) {
      this.tints = new Uint32Array(count * 2);
      this.sizes = new Float32Array(count * 2);
    }
    const tints = this.tints,
      sizes = this.sizes;
    for (let i = first, k = 0; i < first + count; i++, k++) {
      const r = s.record(Section.Particles, i);
      const x = f[r + ParticleWord.x]!,
        y = f[r + ParticleWord.y]!,
        id = u[r + ParticleWord.id]!;
      // Looks from physical facts, once per particle and frame (the granules reuse them).
      const pr = (sizes[k] = f[r + ParticleWord.physicalRadius]! * particleSizeFactor(id));
      const tint = (tints[k] = particleTint(id, u[r + ParticleWord.generation]!));
      const along = ((x - cx) * dx + (y - cy) * dy) * invR;
      const front = smooth(0.2, 0.85, along);
      const p = cyto.next(splat);
      p.x = x;
      p.y = y;
      if (cyto.keyed(id)) {
        const size = options.blur ? pr * SPLAT_SCALE * (0.9 + 0.2 * hash01(id)) : pr * DOT_SCALE;
        p.scaleX = p.scaleY = (size * 2) / splatPx;
      }
      p.color = boosted(tint, (options.blur ? SPLAT_ALPHA : 0.75) * (1 - 0.85 * front));
    }
    for (let i = first, k = 0; i < first + count; i++, k++) {
      const r = s.record(Section.Particles, i);
      const x = f[r + ParticleWord.x]!,
        y = f[r + ParticleWord.y]!,
        id = u[r + ParticleWord.id]!;
      const pr = sizes[k]!,
        tint = tints[k]!;
      const along = ((x - cx) * dx + (y - cy) * dy) * invR;
      const front = smooth(0.2, 0.85, along);
      const lum = ((tint & 0xff) + ((tint >>> 8) & 0xff) + ((tint >>> 16) & 0xff)) / 765;
      // A fixed per-particle offset breaks up the lattice LiquidFun fills a cell with.
      const g = cyto.next(frames.granule);
      g.x = x + (hash01(id * 2 + 1) - 0.5) * pr * 1.6;
      g.y = y + (hash01(id * 2 + 2) - 0.5) * pr * 1.6;
      if (cyto.keyed(id)) g.scaleX = g.scaleY = (pr * (lum < 0.6 ? 0.9 : 0.7) * (0.8 + 0.4 * hash01(id * 5 + 3))) / granulePx;
      g.color = packColor(tint, (lum < 0.6 ? 0.7 : 0.45) * (1 - 0.9 * front));
    }
    this.nucleus.draw(look, batch, this.atlas.frames.lobe, cx, cy, dx, dy, radius, options.reducedMotion ? 0 : time, dt);
  }

  /** Band and fill of one cell's outline into the mesh at `vertex`/`index` (its centre vertex at
   * `centre`); returns its point count. The chain centres are low-passed and smoothed, then offset outward three
   * times (band edge, membrane line at the link radius, inner edge), each with its folds cut.
   * At simulated `time` (NaN: none) the cell's live ripples displace the smoothed curve first. */
  private drawOutline(s: StateBuffer, a: number, look: CellLook, vertex: number, centre: number, index: number, time: number): number {
    const f = s.f32;
    const n = s.amoebaVertexCount(a);
    if (n < 3) return 0;
    const first = s.amoebaFirstVertex(a),
      lr = s.amoebaLinkRadius(a);
    const vOff = s.record(Section.Vertices, first),
      vStride = s.stride(Section.Vertices);
    if (this.ring.length < n * 2) {
      this.ring = new Float64Array(n * 2);
      this.ringScratch = new Float64Array(n * 2);
    }
    const ring = this.ring;
    for (let i = 0; i < n; i++) {
      ring[i * 2] = f[vOff + i * vStride + VertexWord.x]!;
      ring[i * 2 + 1] = f[vOff + i * vStride + VertexWord.y]!;
    }
    // Folds a few links wide (the cortex's crenellated rear) are drawn smoothed, area kept.
    lowPassClosed(ring, n, LOW_PASS_PASSES, this.ringScratch);
    const m = n * SUBDIVISIONS;
    if (this.curve.length < m * 2) {
      this.curve = new Float64Array(m * 2);
      this.normals = new Float64Array(m * 2);
      this.edge = new Float64Array(m * 2);
      this.flat = new Float64Array(m * 2);
    }
    const curve = this.curve,
      nrm = this.normals,
      edge = this.edge,
      flat = this.flat;
    smoothClosed(ring, n, SUBDIVISIONS, curve);
    normalsClosed(curve, m, nrm);
    const ripples = Number.isNaN(time) ? null : this.ripples.of(s.amoebaId(a));
    if (ripples && ripples.length > 0) {
      if (this.arc.length < m + 1) this.arc = new Float64Array(m * 2 + 1);
      applyRipples(curve, nrm, m, ripples, time, this.arc);
    }
    const pos = this.mesh.positions,
      ind = this.mesh.indices;
    for (let role = 0; role < 2; role++) {
      offsetClosed(curve, nrm, m, role === 0 ? (1 + BAND_OUTSIDE) * lr : lr, edge);
      for (let i = 0; i < m; i++) {
        const v = vertex + i * 3 + role;
        pos[v * 2] = edge[i * 2]!;
        pos[v * 2 + 1] = edge[i * 2 + 1]!;
      }
    }
    offsetClosed(curve, nrm, m, (1 - BAND_INSIDE) * lr, flat);
    for (let i = 0; i < m; i++) {
      const v = vertex + i * 3 + 2;
      pos[v * 2] = flat[i * 2]!;
      pos[v * 2 + 1] = flat[i * 2 + 1]!;
    }
    for (let i = 0; i < m; i++) {
      const o0 = vertex + i * 3,
        o1 = vertex + ((i + 1) % m) * 3;
      for (let k = 0; k < 2; k++) {
        ind[index++] = o0 + k;
        ind[index++] = o1 + k;
        ind[index++] = o0 + k + 1;
        ind[index++] = o0 + k + 1;
        ind[index++] = o1 + k;
        ind[index++] = o1 + k + 1;
      }
    }
    // The fill: the band's inner edge; its vertices sample the profile's inner end, which is the
    // body colour. When the outline is star-shaped about its mean point, a fan from there covers
    // it exactly once. Otherwise the edge itself is ear-clipped: all its points, since a coarser
    // polygon's chords leave the edge at concave spans and the fill then overlaps the band (a
    // faint dark line there, multiplied twice). The triangulation is kept while all its triangles
    // keep their orientation (then it still covers the polygon exactly once), so ear clipping runs
    // only when one flips.
    const cap = m * 3; // a fan: m triangles; ear clipping m - 2
    let mx = 0,
      my = 0;
    for (let i = 0; i < m; i++) {
      mx += flat[i * 2]!;
      my += flat[i * 2 + 1]!;
    }
    mx /= m;
    my /= m;
    let star = true;
    for (let i = 0; i < m && star; i++) {
      const j = (i + 1) % m;
      star = (flat[i * 2]! - mx) * (flat[j * 2 + 1]! - my) - (flat[i * 2 + 1]! - my) * (flat[j * 2]! - mx) > 1e-6;
    }
    pos[centre * 2] = mx;
    pos[centre * 2 + 1] = my;
    const end = index + cap;
    if (star) {
      for (let i = 0; i < m; i++) {
        ind[index++] = centre;
        ind[index++] = vertex + i * 3 + 2;
        ind[index++] = vertex + ((i + 1) % m) * 3 + 2;
      }
    } else {
      const poly = flat.length === m * 2 ? flat : flat.subarray(0, m * 2);
      if (look.tris.length !== (m - 2) * 3 || look.triCount === 0 || !stillValid(poly, look.tris, look.triCount)) {
        const tris = earcut(poly);
        if (look.tris.length !== (m - 2) * 3) look.tris = new Uint32Array((m - 2) * 3);
        look.triCount = Math.min(tris.length, look.tris.length);
        for (let k = 0; k < look.triCount; k++) look.tris[k] = tris[k]!;
        orient(poly, look.tris, look.triCount);
      }
      for (let k = 0; k < look.triCount; k++) ind[index++] = vertex + look.tris[k]! * 3 + 2;
    }
    while (index < end) ind[index++] = vertex;
    return m;
  }
}
