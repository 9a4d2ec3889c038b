// Decoder for the flat state buffer the core rewrites every step (docs/state-buffer.md, layout v1).
// It reads wasm memory in place through views over the same ArrayBuffer; no call crosses the
// boundary per body and nothing is allocated per frame. Views are rebuilt only when memory grows
// (growth replaces the ArrayBuffer), and the base address is re-read after every step. The typed
// readers by name come from the schema (StateLayoutReader in the generated state_layout.ts).
import {
  HEADER_WORDS,
  HeaderWord,
  SECTION_COUNT,
  SECTION_TABLE,
  STATE_MAGIC,
  STATE_VERSION,
  STRIDE,
  StateLayoutReader,
  TABLE_ENTRY_WORDS,
  TableEntry,
  type Section,
} from './state_layout';

export class StateBufferError extends Error {
  override name = 'StateBufferError';
}

/** Where the state lives: the module's memory (which may be replaced) and the buffer address. */
export interface StateSource {
  memory(): ArrayBuffer;
  address(): number;
}

export class StateBuffer extends StateLayoutReader {
  private buffer: ArrayBuffer | null = null;

  constructor(private readonly source: StateSource) {
    super();
  }

  /** Re-reads the address and the header; call after every step. Throws on a foreign layout or
   * on records shorter than this decoder knows (the page's core is built with it). */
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
    if (b + HEADER_WORDS > u.length) throw new StateBufferError('state buffer header lies outside wasm memory');
    const magic = u[b + HeaderWord.magic]!,
      version = u[b + HeaderWord.version]!;
    if (magic !== STATE_MAGIC) {
      throw new StateBufferError(`state buffer magic is 0x${magic.toString(16)}, expected 0x${STATE_MAGIC.toString(16)} ("PHAG")`);
    }
    if (version !== STATE_VERSION) {
      throw new StateBufferError(`state buffer layout version ${version} is not supported (this decoder reads version ${STATE_VERSION})`);
    }
    const header = u[b + HeaderWord.headerWords]!,
      total = u[b + HeaderWord.totalWords]!;
    if (header < HEADER_WORDS || total < header || b + total > u.length) {
      throw new StateBufferError(`state buffer sizes are inconsistent (header ${header} words, total ${total})`);
    }
    for (let s = 0; s < SECTION_COUNT; s++) {
      const e = b + SECTION_TABLE + s * TABLE_ENTRY_WORDS;
      const offset = u[e + TableEntry.offset]!,
        count = u[e + TableEntry.count]!,
        stride = u[e + TableEntry.stride]!;
      if (count > 0 && (stride < STRIDE[s]! || offset + count * stride > total)) {
        throw new StateBufferError(`state buffer section ${s} (offset ${offset}, count ${count}, stride ${stride}) is malformed`);
      }
      this.off[s] = b + offset;
      this.cnt[s] = count;
      this.str[s] = stride;
    }
    return this;
  }

  /** Word index of the buffer's start in wasm memory. */
  get baseWord(): number {
    return this.base;
  }

  count(section: Section): number {
    return this.cnt[section]!;
  }
  stride(section: Section): number {
    return this.str[section]!;
  }
  /** Absolute word index of a record, for hot loops that read f32/u32 directly at `XWord` offsets. */
  record(section: Section, i: number): number {
    return this.off[section]! + i * this.str[section]!;
  }
}
