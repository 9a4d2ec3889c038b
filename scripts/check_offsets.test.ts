// The numeric-offset check (scripts/check-offsets.mjs) catches planted offsets of every form the
// code once used, leaves unrelated array indexing alone, and finds nothing in the repository.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain ES module script without type declarations
import { findOffsets, scan } from './check-offsets.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const hits = (code: string, path = 'web/src/render/x.ts'): number => findOffsets(code, path).length;

describe('numeric state-buffer offsets', () => {
  it('are caught in every form the readers and the writer used', () => {
    for (const code of [
      'const halfLength = f[r + 11]!;',
      'const step = u[b + 4], time = h[b + 5];',
      'hash: m.HEAPU32[b + 51]',
      'const coreHash = s.u32[s.baseWord + 51]!;',
      'p.x = f[r]!;',
      'const amoebas = b + 16 + 4;',
      'const kernel = m.HEAPF32[base + 4];',
      's.stride(Section.Particles) > 4 ? s.u32[record + 4]! : i',
      'export const softStage = (s: StateBuffer, i: number): number => word(s, Section.SoftBodies, i, 13);',
    ])
      expect(hits(code), code).toBe(1);
    for (const code of [
      'r[14] = absorbedAgar;',
      'StateBuffer::put(r + 5, a.centroid().x);',
      'StateBuffer::put(r, v.x);',
      'if (e[0] + uint64_t(e[1]) * e[2] > s.size())',
      'words_[entry + 2] = kStride[s];',
    ]) {
      expect(hits(code, 'wasm/src/x.cpp'), code).toBe(1);
    }
  });

  it('are not confused with other indexing or with reads by name', () => {
    for (const code of [
      'pos[v * 2 + 1] = ky;',
      'uvs[(v + 2 * p) * 2 + 1] = vs[p]!;',
      "if (e[0] === 'i') apply(e);",
      'const x = f[r + ParticleWord.x]!, id = u[r + ParticleWord.id]!;',
      'top = Math.max(top, f[v0 + k * vStride + VertexWord.y]!);',
      'last[k * 4 + 1] = f[w0 + VertexWord.y]!;',
      'ring[4 * i + 1] = f[w + VertexWord.y]! - tx * out;',
      'const r = data[i], g = data[i + 1];',
      '// header word 51 is the hash',
    ])
      expect(hits(code), code).toBe(0);
    for (const code of ['if (!e[0].is_number()) return false;', 'L::amoeba::setArea(r, a.area());', 'entry(s)[L::table::kCount] = ++counts_[open_];']) {
      expect(hits(code, 'wasm/src/x.cpp'), code).toBe(0);
    }
  });

  it('are found in a file of a tree, and there are none in this repository', () => {
    const dir = mkdtempSync(join(tmpdir(), 'phago-offsets-'));
    try {
      mkdirSync(join(dir, 'web/src/render'), { recursive: true });
      writeFileSync(join(dir, 'web/src/render/planted.ts'), 'const ok = 1;\nconst y = f[r + 1]!;\n');
      expect(scan(dir)).toEqual([{ file: 'web/src/render/planted.ts', line: 2, text: 'const y = f[r + 1]!;', why: 'a view indexed by a literal word' }]);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    expect(scan(root)).toEqual([]);
  });
});
