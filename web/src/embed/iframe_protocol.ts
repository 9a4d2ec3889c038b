// The hosted page in an iframe (docs/embedding.md): `?embed=1&allow=<origin>,<origin>` turns on a
// postMessage protocol, version 1.
//   parent → frame  { phago: 1, id?, command: 'pause'|'resume'|'restart'|'snapshot'|'mute'|'optics', options?, muted?, optics? }
//   frame → parent  { phago: 1, reply: <command>, id, ok: true, result? } | { …, ok: false, error }
//                   { phago: 1, event: 'ready'|'score'|'consume'|'gameover'|'error', detail }
// Commands are taken only from the parent window and only from an allow-listed origin; anything
// else is ignored, and so is a message that is not a version-1 command with a usable id; one that
// is, but with a bad field (a misspelt option, a value of the wrong type), is answered ok: false.
// Nothing received is evaluated: the command is looked up in a fixed table. Replies and events go
// to allow-listed origins only.
import { EVENT_NAMES, type PhagoEventName } from './events';
import { OPTION_NAMES, type PhagoOptions } from './options';

export const PROTOCOL_VERSION = 1;
export const COMMANDS = ['pause', 'resume', 'restart', 'snapshot', 'mute', 'optics'] as const;
export type Command = (typeof COMMANDS)[number];

export interface CommandMessage {
  phago: 1;
  id: string | number | null;
  command: Command;
  options?: PhagoOptions;
  /** `mute` only: true (the default) mutes, false unmutes. */
  muted?: boolean;
  /** `optics` only: the imaging mode (the frame checks the name and replies with an error). */
  optics?: string;
}

/** The embed settings from the page's URL, or null when it is not embedded. */
export function embedConfig(search: string): { allow: string[] } | null {
  const q = new URLSearchParams(search);
  if (q.get('embed') !== '1') return null;
  const allow: string[] = [];
  for (const part of (q.get('allow') ?? '').split(',')) {
    const origin = normaliseOrigin(part.trim());
    if (origin && !allow.includes(origin)) allow.push(origin);
  }
  return { allow };
}

/** "https://example.org" for a valid http(s) origin (no path, query or "*"), else null. */
export function normaliseOrigin(text: string): string | null {
  if (!/^https?:\/\/[^/?#*\s]+\/?$/i.test(text)) return null;
  try {
    const u = new URL(text);
    return u.origin === 'null' ? null : u.origin;
  } catch {
    return null;
  }
}

/** A well-formed command message, or null. Only plain data of the documented shape passes. */
export function parseCommand(data: unknown): CommandMessage | null {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return null;
  const m = data as Record<string, unknown>;
  if (m.phago !== PROTOCOL_VERSION) return null;
  if (typeof m.command !== 'string' || !(COMMANDS as readonly string[]).includes(m.command)) return null;
  const id = m.id;
  if (id !== undefined && id !== null && !(typeof id === 'string' && id.length <= 200) && !(typeof id === 'number' && Number.isFinite(id))) return null;
  let options: PhagoOptions | undefined;
  if (m.options !== undefined) {
    if (m.command !== 'restart' || typeof m.options !== 'object' || m.options === null || Array.isArray(m.options)) return null;
    const o: Record<string, string | number> = {};
    for (const [k, v] of Object.entries(m.options as Record<string, unknown>)) {
      // assetsUrl is not accepted from outside: the frame fetches only its own files; sound has its command.
      if (k === 'assetsUrl' || k === 'muted' || !(OPTION_NAMES as readonly string[]).includes(k)) return null;
      if (typeof v !== 'string' && typeof v !== 'number') return null;
      o[k] = v;
    }
    options = o;
  }
  if (m.muted !== undefined && (m.command !== 'mute' || typeof m.muted !== 'boolean')) return null;
  const muted = m.command === 'mute' ? { muted: m.muted !== false } : {};
  if ((m.command === 'optics') !== (typeof m.optics === 'string' && m.optics.length <= 32)) return null;
  const optics = m.command === 'optics' ? { optics: m.optics as string } : {};
  return { phago: 1, id: (id as string | number | undefined) ?? null, command: m.command as Command, ...(options ? { options } : {}), ...muted, ...optics };
}

export interface ProtocolTarget {
  pause(): void;
  resume(): void;
  restart(options?: PhagoOptions): Promise<void> | void;
  snapshot(): unknown;
  mute(muted: boolean): void;
  /** Switches the imaging mode; throws on an unknown name. */
  optics(mode: string): void;
  on(type: PhagoEventName, fn: (detail: unknown) => void): unknown;
}

/** Listens for commands on `win` and forwards `target`'s events to the parent; returns a detach. */
export function listenForCommands(win: Window, allow: readonly string[], target: ProtocolTarget): () => void {
  const parent = win.parent;
  const post = (msg: object, origin?: string) => {
    if (parent === win) return;
    for (const o of origin ? [origin] : allow) {
      try {
        parent.postMessage(msg, o); // dropped by the browser unless the parent is at `o`
      } catch {
        // a closed parent
      }
    }
  };
  const onMessage = async (e: MessageEvent) => {
    if (e.source !== parent || !allow.includes(e.origin)) return;
    const cmd = parseCommand(e.data);
    if (!cmd) {
      // Loaded only for a refused message: the page's first script stays small.
      const fault = (await import('./command_fault')).commandFault(e.data);
      if (fault) post({ phago: PROTOCOL_VERSION, reply: fault.command, id: fault.id, ok: false, error: fault.error }, e.origin);
      return;
    }
    const reply = { phago: PROTOCOL_VERSION, reply: cmd.command, id: cmd.id };
    try {
      let result: unknown;
      if (cmd.command === 'pause') target.pause();
      else if (cmd.command === 'resume') target.resume();
      else if (cmd.command === 'restart') await target.restart(cmd.options);
      else if (cmd.command === 'snapshot') result = target.snapshot();
      else if (cmd.command === 'mute') target.mute(cmd.muted !== false);
      else if (cmd.command === 'optics') target.optics(cmd.optics!);
      post({ ...reply, ok: true, ...(result !== undefined ? { result } : {}) }, e.origin);
    } catch (err) {
      post({ ...reply, ok: false, error: err instanceof Error ? err.message : String(err) }, e.origin);
    }
  };
  const listener = (e: MessageEvent) => void onMessage(e);
  win.addEventListener('message', listener);
  for (const name of EVENT_NAMES) target.on(name, (detail) => post({ phago: PROTOCOL_VERSION, event: name, detail }));
  return () => win.removeEventListener('message', listener);
}
