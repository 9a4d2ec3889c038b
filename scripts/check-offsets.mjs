// Fails when code outside the generated layout files knows a state-buffer word by number
// (docs/state-buffer.md: fields are read and written by name, from wasm/schema/state_layout.json).
// `node scripts/check-offsets.mjs [--root DIR]` lists every hit as file:line and exits 1 if there
// is one (`--root`: another tree, e.g. an old commit's `git archive`).
// It looks for indexing of a view over the buffer with a literal word, e.g. `f[r + 11]`,
// `u32[b + 4]`, `HEAPU32[b + 51]`, `r[14] =`, `put(r + 5, …)`, `f[r]` (word 0 implied), and for the
// old stride guards `stride(…) > 4`. Views are the names the code gives them (below); other arrays
// (meshes, pixels, logs) are not looked at.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

/** Where fields may be numbered: the schema and what is generated from it. */
const ALLOWED = new Set([
  'wasm/schema/state_layout.json',
  'wasm/src/state_layout.h',
  'web/src/core/state_layout.ts',
  'scripts/state_layout.mjs',
  'scripts/gen-state-layout.mjs',
  'scripts/check-offsets.mjs',
  'scripts/check_offsets.test.ts',
]);
const ROOTS = ['web/src', 'wasm/src', 'wasm/tests', 'tests', 'scripts', 'examples'];

// Names of views over the buffer (TypeScript/JS: typed arrays over wasm memory; C++: the
// record pointer, table entry and word vector of the writer and the invariant checks).
const JS_VIEWS = String.raw`(?:HEAPU32|HEAPF32|HEAP32|u32|f32|i32|u|f|h)`;
const CPP_VIEWS = String.raw`(?:r|e|table|entry|words_|words|s)`;
// `…](?!\.)`: not a member access on the element (`e[0].is_number()` is JSON, not the buffer).
const literalOffset = (views) =>
  new RegExp(String.raw`(?<![\w$])${views}\[[^\][]*(?:\+\s*\d+(?![\w$.])|(?<![\w$.])\d+\s*\+)[^\][]*\](?!\.)|(?<![\w])${views}\[\s*\d+\s*\](?!\.)`);
const JS_RULES = [
  [literalOffset(JS_VIEWS), 'a view indexed by a literal word'],
  [new RegExp(String.raw`(?<![\w$])${JS_VIEWS}\[\s*(?:r|rec|b|base|h)\s*\]`), 'a record or header read at its implied word 0'],
  [/\(\s*s\s*,\s*Section\.\w+\s*,\s*\w+\s*,\s*\d+\s*[,)]/, 'a field reader given a literal word'],
  [/(?:\bbase|\bbaseWord|\bheader\(\))\s*\+\s*\d+|\+\s*16\s*\+/, 'a literal word added to the buffer start'],
  [/stride\([^)]*\)\s*>\s*\d+/, 'a stride guard on a literal word'],
];
const CPP_RULES = [
  [literalOffset(CPP_VIEWS), 'a record indexed by a literal word'],
  [/\bput\w*\(\s*r\s*\+\s*\d+/, 'a record written at a literal word'],
  [/\bput\w*\(\s*r\s*,/, 'a record written at its implied word 0'],
];

/** Hits in one file's text: [{ line, text, why }]. */
export function findOffsets(text, path) {
  const rules = /\.(cpp|h)$/.test(path) ? CPP_RULES : JS_RULES;
  const hits = [];
  text.split('\n').forEach((line, i) => {
    const code = line.replace(/\/\/.*$/, ''); // comments may name words ("word 16")
    for (const [re, why] of rules) {
      if (re.test(code)) {
        hits.push({ line: i + 1, text: line.trim(), why });
        break;
      }
    }
  });
  return hits;
}

function* files(dir) {
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    if (e.name === 'node_modules' || e.name === 'generated') continue;
    const p = join(dir, e.name);
    if (e.isDirectory()) yield* files(p);
    else if (/\.(ts|mjs|js|cpp|h)$/.test(e.name)) yield p;
  }
}

export function scan(root) {
  const out = [];
  for (const r of ROOTS.filter((d) => existsSync(join(root, d)))) {
    for (const p of files(join(root, r))) {
      const rel = relative(root, p);
      if (ALLOWED.has(rel)) continue;
      for (const h of findOffsets(readFileSync(p, 'utf8'), rel)) out.push({ file: rel, ...h });
    }
  }
  return out;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const at = process.argv.indexOf('--root');
  const root = at > 0 ? process.argv[at + 1] : fileURLToPath(new URL('..', import.meta.url));
  const hits = scan(root);
  for (const h of hits) console.error(`${h.file}:${h.line}: ${h.why}: ${h.text}`);
  const files = new Set(hits.map((h) => h.file)).size;
  if (hits.length) {
    console.error(
      `${hits.length} numeric state-buffer offsets in ${files} files: read and write fields by name (web/src/core/state_layout.ts, scripts/state_layout.mjs, wasm/src/state_layout.h)`,
    );
    process.exit(1);
  }
  console.log('state buffer offsets: none outside the schema and its generated files');
}
