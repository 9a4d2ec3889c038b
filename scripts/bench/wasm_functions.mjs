// The wasm module's size by function and by section, read from the binary itself: the code
// section's body sizes, named from the module's "name" section (a build with --profiling-funcs,
// which scripts/bench/sizes.mjs makes on the side) and grouped by where each function comes from.
//   node scripts/bench/wasm_functions.mjs <module.wasm> [--top 30]   prints JSON on stdout
import { readFileSync } from 'node:fs';

function leb(bytes, at) {
  let value = 0,
    shift = 0,
    b;
  do {
    b = bytes[at++];
    value += (b & 0x7f) * 2 ** shift;
    shift += 7;
  } while (b & 0x80);
  return [value, at];
}

const SECTION_NAMES = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export', 'start', 'element', 'code', 'data', 'datacount'];

/** Sections (id, name, size) and function bodies (index, size, name or null). */
export function wasmFunctions(bytes) {
  if (bytes[0] !== 0 || bytes[1] !== 0x61 || bytes[2] !== 0x73 || bytes[3] !== 0x6d) throw new Error('not a wasm module');
  const sections = [];
  const names = new Map();
  let importedFunctions = 0;
  const bodies = [];
  let at = 8;
  while (at < bytes.length) {
    const id = bytes[at];
    const [size, start] = leb(bytes, at + 1);
    const end = start + size;
    let name = SECTION_NAMES[id] ?? `section ${id}`;
    if (id === 0) {
      const [n, p] = leb(bytes, start);
      name = `custom "${new TextDecoder().decode(bytes.subarray(p, p + n))}"`;
      if (name === 'custom "name"') readNames(bytes, p + n, end, names);
    } else if (id === 2) {
      let [count, p] = leb(bytes, start);
      for (let i = 0; i < count; i++) {
        let n;
        [n, p] = leb(bytes, p);
        p += n; // module
        [n, p] = leb(bytes, p);
        p += n; // field
        const kind = bytes[p++];
        if (kind === 0) {
          [, p] = leb(bytes, p);
          importedFunctions++;
        } else if (kind === 1) {
          p++;
          const [flags, q] = leb(bytes, p);
          p = q;
          [, p] = leb(bytes, p);
          if (flags & 1) [, p] = leb(bytes, p);
        } else if (kind === 2) {
          const [flags, q] = leb(bytes, p);
          p = q;
          [, p] = leb(bytes, p);
          if (flags & 1) [, p] = leb(bytes, p);
        } else if (kind === 3) p += 2;
        else throw new Error(`unknown import kind ${kind}`);
      }
    } else if (id === 10) {
      let [count, p] = leb(bytes, start);
      for (let i = 0; i < count; i++) {
        const [n, q] = leb(bytes, p);
        bodies.push({ index: importedFunctions + i, size: n + (q - p) });
        p = q + n;
      }
    }
    sections.push({ id, name, size: end - at });
    at = end;
  }
  for (const b of bodies) b.name = names.get(b.index) ?? null;
  return { sections, functions: bodies };
}

function readNames(bytes, at, end, names) {
  while (at < end) {
    const kind = bytes[at];
    const [size, p0] = leb(bytes, at + 1);
    if (kind === 1) {
      let [count, p] = leb(bytes, p0);
      for (let i = 0; i < count; i++) {
        let index, n;
        [index, p] = leb(bytes, p);
        [n, p] = leb(bytes, p);
        names.set(index, new TextDecoder().decode(bytes.subarray(p, p + n)));
        p += n;
      }
    }
    at = p0 + size;
  }
}

/** Where a (demangled, --profiling-funcs) function name comes from. */
export function origin(name) {
  if (!name) return 'unnamed';
  if (/nlohmann|json_abi|basic_json|lexer|parser<|iter_impl|json_sax|from_json|to_json/.test(name)) return 'nlohmann/json';
  if (/^b2|[^a-zA-Z]b2[A-Z]/.test(name)) return 'LiquidFun (Box2D + particles)';
  if (/^phago|phago::/.test(name)) return 'Phago core';
  if (/^std::|^void std::|^bool std::|std::__2/.test(name)) return 'C++ standard library';
  if (
    /^(emmalloc|dlmalloc|dlfree|malloc|free|memcpy|memset|memmove|strlen|sbrk|emscripten|__|_emscripten|stackAlloc|stackSave|stackRestore|printf|snprintf|vsnprintf|fmt_|pop_arg|strtod|strtof|frexp|fmod|sin|cos|atan2|sqrt|exp|log|pow)/.test(
      name,
    )
  )
    return 'libc (musl, emmalloc)';
  return 'other';
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const top = process.argv.includes('--top') ? Number(process.argv[process.argv.indexOf('--top') + 1]) : 30;
  const r = wasmFunctions(readFileSync(process.argv[2]));
  const groups = {};
  for (const f of r.functions) groups[origin(f.name)] = (groups[origin(f.name)] ?? 0) + f.size;
  process.stdout.write(
    JSON.stringify(
      {
        sections: r.sections,
        byOrigin: Object.entries(groups).sort((a, b) => b[1] - a[1]),
        largest: [...r.functions]
          .sort((a, b) => b.size - a.size)
          .slice(0, top)
          .map((f) => [f.size, f.name]),
      },
      null,
      1,
    ) + '\n',
  );
}
