// Download sizes of the built site (dist/), deterministic: the wasm core gzip, and the JavaScript
// needed for the first frame gzip (the page's entry chunk, everything it imports statically, the
// dynamic imports made before the first frame: every dynamic import except the chunks
// scripts/bench/size_budget.json lists as loaded later or never, e.g. Pixi's WebGPU and Canvas
// renderers, and the worker scripts the page starts at once, again except those the budget lists), with a breakdown by module (build/bundle-stats.json, written by vite.config.ts) and
// the wasm by section and by function origin (names from a --profiling-funcs build when present).
//   node scripts/bench/sizes.mjs            prints the JSON on stdout
//   node scripts/bench/sizes.mjs --check    fails when a size exceeds its budget (npm test)
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { origin, wasmFunctions } from './wasm_functions.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const gz = (bytes) => gzipSync(bytes, { level: 9 }).length;
export const budget = JSON.parse(readFileSync(join(root, 'scripts/bench/size_budget.json'), 'utf8'));

/** Sizes and breakdowns of dist/ (run after the site build). */
export function sizes() {
  const stats = JSON.parse(readFileSync(join(root, 'build/bundle-stats.json'), 'utf8'));
  const html = readFileSync(join(root, 'dist/index.html'), 'utf8');
  const entryFile = html.match(/<script type="module"[^>]*src="\.\/([^"]+)"/)?.[1];
  const byFile = new Map(stats.chunks.map((c) => [c.file, c]));
  if (!entryFile || !byFile.has(entryFile)) throw new Error(`the page's entry script (${entryFile}) is not in build/bundle-stats.json: rebuild the site`);
  const later = budget.notBeforeFirstFrame.map((p) => new RegExp(p));
  const needed = new Set();
  const visit = (file) => {
    if (needed.has(file)) return;
    needed.add(file);
    const c = byFile.get(file);
    for (const f of c.imports) visit(f);
    for (const f of c.dynamicImports) if (!later.some((r) => r.test(f))) visit(f);
  };
  visit(entryFile);
  const chunks = [...needed, ...(stats.workers ?? []).filter((f) => !later.some((r) => r.test(f)))].sort().map((file) => {
    const bytes = readFileSync(join(root, 'dist', file));
    return { file, bytes: bytes.length, gzip: gz(bytes) };
  });
  // Modules by package (or our folder), shares of the rendered (pre-minification) code.
  const groups = {};
  let rendered = 0;
  for (const file of needed) {
    // (Worker scripts have no module list; they count in the total only.)
    for (const [id, n] of Object.entries(byFile.get(file).modules)) {
      const k = id.includes('node_modules/')
        ? id.replace(/.*node_modules\/(pixi\.js\/lib\/[^/]+\/?[^/]*|[^/]+).*/, '$1').replace(/\.mjs$/, '')
        : id.replace(/\/[^/]*$/, '');
      groups[k] = (groups[k] ?? 0) + n;
      rendered += n;
    }
  }
  const jsGzip = chunks.reduce((s, c) => s + c.gzip, 0);
  const moduleGzip = chunks.filter((c) => needed.has(c.file)).reduce((s, c) => s + c.gzip, 0);
  const modules = Object.entries(groups)
    .sort((a, b) => b[1] - a[1])
    .map(([name, n]) => ({ name, rendered: n, gzipShare: Math.round((n / rendered) * moduleGzip) }));

  const wasmFile = readdirSync(join(root, 'dist/assets')).find((f) => /^phago_core-.*\.wasm$/.test(f));
  const wasm = readFileSync(join(root, 'dist/assets', wasmFile));
  const w = wasmFunctions(wasm);
  // Function names come from the analysis build (same sources and flags plus --profiling-funcs).
  const named = join(root, 'build/wasm-names/phago_core.wasm');
  const namedFns = existsSync(named) ? wasmFunctions(readFileSync(named)).functions : null;
  const byOrigin = {};
  if (namedFns) for (const f of namedFns) byOrigin[origin(f.name)] = (byOrigin[origin(f.name)] ?? 0) + f.size;
  return {
    wasm: wasm.length,
    wasmGzip: gz(wasm),
    wasmSections: w.sections.map((s) => ({ name: s.name, bytes: s.size })),
    wasmCodeByOrigin: namedFns
      ? Object.entries(byOrigin)
          .sort((a, b) => b[1] - a[1])
          .map(([name, bytes]) => ({ name, bytes }))
      : null,
    wasmLargestFunctions: namedFns
      ? [...namedFns]
          .sort((a, b) => b.size - a.size)
          .slice(0, 12)
          .map((f) => ({ name: f.name, bytes: f.size }))
      : null,
    firstFrameJs: chunks.reduce((s, c) => s + c.bytes, 0),
    firstFrameJsGzip: jsGzip,
    firstFrameChunks: chunks,
    firstFrameModules: modules,
    allJsGzip: [...stats.chunks.map((c) => c.file), ...(stats.workers ?? [])]
      .filter((f) => f.endsWith('.js'))
      .reduce((s, f) => s + gz(readFileSync(join(root, 'dist', f))), 0),
  };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const s = sizes();
  if (!process.argv.includes('--check')) {
    process.stdout.write(JSON.stringify(s, null, 1) + '\n');
  } else {
    const over = [];
    if (s.wasmGzip > budget.wasmGzip) over.push(`wasm ${s.wasmGzip} bytes gzip > budget ${budget.wasmGzip}`);
    if (s.firstFrameJsGzip > budget.firstFrameJsGzip)
      over.push(
        `first-frame JavaScript ${s.firstFrameJsGzip} bytes gzip > budget ${budget.firstFrameJsGzip} (${s.firstFrameChunks.map((c) => c.file).join(', ')})`,
      );
    if (over.length) {
      console.error(`size budget exceeded (scripts/bench/size_budget.json):\n  ${over.join('\n  ')}`);
      process.exit(1);
    }
    console.log(
      `sizes within budget: wasm ${s.wasmGzip} / ${budget.wasmGzip} bytes gzip, first-frame JavaScript ${s.firstFrameJsGzip} / ${budget.firstFrameJsGzip} bytes gzip (${s.firstFrameChunks.length} chunks)`,
    );
  }
}
