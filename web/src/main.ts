// Page entry: read ?scene=&seed=, load the core and the scene, build the view, run the loop.
// Every failure ends in a visible message in #error; the page itself stays alive.
import { FrameLoop, type FrameTimings } from './app/frame_loop';
import { takeSnapshot, type Snapshot } from './app/snapshot';
import { parseLaunchParams } from './app/url_params';
import { loadPhagoCore } from './core/phago_core';
import { InputController } from './input/input_controller';
import { Camera } from './render/camera';
import { SceneRenderer } from './render/scene_renderer';

/** Initial view width in world units (a few platelets across the cell). */
const INITIAL_VIEW_WIDTH = 85;

interface PhagoPage {
  snapshot(): Snapshot;
  /** Per-frame CPU timings and draw calls; diagnostic, not part of the stable snapshot. */
  stats(): (FrameTimings & { drawCalls: number }) | null;
}

const $ = (id: string): HTMLElement => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html lacks #${id}`);
  return el;
};
const host = $('view'), loading = $('loading'), errorBox = $('error');

const camera = new Camera(16);
let loop: FrameLoop | null = null;
let renderer: SceneRenderer | null = null;
let error: string | null = null;

function showError(e: unknown): void {
  error = e instanceof Error ? e.message : String(e);
  errorBox.textContent = error;
  errorBox.hidden = false;
  loading.hidden = true;
  loop?.stop();
  console.error(e);
}

// Typed locally: the e2e helpers declare their own (narrower) view of window.phago.
(window as unknown as { phago: PhagoPage }).phago = {
  snapshot: () => takeSnapshot(loop ? loop.latest : null, camera, error),
  stats: () => (loop && renderer ? { ...loop.timings, drawCalls: renderer.drawCalls } : null),
};

async function fetchScene(name: string): Promise<string> {
  const url = `${import.meta.env.BASE_URL}scenes/${name}.json`;
  const res = await fetch(url);
  // Static servers with an SPA fallback answer a missing file with index.html and HTTP 200.
  const html = (res.headers.get('content-type') ?? '').includes('text/html');
  if (!res.ok || html) throw new Error(`scene "${name}" not found: ${url} answered ${res.ok ? 'with a web page, not JSON' : `HTTP ${res.status}`}`);
  return res.text();
}

/** The one field the front end reads from the scene itself (the core validates the rest). */
function backgroundCount(sceneText: string): number {
  const scene = JSON.parse(sceneText) as { background?: { count?: unknown } };
  const count = scene.background?.count;
  return typeof count === 'number' && Number.isFinite(count) && count > 0 ? Math.min(500, Math.floor(count)) : 0;
}

async function start(): Promise<void> {
  const params = parseLaunchParams(location.search);
  const [core, sceneText] = await Promise.all([loadPhagoCore(), fetchScene(params.scene)]);
  // The core validates first, so a malformed scene gets its message naming the field.
  const world = core.createWorld(sceneText, params.seed);
  try {
    world.step(0); // writes the initial state: the dish bounds place the depth layer
    const s = world.state();
    renderer = await SceneRenderer.create({
      host,
      seed: params.seed,
      backgroundCount: backgroundCount(sceneText),
      bounds: { minX: s.boundsMinX, minY: s.boundsMinY, maxX: s.boundsMaxX, maxY: s.boundsMaxY },
    });
  } catch (e) {
    world.destroy();
    throw e;
  }
  camera.setViewport(renderer.width, renderer.height);
  camera.targetZoom = camera.zoom = camera.clampZoom(renderer.width / INITIAL_VIEW_WIDTH);
  const input = new InputController(renderer.canvas);
  loop = new FrameLoop(world, input, camera, renderer, showError);
  loop.start();
  loading.hidden = true;
}

start().catch(showError);
