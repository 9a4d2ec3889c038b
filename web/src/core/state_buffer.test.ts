// The TypeScript decoder against the C++ writer: these tests load the REAL wasm build (the bytes
// the page runs), build the demo scene and check what the decoder reads against the scene and
// against itself. A synthetic buffer covers what the writer cannot be made to produce (a foreign
// magic or version, strides longer than v1's).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { Buttons, loadPhagoCore, PhagoError, type PhagoCore, type PhagoWorld } from './phago_core';
import { AMOEBA_FLAG_PLAYER, SOFT_BODY_PLATELET, STATE_MAGIC, STATE_VERSION, Section, StateBuffer, StateBufferError } from './state_buffer';

const wasm = fileURLToPath(new URL('./generated/phago_core.wasm', import.meta.url));
const demoText = readFileSync(fileURLToPath(new URL('../../../public/scenes/demo.json', import.meta.url)), 'utf8');
const demo = JSON.parse(demoText);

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
  it('has the right magic, version, header size and a consistent total', () => {
    withWorld((w) => {
      w.step(1);
      const s = w.state();
      expect(s.headerWords).toBe(56); // 48 in v1, 8 more words after the section table since quality levels
      expect(s.totalWords).toBeGreaterThan(48);
      for (const sec of [Section.Vertices, Section.Amoebas, Section.SoftBodies, Section.Agar, Section.Particles, Section.Events]) {
        if (s.count(sec) === 0) continue;
        const end = s.record(sec, s.count(sec)) - s.baseWord;
        expect(end).toBeLessThanOrEqual(s.totalWords);
      }
    });
  });

  it('counts what the scene lists, with the documented strides', () => {
    withWorld((w) => {
      w.step(1);
      const s = w.state();
      expect(s.amoebaCount).toBe(demo.amoebas.length);
      expect(s.agarCount).toBe(demo.agar[0].count);
      let platelets = 0;
      for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyKind(i) === SOFT_BODY_PLATELET) platelets++;
      expect(platelets).toBe(demo.platelets[0].count);
      expect(s.stride(Section.Vertices)).toBeGreaterThanOrEqual(2);
      expect(s.stride(Section.Amoebas)).toBeGreaterThanOrEqual(16);
      expect(s.stride(Section.SoftBodies)).toBeGreaterThanOrEqual(12);
      expect(s.stride(Section.Agar)).toBeGreaterThanOrEqual(4);
      expect(s.stride(Section.Particles)).toBeGreaterThanOrEqual(4);
      expect(s.stride(Section.Events)).toBeGreaterThanOrEqual(4);
      expect(s.dynamicBodies).toBeGreaterThan(demo.platelets[0].count * demo.platelets[0].satellites);
    });
  });

  it('gives vertex and particle runs that tile their sections exactly', () => {
    withWorld((w) => {
      w.step(3);
      const s = w.state();
      let vertices = 0, particles = 0;
      for (let a = 0; a < s.amoebaCount; a++) {
        expect(s.amoebaFirstVertex(a) + s.amoebaVertexCount(a)).toBeLessThanOrEqual(s.vertexCount);
        expect(s.amoebaFirstParticle(a) + s.amoebaParticleCount(a)).toBeLessThanOrEqual(s.particleCount);
        expect(s.amoebaVertexCount(a)).toBeGreaterThanOrEqual(3);
        vertices += s.amoebaVertexCount(a);
        particles += s.amoebaParticleCount(a);
      }
      for (let i = 0; i < s.softBodyCount; i++) {
        expect(s.softBodyFirstVertex(i) + s.softBodyVertexCount(i)).toBeLessThanOrEqual(s.vertexCount);
        if (s.softBodyKind(i) === SOFT_BODY_PLATELET) expect(s.softBodyVertexCount(i)).toBe(demo.platelets[0].satellites);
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
      for (let a = 0; a < s.amoebaCount; a++) expect(!!(s.amoebaFlags(a) & AMOEBA_FLAG_PLAYER)).toBe(a === p);
      const spec = demo.amoebas.find((a: { player?: boolean }) => a.player);
      expect(s.amoebaCentroidX(p)).toBeCloseTo(spec.x, 0);
      expect(s.amoebaCentroidY(p)).toBeCloseTo(spec.y, 0);
      expect(s.amoebaLinkRadius(p)).toBeCloseTo(spec.chain.linkRadius, 5);
      expect(s.amoebaArea(p)).toBeGreaterThan(0);
      // The centroid is the mean of the chain's vertices.
      let mx = 0, my = 0;
      const f = s.amoebaFirstVertex(p), n = s.amoebaVertexCount(p);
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
      const inside = (x: number, y: number) =>
        x >= s.boundsMinX && x <= s.boundsMaxX && y >= s.boundsMinY && y <= s.boundsMaxY;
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
        if (s.softBodyKind(i) !== SOFT_BODY_PLATELET) continue; // rigid cells carry a heading, not an anchor
        expect(Math.hypot(s.softBodyKernelX(i) - s.softBodyAnchorX(i), s.softBodyKernelY(i) - s.softBodyAnchorY(i)))
          .toBeLessThanOrEqual(demo.platelets[0].anchor.maxDistance + 0.5);
      }
    });
  });

  it('advances frame and time by the fixed step, and reports the player crawling', () => {
    withWorld((w) => {
      w.step(0);
      const s0 = w.state();
      const frame0 = s0.frame, x0 = s0.amoebaCentroidX(s0.playerIndex);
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
      const big = JSON.stringify({ ...demo, dish: { ...demo.dish, width: 560, height: 400 }, platelets: [{ ...demo.platelets[0], count: 600 }], rigidCells: [] });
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
  /** A v1 buffer at `address` with one amoeba whose record has a longer, future stride. */
  function synthetic(magic = STATE_MAGIC, version = STATE_VERSION) {
    const memory = new ArrayBuffer(4096);
    const u = new Uint32Array(memory), f = new Float32Array(memory);
    const base = 64; // word index of the buffer in "memory"
    const amoebaStride = 20, vertexStride = 3;
    const vOff = 48, aOff = vOff + 3 * vertexStride, total = aOff + amoebaStride;
    u.set([magic, version, 48, total, 9], base);
    f[base + 6] = 1 / 60;
    u[base + 7] = 0;
    u.set([vOff, 3, vertexStride, 0], base + 16);
    u.set([aOff, 1, amoebaStride, 0], base + 20);
    for (let i = 0; i < 3; i++) f.set([i, 10 + i, 999], base + vOff + i * vertexStride);
    u.set([42, 0, 3, 0, 0], base + aOff);
    f.set([1.5, 2.5, 33], base + aOff + 5);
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

  it('refuses a section that runs past the buffer', () => {
    const { memory, source } = synthetic();
    new Uint32Array(memory)[64 + 21] = 50; // amoeba count far beyond the total
    expect(() => new StateBuffer(source).sync()).toThrow(/section 1/);
  });
});
