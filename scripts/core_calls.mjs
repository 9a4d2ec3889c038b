// Calls into the wasm core's Emscripten module `m`, shared by the Node scripts and the browser
// replay page (plain JavaScript): a text in wasm memory for the length of one call, and a C API
// return code checked, with the core's own message on failure.

/** Calls `f(pointer, byteLength)` with `text` as UTF-8 in wasm memory, freed afterwards. */
export function withString(m, text, f) {
  const n = m.lengthBytesUTF8(text),
    p = m._malloc(n + 1);
  m.stringToUTF8(text, p, n + 1);
  try {
    return f(p, n);
  } finally {
    m._free(p);
  }
}

/** `rc` when it is not an error code; otherwise throws `what: <phago_last_error()>`. */
export function checked(m, rc, what) {
  if (rc < 0) throw new Error(`${what}: ${m.UTF8ToString(m._phago_last_error())}`);
  return rc;
}
