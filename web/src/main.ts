// Page entry: the standalone page is one Phago instance (web/src/embed/app.ts) filling #view, with
// its launch parameters from the URL. Every failure ends in a visible message in #error; the page
// itself stays alive. With ?embed=1&allow=<origins> it also speaks the iframe protocol
// (web/src/embed/iframe_protocol.ts, docs/embedding.md).
import type { InputLogDoc } from './app/input_log';
import type { SessionStats } from './app/session';
import type { Snapshot } from './app/snapshot';
import { parseLaunchParams, parseMuted, unknownParamsNotice, type LaunchParams } from './app/url_params';
import { PhagoApp, defaultAssetsUrl } from './embed/app';
import { embedConfig, listenForCommands } from './embed/iframe_protocol';
import { mergeOptions, opticsOption, validateOptions, type PhagoOptions } from './embed/options';
import './page.css';
// The UI's stylesheet, linked, so the start screen index.html holds is painted with it (embeds adopt
// it instead: embed/mount.ts).
import './ui/ui.css';

/** window.phago on the standalone page (docs/snapshot.md); the e2e tests use this type. */
export interface PhagoPage {
  snapshot(): Snapshot;
  /** Per-frame CPU timings, draw calls and the active quality level; diagnostic, not part of the
   * stable snapshot. */
  stats(): SessionStats | null;
  /** The current world's input log (docs/replay.md): replaying it reproduces the state hash. */
  inputLog(): InputLogDoc | null;
}

let params: LaunchParams | null = null;
let muted: boolean | null = null;
let initialError: unknown;
try {
  params = parseLaunchParams(location.search);
  // ?muted=1 / ?muted=0 (the hosted page in an iframe): start muted or not, over the saved setting.
  muted = parseMuted(location.search);
} catch (e) {
  initialError = e;
}

const app = new PhagoApp(document.getElementById('view')!, {
  params: params ?? { scene: null, seed: 1, mode: null, timeLimit: 90, quality: null, optics: null, experiment: null },
  assetsUrl: defaultAssetsUrl(),
  windowKeys: true,
  updateUrl: true,
  lenientQuality: true,
  initialError,
  notice: unknownParamsNotice(location.search),
  muted,
});

(window as unknown as { phago: PhagoPage }).phago = {
  snapshot: () => app.snapshot(),
  stats: () => app.stats(),
  inputLog: () => app.inputLog(),
};

const embed = embedConfig(location.search);
if (embed) {
  const current = () => app.config.params;
  listenForCommands(window, embed.allow, {
    pause: () => app.running?.pause('user'),
    resume: () => app.running?.resume(),
    restart: async (options?: PhagoOptions) => {
      if (!options) return app.running?.restart();
      const p = current();
      const base: PhagoOptions = {
        mode: p.mode,
        scene: p.scene,
        seed: p.seed,
        timeLimit: p.timeLimit,
        quality: p.quality,
        optics: p.optics,
        experiment: p.experiment,
      };
      await app.relaunch(validateOptions(mergeOptions(base, options)));
    },
    snapshot: () => app.snapshot(),
    mute: (muted) => app.setMuted(muted),
    optics: (mode) => app.setOptics(opticsOption(mode)),
    on: (type, fn) => app.events.on(type, fn),
  });
}
