// Page entry: read the URL, check the browser can run Phago, load the wasm core (with progress),
// the quality levels and the scene, then hand over to the session (app/session.ts). Every failure
// ends in a visible message in #error; the page itself stays alive.
import type { InputLogDoc } from './app/input_log';
import { parseQualityDoc, type QualityDoc } from './app/quality';
import { Session, type SessionStats } from './app/session';
import { browserStore, defaultSettings, loadSettings } from './app/settings';
import { takeSnapshot, type Snapshot } from './app/snapshot';
import { parseLaunchParams, type LaunchParams } from './app/url_params';
import { loadPhagoCore, wasmAssetUrl, type PhagoCore } from './core/phago_core';
import { Camera } from './render/camera';
import { Ui } from './ui/ui';

interface PhagoPage {
  snapshot(): Snapshot;
  /** Per-frame CPU timings, draw calls and the active quality level; diagnostic, not part of the
   * stable snapshot. */
  stats(): SessionStats | null;
  /** The current world's input log (docs/replay.md): replaying it reproduces the state hash. */
  inputLog(): InputLogDoc | null;
}

let session: Session | null = null;
let error: string | null = null;
let params: LaunchParams | null = null;
const idleCamera = new Camera(16);

const ui = new Ui({
  choose: (m) => session?.choose(m),
  resume: () => session?.resume(),
  restart: () => session?.restart(),
  newDish: () => session?.newDish(),
  menu: () => session?.menu(),
  pause: () => session?.pause('user'),
  changeSettings: (p) => session?.changeSettings(p),
  consumeButton: (h) => session?.consumeButton(h),
});

function fail(e: unknown): void {
  error = e instanceof Error ? e.message : String(e);
  session?.stop();
  ui.showFatal(error);
  console.error(e);
}

// Typed locally: the e2e helpers declare their own (narrower) view of window.phago.
(window as unknown as { phago: PhagoPage }).phago = {
  snapshot: () =>
    session
      ? session.snapshot(error)
      : takeSnapshot({
          state: null, camera: idleCamera, error, notice: null, mode: params?.mode ?? 'simulation', appState: 'menu',
          score: 0, timeLeft: null, timeLimit: null, best: null, seed: params?.seed ?? 1, scene: null,
          hashAtStart: null, quality: null, qualityAuto: false, hints: false,
        }),
  stats: () => session?.stats() ?? null,
  inputLog: () => session?.inputLog() ?? null,
};

async function fetchText(url: string, what: string): Promise<string> {
  const res = await fetch(url);
  // Static servers with an SPA fallback answer a missing file with index.html and HTTP 200.
  const html = (res.headers.get('content-type') ?? '').includes('text/html');
  if (!res.ok || html) throw new Error(`${what} not found: ${url} answered ${res.ok ? 'with a web page, not JSON' : `HTTP ${res.status}`}`);
  return res.text();
}

const fetchScene = (name: string) => fetchText(`${import.meta.env.BASE_URL}scenes/${name}.json`, `scene "${name}"`);

async function fetchQuality(): Promise<QualityDoc> {
  return parseQualityDoc(await fetchText(`${import.meta.env.BASE_URL}quality.json`, 'quality levels (quality.json)'));
}

/** Fetches the .wasm with download progress, then instantiates the core from the bytes. */
async function loadCore(progress: (f: number) => void): Promise<PhagoCore> {
  const url = wasmAssetUrl();
  if (!url || typeof ReadableStream === 'undefined') return loadPhagoCore();
  const res = await fetch(url);
  if (!res.ok || !res.body) throw new Error(`the physics core (${url}) could not be loaded: HTTP ${res.status}`);
  const total = Number(res.headers.get('content-length') ?? 0);
  const reader = res.body.getReader();
  const chunks: Uint8Array[] = [];
  let received = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    received += value.length;
    if (total > 0) progress(Math.min(1, received / total));
  }
  const bytes = new Uint8Array(received);
  let at = 0;
  for (const c of chunks) {
    bytes.set(c, at);
    at += c.length;
  }
  progress(1);
  return loadPhagoCore({ wasmBinary: bytes });
}

function webAssemblyAvailable(): boolean {
  return typeof WebAssembly === 'object' && typeof WebAssembly.instantiate === 'function' && typeof WebAssembly.Module === 'function';
}

async function start(): Promise<void> {
  params = parseLaunchParams(location.search);
  if (!webAssemblyAvailable()) {
    throw new Error(
      'This browser cannot run WebAssembly, which Phago needs for its physics. Use a current version of Chrome, Edge, Firefox or Safari, ' +
        'or turn WebAssembly back on if a security setting disabled it, then reload.',
    );
  }
  const progress = (f: number, label: string) => ui.loading.progress(f, label);
  progress(0.02, 'Loading the physics core…');
  const [core, qualityDoc] = await Promise.all([
    loadCore((f) => progress(0.02 + 0.73 * f, 'Loading the physics core…')),
    fetchQuality(),
  ]);
  progress(0.76, 'Loading the dish…');
  const store = browserStore();
  const prefersReduced = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  session = new Session({
    core, qualityDoc, params, ui, store,
    host: document.getElementById('view')!,
    settings: loadSettings(store, defaultSettings(prefersReduced)),
    fetchScene,
    fail,
  });
  await session.boot(progress);
  ui.loading.hide();
}

start().catch(fail);
