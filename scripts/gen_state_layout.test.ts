// The layout generator: the committed files are what the schema gives, `--check` fails (and
// names the files) once the schema changes without regenerating, and a bad schema is refused.
import { spawnSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain ES module script without type declarations
import { validate } from './gen-state-layout.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const FILES = ['wasm/schema/state_layout.json', 'wasm/src/state_layout.h', 'web/src/core/state_layout.ts', 'scripts/state_layout.mjs', 'docs/state-buffer.md'];
const check = (dir: string) => spawnSync(process.execPath, [join(root, 'scripts/gen-state-layout.mjs'), '--check', '--root', dir], { encoding: 'utf8' });
const schema = () => JSON.parse(readFileSync(join(root, 'wasm/schema/state_layout.json'), 'utf8'));

describe('state layout generator', () => {
  it('passes on the committed files and fails on a schema changed without regenerating', () => {
    const dir = mkdtempSync(join(tmpdir(), 'phago-layout-'));
    try {
      for (const f of FILES) {
        mkdirSync(dirname(join(dir, f)), { recursive: true });
        cpSync(join(root, f), join(dir, f));
      }
      expect(check(dir).status).toBe(0);
      const s = schema();
      const agar = s.sections.find((x: { name: string }) => x.name === 'agar');
      agar.fields.push({ word: 6, name: 'age', type: 'f32', unit: 's', doc: 'seconds since it appeared' });
      writeFileSync(join(dir, 'wasm/schema/state_layout.json'), JSON.stringify(s));
      const r = check(dir);
      expect(r.status).toBe(1);
      for (const f of FILES.slice(1)) expect(r.stderr).toContain(`${f} is stale`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('refuses a field that takes a used word, leaves its record or the header table', () => {
    const taken = schema();
    taken.sections[1].fields.push({ word: 3, name: 'other', type: 'u32', doc: 'x' });
    expect(() => validate(taken)).toThrow(/amoebas\.other: word 3 is taken/);
    const outside = schema();
    const stride = outside.sections[1].stride; // one word past the amoeba record
    outside.sections[1].fields.push({ word: stride, name: 'later', type: 'u32', doc: 'x' });
    expect(() => validate(outside)).toThrow(`amoebas.later: word ${stride} outside 0..${stride - 1}`);
    const inTable = schema();
    inTable.header.fields.push({ word: 20, name: 'clash', type: 'u32', doc: 'x' });
    expect(() => validate(inTable)).toThrow(/header\.clash: word 20 is taken/);
    const badType = schema();
    badType.sections[0].fields[0].type = 'f64';
    expect(() => validate(badType)).toThrow(/type f64/);
  });
});
