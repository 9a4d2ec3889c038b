// A tiny static server for tests/golden/replay.html: serves the repository's golden logs, scenes,
// replay loop and generated wasm core (read-only, only those folders) on 127.0.0.1 at a free port.
import { readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const ALLOWED = ['/tests/golden/', '/public/scenes/', '/scripts/', '/web/src/core/generated/'];
const TYPES = { html: 'text/html', mjs: 'text/javascript', js: 'text/javascript', json: 'application/json', wasm: 'application/wasm' };

/** Starts the server; resolves to its base URL and a close function. */
export async function startStaticServer() {
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const type = TYPES[path.split('.').pop() ?? ''];
    if (path.includes('..') || !type || !ALLOWED.some((a) => path.startsWith(a))) {
      res.writeHead(404).end();
      return;
    }
    try {
      const body = await readFile(`${root}${path.slice(1)}`);
      res.writeHead(200, { 'content-type': type, 'cache-control': 'no-store' }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}`, close: () => new Promise((ok) => server.close(ok)) };
}
