// Decoder for the flat state buffer the core rewrites every step (docs/state-buffer.md, layout v1).
// It reads wasm memory in place through two views over the same ArrayBuffer; no call crosses the
// boundary per body and nothing is allocated per frame. Views are rebuilt only when memory grows
// (growth replaces the ArrayBuffer), and the base address is re-read after every step.

export const STATE_MAGIC = 0x47414850; // "PHAG" as little-endian bytes
export const STATE_VERSION = 1;

/** Section indices in the section table (header words 16–47). */
export const Section = {
  Vertices: 0,
  Amoebas: 1,
  SoftBodies: 2,
  Agar: 3,
  Particles: 4,
  Events: 5,
} as const;
export type Section = (typeof Section)[keyof typeof Section];
const SECTION_COUNT = 8;
const SECTION_TABLE = 16;
const HEADER_WORDS_V1 = 48;

/** The smallest stride of each section in v1; a larger stride means appended fields we skip. */
const MIN_STRIDE = [2, 16, 12, 4, 4, 4, 0, 0];

export const AMOEBA_FLAG_PLAYER = 1;
export const AMOEBA_FLAG_MOVING = 2;
export const SOFT_BODY_PLATELET = 0;
export const EVENT_PARTICLE_LEAKED = 1;

export class StateBufferError extends Error {
  override name = 'StateBufferError';
}

/** Where the state lives: the module's memory (which may be replaced) and the buffer address. */
export interface StateSource {
  memory(): ArrayBuffer;
  address(): number;
}

export class StateBuffer {
  private buffer: ArrayBuffer | null = null;
  /** Views over all of wasm memory; indices below are absolute word indices. */
  f32 = new Float32Array(0);
  u32 = new Uint32Array(0);
  private i32 = new Int32Array(0);
  private base = 0;
  // Absolute word offset, count and stride of each section, refreshed by sync().
  private readonly off = new Uint32Array(SECTION_COUNT);
  private readonly cnt = new Uint32Array(SECTION_COUNT);
  private readonly str = new Uint32Array(SECTION_COUNT);

  constructor(private readonly source: StateSource) {}

  /** Re-reads the address and the header; call after every step. Throws on a foreign layout. */
  sync(): this {
    const memory = this.source.memory();
    if (memory !== this.buffer) {
      this.buffer = memory;
      this.f32 = new Float32Array(memory);
      this.u32 = new Uint32Array(memory);
      this.i32 = new Int32Array(memory);
    }
    const address = this.source.address();
    if (address === 0 || address % 4 !== 0) {
      throw new StateBufferError(`state buffer address ${address} is null or misaligned`);
    }
    const b = (this.base = address >>> 2);
    const u = this.u32;
    if (b + HEADER_WORDS_V1 > u.length) throw new StateBufferError('state buffer header lies outside wasm memory');
    if (u[b] !== STATE_MAGIC) {
      throw new StateBufferError(`state buffer magic is 0x${u[b]!.toString(16)}, expected 0x${STATE_MAGIC.toString(16)} ("PHAG")`);
    }
    if (u[b + 1] !== STATE_VERSION) {
      throw new StateBufferError(`state buffer layout version ${u[b + 1]} is not supported (this decoder reads version ${STATE_VERSION})`);
    }
    const total = u[b + 3]!;
    if (u[b + 2]! < HEADER_WORDS_V1 || total < u[b + 2]! || b + total > u.length) {
      throw new StateBufferError(`state buffer sizes are inconsistent (header ${u[b + 2]} words, total ${total})`);
    }
    for (let s = 0; s < SECTION_COUNT; s++) {
      const e = b + SECTION_TABLE + s * 4;
      const offset = u[e]!, count = u[e + 1]!, stride = u[e + 2]!;
      if (count > 0 && (stride < MIN_STRIDE[s]! || offset + count * stride > total)) {
        throw new StateBufferError(`state buffer section ${s} (offset ${offset}, count ${count}, stride ${stride}) is malformed`);
      }
      this.off[s] = b + offset;
      this.cnt[s] = count;
      this.str[s] = stride;
    }
    return this;
  }

  /** Word index of the buffer's start in wasm memory. */
  get baseWord(): number { return this.base; }

  // Header
  get headerWords(): number { return this.u32[this.base + 2]!; }
  get totalWords(): number { return this.u32[this.base + 3]!; }
  get frame(): number { return this.u32[this.base + 4]!; }
  get time(): number { return this.f32[this.base + 5]!; }
  get timeStep(): number { return this.f32[this.base + 6]!; }
  /** Index of the player's record in the amoeba section, or -1. */
  get playerIndex(): number { return this.i32[this.base + 7]!; }
  get dynamicBodies(): number { return this.u32[this.base + 8]!; }
  get leaked(): number { return this.u32[this.base + 9]!; }
  get boundsMinX(): number { return this.f32[this.base + 10]!; }
  get boundsMinY(): number { return this.f32[this.base + 11]!; }
  get boundsMaxX(): number { return this.f32[this.base + 12]!; }
  get boundsMaxY(): number { return this.f32[this.base + 13]!; }
  get particlesInWorld(): number { return this.u32[this.base + 14]!; }

  count(section: Section): number { return this.cnt[section]!; }
  stride(section: Section): number { return this.str[section]!; }
  /** Absolute word index of a record, for hot loops that read f32/u32 directly. */
  record(section: Section, i: number): number { return this.off[section]! + i * this.str[section]!; }

  // 0 vertices
  get vertexCount(): number { return this.cnt[Section.Vertices]!; }
  vertexX(i: number): number { return this.f32[this.off[Section.Vertices]! + i * this.str[Section.Vertices]!]!; }
  vertexY(i: number): number { return this.f32[this.off[Section.Vertices]! + i * this.str[Section.Vertices]! + 1]!; }

  // 1 amoebas
  get amoebaCount(): number { return this.cnt[Section.Amoebas]!; }
  private am(i: number, w: number): number { return this.off[Section.Amoebas]! + i * this.str[Section.Amoebas]! + w; }
  amoebaId(i: number): number { return this.u32[this.am(i, 0)]!; }
  amoebaFirstVertex(i: number): number { return this.u32[this.am(i, 1)]!; }
  amoebaVertexCount(i: number): number { return this.u32[this.am(i, 2)]!; }
  amoebaFirstParticle(i: number): number { return this.u32[this.am(i, 3)]!; }
  amoebaParticleCount(i: number): number { return this.u32[this.am(i, 4)]!; }
  amoebaCentroidX(i: number): number { return this.f32[this.am(i, 5)]!; }
  amoebaCentroidY(i: number): number { return this.f32[this.am(i, 6)]!; }
  amoebaArea(i: number): number { return this.f32[this.am(i, 7)]!; }
  amoebaLinkRadius(i: number): number { return this.f32[this.am(i, 8)]!; }
  amoebaLeaked(i: number): number { return this.u32[this.am(i, 9)]!; }
  amoebaFlags(i: number): number { return this.u32[this.am(i, 10)]!; }
  amoebaGoalX(i: number): number { return this.f32[this.am(i, 11)]!; }
  amoebaGoalY(i: number): number { return this.f32[this.am(i, 12)]!; }
  amoebaMaxStretch(i: number): number { return this.f32[this.am(i, 13)]!; }

  // 2 soft bodies
  get softBodyCount(): number { return this.cnt[Section.SoftBodies]!; }
  private sb(i: number, w: number): number { return this.off[Section.SoftBodies]! + i * this.str[Section.SoftBodies]! + w; }
  softBodyId(i: number): number { return this.u32[this.sb(i, 0)]!; }
  softBodyKind(i: number): number { return this.u32[this.sb(i, 1)]!; }
  softBodyFirstVertex(i: number): number { return this.u32[this.sb(i, 2)]!; }
  softBodyVertexCount(i: number): number { return this.u32[this.sb(i, 3)]!; }
  softBodyKernelX(i: number): number { return this.f32[this.sb(i, 4)]!; }
  softBodyKernelY(i: number): number { return this.f32[this.sb(i, 5)]!; }
  softBodyKernelRadius(i: number): number { return this.f32[this.sb(i, 6)]!; }
  softBodySatelliteRadius(i: number): number { return this.f32[this.sb(i, 7)]!; }
  softBodyAngle(i: number): number { return this.f32[this.sb(i, 8)]!; }
  softBodyAnchorX(i: number): number { return this.f32[this.sb(i, 9)]!; }
  softBodyAnchorY(i: number): number { return this.f32[this.sb(i, 10)]!; }
  softBodyRestRadius(i: number): number { return this.f32[this.sb(i, 11)]!; }

  // 3 agar
  get agarCount(): number { return this.cnt[Section.Agar]!; }
  private ag(i: number, w: number): number { return this.off[Section.Agar]! + i * this.str[Section.Agar]! + w; }
  agarX(i: number): number { return this.f32[this.ag(i, 0)]!; }
  agarY(i: number): number { return this.f32[this.ag(i, 1)]!; }
  agarRadius(i: number): number { return this.f32[this.ag(i, 2)]!; }
  agarId(i: number): number { return this.u32[this.ag(i, 3)]!; }

  // 4 particles
  get particleCount(): number { return this.cnt[Section.Particles]!; }
  private pa(i: number, w: number): number { return this.off[Section.Particles]! + i * this.str[Section.Particles]! + w; }
  particleX(i: number): number { return this.f32[this.pa(i, 0)]!; }
  particleY(i: number): number { return this.f32[this.pa(i, 1)]!; }
  particleRadius(i: number): number { return this.f32[this.pa(i, 2)]!; }
  /** RGBA bytes in memory order r, g, b, a: `tint & 0xff` is red. */
  particleTint(i: number): number { return this.u32[this.pa(i, 3)]!; }

  // 5 events
  get eventCount(): number { return this.cnt[Section.Events]!; }
  private ev(i: number, w: number): number { return this.off[Section.Events]! + i * this.str[Section.Events]! + w; }
  eventType(i: number): number { return this.u32[this.ev(i, 0)]!; }
  eventSubject(i: number): number { return this.u32[this.ev(i, 1)]!; }
  eventX(i: number): number { return this.f32[this.ev(i, 2)]!; }
  eventY(i: number): number { return this.f32[this.ev(i, 3)]!; }
}
