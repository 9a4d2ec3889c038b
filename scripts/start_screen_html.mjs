// The start screen in index.html (issue 14: visible within 0.3 s of navigation): a vite plugin
// that writes the instance's box with the start screen into the page's #view, from the same
// markup the app builds (web/src/ui/start_screen_view.ts), and the page's first script
// (web/src/ui/start_prefill.ts) into its head: a classic script, deferred and render-blocking, so
// the first paint waits for it (1.6 kB gzip) but not for the app's chunks, and shows what the app
// will show. The stylesheet comes with the page's own (web/src/main.ts imports ui.css).
import { createHash } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import { build, runnerImport } from 'vite';

const src = (path) => fileURLToPath(new URL(`../web/src/ui/${path}`, import.meta.url));

/** The box and start screen as index.html holds them, from the app's own markup modules. */
async function pageMarkup() {
  const inline = { configFile: false, logLevel: 'warn' };
  const { module: view } = await runnerImport(src('start_screen_view.ts'), inline);
  const { module: markup } = await runnerImport(src('markup.ts'), inline);
  return markup.toHtml(view.boxMarkup(view.FIRST_LOOK, true));
}

/** The first script as one classic file (no imports), minified. */
async function buildPrefill() {
  const out = await build({
    configFile: false,
    logLevel: 'warn',
    build: { write: false, target: 'es2022', minify: true, lib: { entry: src('start_prefill.ts'), formats: ['iife'], name: 'phagoStart', fileName: 'start' } },
  });
  const chunk = (Array.isArray(out) ? out : [out]).flatMap((o) => o.output ?? []).find((c) => c.type === 'chunk');
  if (!chunk) throw new Error('start_screen_html: the first script was not built');
  return chunk.code;
}

export function startScreenHtml() {
  let serve = false;
  let file = '';
  let code = '';
  return {
    name: 'phago-start-screen-html',
    configResolved(config) {
      serve = config.command === 'serve';
    },
    async buildStart() {
      if (serve) return;
      code = await buildPrefill();
      file = `assets/start-${createHash('sha256').update(code).digest('hex').slice(0, 8)}.js`;
    },
    generateBundle() {
      if (code) this.emitFile({ type: 'asset', fileName: file, source: code });
    },
    transformIndexHtml: {
      order: 'post',
      async handler(html, ctx) {
        if (ctx.path !== '/index.html') return html;
        const shell = '<div id="view"></div>';
        if (!html.includes(shell)) throw new Error(`start_screen_html: index.html has no ${shell}`);
        // In dev the first script is a module (deferred as the built one is).
        const script = serve
          ? '<script type="module" blocking="render" src="/web/src/ui/start_prefill.ts"></script>'
          : `<script defer blocking="render" src="./${file}"></script>`;
        return html.replace(shell, `<div id="view">${await pageMarkup()}</div>`).replace('</title>', `</title>\n    ${script}`);
      },
    },
  };
}
