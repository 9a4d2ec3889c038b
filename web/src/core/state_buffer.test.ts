// The TypeScript decoder against the C++ writer: these tests load the REAL wasm build (the bytes
// the page runs), build the demo scene and check what the decoder reads against the schema
// (wasm/schema/state_layout.json, field by field by name), the scene and itself. A synthetic
// buffer covers what the writer cannot be made to produce (a foreign magic or version, strides
// longer or shorter than this build's).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { Buttons, loadPhagoCore, PhagoError, type PhagoCore, type PhagoWorld } from './phago_core';
import { StateBuffer, StateBufferError } from './state_buffer';
import {
  AmoebaFlag,
  AmoebaWord,
  HEADER_WORDS,
  HeaderWord,
  SECTION_TABLE,
  STATE_MAGIC,
  STATE_VERSION,
  STRIDE,
  Section,
  SoftBodyKind,
  Stage,
  TABLE_ENTRY_WORDS,
  TableEntry,
  VertexWord,
} from './state_layout';

const wasm = fileURLToPath(new URL('./generated/phago_core.wasm', import.meta.url));
const demoText = readFileSync(fileURLToPath(new URL('../../../public/scenes/demo.json', import.meta.url)), 'utf8');
const demo = JSON.parse(demoText);
const bacteriaText = readFileSync(fileURLToPath(new URL('../../../public/scenes/bacteria.json', import.meta.url)), 'utf8');
const schema = JSON.parse(readFileSync(fileURLToPath(new URL('../../../wasm/schema/state_layout.json', import.meta.url)), 'utf8'));

interface SchemaField {
  word: number;
  name: string;
  type: 'u32' | 'i32' | 'f32';
}
const pascal = (n: string) => n[0]!.toUpperCase() + n.slice(1);

let core: PhagoCore;
beforeAll(async () => {
  core = await loadPhagoCore({ wasmBinary: readFileSync(wasm) });
});

function withWorld<T>(fn: (w: PhagoWorld) => T, scene = demoText, seed = 7): T {
  const w = core.createWorld(scene, seed);
  try {
    return fn(w);
  } finally {
    w.destroy();
  }
}

describe('state buffer decoded from the real wasm writer', () => {
  it("has the schema's magic, version, header size and strides, and a consistent total", () => {
    withWorld((w) => {
      w.step(1);
      const s = w.state();
      expect(s.magic).toBe(Number(schema.magic));
      expect(s.version).toBe(schema.version);
      expect(s.headerWords).toBe(schema.header.words);
      expect(s.totalWords).toBeGreaterThan(schema.header.words);
      // Optional sections (bacteria, chemistry) are unopened in a world without them: stride 0.
      for (const sec of schema.sections) expect(s.stride(sec.index as Section), sec.name).toBe(sec.optional ? 0 : sec.stride);
      for (const sec of [Section.Vertices, Section.Amoebas, Section.SoftBodies, Section.Agar, Section.Particles, Section.Events]) {
        if (s.count(sec) === 0) continue;
        const end = s.record(sec, s.count(sec)) - s.baseWord;
        expect(end).toBeLessThanOrEqual(s.totalWords);
      }
    });
  });

  it.each([
    ['demo', demoText],
    ['bacteria', bacteriaText],
  ])('reads every schema field by its generated name, the word and type the schema gives (%s)', (name, text) => {
    withWorld((w) => {
      w.step(5);
      const s = w.state();
      const read = (type: SchemaField['type'], word: number) => (type === 'f32' ? s.f32 : type === 'i32' ? s.i32 : s.u32)[word];
      const reader = s as unknown as Record<string, unknown>;
      for (const f of schema.header.fields as SchemaField[]) {
        expect(reader[f.name], `header ${f.name}`).toBe(read(f.type, s.baseWord + f.word));
      }
      for (const sec of schema.sections) {
        if (sec.optional && name === 'demo') {
          expect(s.count(sec.index as Section), `${sec.name} not written`).toBe(0);
          continue;
        }
        expect(s.count(sec.index as Section), `${sec.name} written`).toBeGreaterThan(sec.name === 'events' ? -1 : 0);
        expect(s.stride(sec.index as Section), `${sec.name} stride`).toBe(sec.stride);
        for (let i = 0; i < s.count(sec.index as Section); i++) {
          for (const f of sec.fields as SchemaField[]) {
            const method = reader[`${sec.record}${pascal(f.name)}`] as (i: number) => number;
            expect(method.call(s, i), `${sec.record} ${i} ${f.name}`).toBe(read(f.type, s.record(sec.index as Section, i) + f.word));
          }
        }
      }
    }, text);
  });

  it('writes the physical facts readers used to guess: owners, particle radius, generation and cell', () => {
    withWorld((w) => {
      w.step(2);
      const s = w.state();
      for (let i = 0; i < s.softBodyCount; i++) {
        if (s.softBodyStage(i) === Stage.Free) expect(s.softBodyOwner(i)).toBe(0);
        expect(s.softBodyScale(i)).toBeGreaterThan(0);
      }
      const ids = new Set<number>();
      for (let a = 0; a < s.amoebaCount; a++) {
        const spec = demo.amoebas[a];
        for (let i = s.amoebaFirstParticle(a); i < s.amoebaFirstParticle(a) + s.amoebaParticleCount(a); i++) {
          expect(s.particleCell(i)).toBe(s.amoebaId(a));
          expect(s.particleGeneration(i)).toBe(0); // nothing eaten yet: all initial fill
          expect(s.particlePhysicalRadius(i)).toBeCloseTo(spec.cytoplasm.particleRadius, 6);
          const factor = s.particleRadius(i) / s.particlePhysicalRadius(i);
          expect(factor).toBeGreaterThanOrEqual(0.6 - 1e-6);
          expect(factor).toBeLessThanOrEqual(1.6 + 1e-6);
          ids.add(s.particleId(i));
        }
      }
      expect(ids.size, 'particle ids are unique in the world').toBe(s.particleCount);
    });
  });

  it('counts what the scene lists', () => {
    withWorld((w) => {
      w.step(1);
      const s = w.state();
      expect(s.amoebaCount).toBe(demo.amoebas.length);
      expect(s.agarCount).toBe(demo.agar[0].count);
      let platelets = 0;
      for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyKind(i) === SoftBodyKind.Platelet) platelets++;
      expect(platelets).toBe(demo.platelets[0].count);
      expect(s.dynamicBodies).toBeGreaterThan(demo.platelets[0].count * demo.platelets[0].satellites);
    });
  });

  it('gives vertex and particle runs that tile their sections exactly', () => {
    withWorld((w) => {
      w.step(3);
      const s = w.state();
      let vertices = 0,
        particles = 0;
      for (let a = 0; a < s.amoebaCount; a++) {
        expect(s.amoebaFirstVertex(a) + s.amoebaVertexCount(a)).toBeLessThanOrEqual(s.vertexCount);
        expect(s.amoebaFirstParticle(a) + s.amoebaParticleCount(a)).toBeLessThanOrEqual(s.particleCount);
        expect(s.amoebaVertexCount(a)).toBeGreaterThanOrEqual(3);
        vertices += s.amoebaVertexCount(a);
        particles += s.amoebaParticleCount(a);
      }
      for (let i = 0; i < s.softBodyCount; i++) {
        expect(s.softBodyFirstVertex(i) + s.softBodyVertexCount(i)).toBeLessThanOrEqual(s.vertexCount);
        if (s.softBodyKind(i) === SoftBodyKind.Platelet) expect(s.softBodyVertexCount(i)).toBe(demo.platelets[0].satellites);
        vertices += s.softBodyVertexCount(i);
      }
      expect(vertices).toBe(s.vertexCount);
      expect(particles).toBe(s.particleCount);
      expect(s.particleCount).toBe(s.particlesInWorld);
    });
  });

  it('names the player and its record matches the scene', () => {
    withWorld((w) => {
      w.step(1);
      const s = w.state();
      const p = s.playerIndex;
      expect(p).toBeGreaterThanOrEqual(0);
      expect(p).toBeLessThan(s.amoebaCount);
      for (let a = 0; a < s.amoebaCount; a++) expect(!!(s.amoebaFlags(a) & AmoebaFlag.Player)).toBe(a === p);
      const spec = demo.amoebas.find((a: { player?: boolean }) => a.player);
      expect(s.amoebaCentroidX(p)).toBeCloseTo(spec.x, 0);
      expect(s.amoebaCentroidY(p)).toBeCloseTo(spec.y, 0);
      expect(s.amoebaLinkRadius(p)).toBeCloseTo(spec.chain.linkRadius, 5);
      expect(s.amoebaArea(p)).toBeGreaterThan(0);
      // The centroid is the mean of the chain's vertices.
      let mx = 0,
        my = 0;
      const f = s.amoebaFirstVertex(p),
        n = s.amoebaVertexCount(p);
      for (let i = f; i < f + n; i++) {
        mx += s.vertexX(i) / n;
        my += s.vertexY(i) / n;
      }
      expect(mx).toBeCloseTo(s.amoebaCentroidX(p), 1);
      expect(my).toBeCloseTo(s.amoebaCentroidY(p), 1);
    });
  });

  it('keeps particles, agar and outlines inside the dish bounds', () => {
    withWorld((w) => {
      w.step(15);
      w.step(15);
      const s = w.state();
      expect(s.boundsMaxX - s.boundsMinX).toBeCloseTo(demo.dish.width, 3);
      expect(s.boundsMaxY - s.boundsMinY).toBeCloseTo(demo.dish.height, 3);
      const inside = (x: number, y: number) => x >= s.boundsMinX && x <= s.boundsMaxX && y >= s.boundsMinY && y <= s.boundsMaxY;
      for (let i = 0; i < s.particleCount; i++) {
        expect(inside(s.particleX(i), s.particleY(i))).toBe(true);
        expect(s.particleRadius(i)).toBeGreaterThan(0);
        expect(s.particleTint(i) >>> 24).toBeGreaterThan(0); // alpha byte
      }
      for (let i = 0; i < s.agarCount; i++) {
        expect(inside(s.agarX(i), s.agarY(i))).toBe(true);
        expect(s.agarRadius(i)).toBeGreaterThanOrEqual(demo.agar[0].radius[0] - 1e-5);
        expect(s.agarRadius(i)).toBeLessThanOrEqual(demo.agar[0].radius[1] + 1e-5);
      }
      for (let i = 0; i < s.vertexCount; i++) expect(inside(s.vertexX(i), s.vertexY(i))).toBe(true);
      for (let i = 0; i < s.softBodyCount; i++) {
        expect(inside(s.softBodyKernelX(i), s.softBodyKernelY(i))).toBe(true);
        expect(s.softBodyRestRadius(i)).toBeGreaterThan(s.softBodyKernelRadius(i));
        if (s.softBodyKind(i) !== SoftBodyKind.Platelet) continue; // rigid cells carry a heading, not an anchor
        expect(Math.hypot(s.softBodyKernelX(i) - s.softBodyAnchorX(i), s.softBodyKernelY(i) - s.softBodyAnchorY(i))).toBeLessThanOrEqual(
          demo.platelets[0].anchor.maxDistance + 0.5,
        );
      }
    });
  });

  it('advances frame and time by the fixed step, and reports the player crawling', () => {
    withWorld((w) => {
      w.step(0);
      const s0 = w.state();
      const frame0 = s0.frame,
        x0 = s0.amoebaCentroidX(s0.playerIndex);
      expect(s0.timeStep).toBeCloseTo(demo.physics.timeStep, 6);
      w.setInput(x0 + 50, s0.amoebaCentroidY(s0.playerIndex), Buttons.MOVE);
      for (let i = 0; i < 30; i++) w.step(4);
      const s = w.state();
      expect(s.frame).toBe(frame0 + 120);
      expect(s.time).toBeCloseTo(s.frame * s.timeStep, 3);
      expect(s.amoebaCentroidX(s.playerIndex)).toBeGreaterThan(x0 + 1);
      expect(s.amoebaGoalX(s.playerIndex)).toBeCloseTo(x0 + 50, 3);
      expect(s.leaked).toBe(0);
      for (let i = 0; i < s.eventCount; i++) expect(s.eventType(i)).toBeGreaterThan(0);
    });
  });

  it('rebuilds its views when wasm memory grows and reads the same state again', () => {
    withWorld((w) => {
      w.step(2);
      const before = w.state();
      const oldBuffer = before.f32.buffer;
      const snapshot = (s: StateBuffer) => [s.frame, s.amoebaCentroidX(s.playerIndex), s.particleX(0), s.softBodyKernelX(5), s.agarY(3)];
      const expected = snapshot(before);
      // Larger worlds force the heap to grow, which replaces the ArrayBuffer. Keep making them
      // until it happens (the initial heap holds a few), then re-read the first world.
      const big = JSON.stringify({
        ...demo,
        dish: { ...demo.dish, width: 560, height: 400 },
        platelets: [{ ...demo.platelets[0], count: 600 }],
        rigidCells: [],
        // One display name per list entry (docs/scenes.md): none for the rigid cells left out.
        microscope: { ...demo.microscope, names: { ...demo.microscope.names, rigidCells: [] } },
      });
      const others: PhagoWorld[] = [];
      try {
        while (others.length < 12 && w.state().f32.buffer === oldBuffer) {
          const o = core.createWorld(big, others.length);
          others.push(o);
          o.step(1);
        }
        const after = w.state();
        // Booleans, not the buffers: a failed match must not make the runner print 32 MB.
        expect(after.f32.buffer === oldBuffer, 'wasm memory grew').toBe(false);
        expect(after.f32.buffer.byteLength > oldBuffer.byteLength).toBe(true);
        expect(oldBuffer.byteLength, 'the old buffer is detached').toBe(0);
        expect(snapshot(after)).toEqual(expected);
        expect(others[others.length - 1]!.state().softBodyCount).toBe(600);
      } finally {
        for (const o of others) o.destroy();
      }
    });
  });
});

describe('the core wrapper', () => {
  it('throws a PhagoError carrying phago_last_error() for a bad scene', () => {
    const bad = { ...demo, platelets: [{ ...demo.platelets[0], count: -5 }] };
    let caught: unknown;
    try {
      core.createWorld(JSON.stringify(bad), 1);
    } catch (e) {
      caught = e;
    }
    expect(caught).toBeInstanceOf(PhagoError);
    expect((caught as PhagoError).status).toBe(-3);
    expect((caught as Error).message).toMatch(/platelets\[0\]\.count/);
  });

  it('refuses calls on a destroyed world and out-of-range steps', () => {
    const w = core.createWorld(demoText, 1);
    expect(() => w.step(17)).toThrow(PhagoError);
    w.destroy();
    expect(() => w.step(1)).toThrow(/destroyed/);
    expect(() => w.destroy()).not.toThrow();
  });
});

describe('decoder checks on a synthetic buffer', () => {
  /** A v1 buffer at `address` with three vertices and one amoeba whose records are `extra` words
   * longer than this build's (a later core appending fields; negative: shorter). */
  function synthetic(magic = STATE_MAGIC, version = STATE_VERSION, extra = 1) {
    const memory = new ArrayBuffer(4096);
    const u = new Uint32Array(memory),
      f = new Float32Array(memory);
    const base = 64; // word index of the buffer in "memory"
    const vertexStride = STRIDE[Section.Vertices]! + extra,
      amoebaStride = STRIDE[Section.Amoebas]! + extra;
    const vOff = HEADER_WORDS,
      aOff = vOff + 3 * vertexStride,
      total = aOff + amoebaStride;
    u[base + HeaderWord.magic] = magic;
    u[base + HeaderWord.version] = version;
    u[base + HeaderWord.headerWords] = HEADER_WORDS;
    u[base + HeaderWord.totalWords] = total;
    u[base + HeaderWord.frame] = 9;
    f[base + HeaderWord.timeStep] = 1 / 60;
    const entry = (sec: Section, offset: number, count: number, stride: number) => {
      const e = base + SECTION_TABLE + sec * TABLE_ENTRY_WORDS;
      u[e + TableEntry.offset] = offset;
      u[e + TableEntry.count] = count;
      u[e + TableEntry.stride] = stride;
    };
    entry(Section.Vertices, vOff, 3, vertexStride);
    entry(Section.Amoebas, aOff, 1, amoebaStride);
    for (let i = 0; i < 3; i++) {
      const v = base + vOff + i * vertexStride;
      f[v + VertexWord.x] = i;
      f[v + VertexWord.y] = 10 + i;
      if (extra > 0) f[v + vertexStride - 1] = 999; // the appended word
    }
    const r = base + aOff;
    u[r + AmoebaWord.id] = 42;
    u[r + AmoebaWord.vertexCount] = 3;
    f[r + AmoebaWord.centroidX] = 1.5;
    f[r + AmoebaWord.centroidY] = 2.5;
    f[r + AmoebaWord.area] = 33;
    return { memory, source: { memory: () => memory, address: () => base * 4 } };
  }

  it('honours each section stride', () => {
    const s = new StateBuffer(synthetic().source).sync();
    expect(s.frame).toBe(9);
    expect(s.vertexCount).toBe(3);
    expect([s.vertexX(2), s.vertexY(2)]).toEqual([2, 12]);
    expect(s.amoebaId(0)).toBe(42);
    expect(s.amoebaCentroidX(0)).toBe(1.5);
    expect(s.amoebaArea(0)).toBe(33);
    expect(s.particleCount).toBe(0);
  });

  it('refuses a foreign magic or version with a clear error', () => {
    expect(() => new StateBuffer(synthetic(0x12345678).source).sync()).toThrow(/magic.*PHAG/);
    expect(() => new StateBuffer(synthetic(STATE_MAGIC, 2).source).sync()).toThrow(/version 2/);
    expect(() => new StateBuffer(synthetic(STATE_MAGIC, 2).source).sync()).toThrow(StateBufferError);
  });

  it("refuses records shorter than this build knows, rather than reading a neighbour's words", () => {
    expect(() => new StateBuffer(synthetic(STATE_MAGIC, STATE_VERSION, -1).source).sync()).toThrow(/section 0 .*malformed/);
  });

  it('refuses a section that runs past the buffer', () => {
    const { memory, source } = synthetic();
    new Uint32Array(memory)[64 + SECTION_TABLE + Section.Amoebas * TABLE_ENTRY_WORDS + TableEntry.count] = 50; // far beyond the total
    expect(() => new StateBuffer(source).sync()).toThrow(/section 1/);
  });
});
