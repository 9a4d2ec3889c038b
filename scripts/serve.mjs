#!/usr/bin/env node
// Serves the built site (dist/) with `vite preview` on 127.0.0.1 and prints its address.
// Port: $PORT if set, otherwise the first free port from 5173 up. Ctrl-C (SIGINT) or SIGTERM
// stops the server. Run `bash scripts/setup.sh` (or `npm start`) first to build dist/.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const host = '127.0.0.1';
const vite = path.join(root, 'node_modules', 'vite', 'bin', 'vite.js');

function fail(message) {
  console.error(`[serve] error: ${message}`);
  process.exit(1);
}

if (!existsSync(path.join(root, 'dist', 'index.html'))) {
  fail('dist/index.html not found: build the site first with `bash scripts/setup.sh` (or `npm start`)');
}
if (!existsSync(vite)) fail('vite is not installed: run `bash scripts/setup.sh` (or `npm start`)');

function isFree(port) {
  return new Promise((resolve) => {
    const probe = net.createServer();
    probe.once('error', () => resolve(false));
    probe.once('listening', () => probe.close(() => resolve(true)));
    probe.listen(port, host);
  });
}

async function choosePort() {
  if (process.env.PORT) {
    const port = Number(process.env.PORT);
    if (!Number.isInteger(port) || port < 1 || port > 65535) fail(`PORT=${process.env.PORT} is not a port number`);
    if (!(await isFree(port))) fail(`PORT=${port} is already in use on ${host}`);
    return port;
  }
  for (let port = 5173; port < 5273; port++) if (await isFree(port)) return port;
  fail('no free port between 5173 and 5272; set PORT to choose one');
}

function waitForListening(port, child, timeoutMs = 30000) {
  const start = Date.now();
  return new Promise((resolve, reject) => {
    const attempt = () => {
      if (child.exitCode !== null || child.signalCode !== null) return reject(new Error('vite preview exited'));
      const socket = net.connect(port, host);
      socket.once('connect', () => {
        socket.destroy();
        resolve();
      });
      socket.once('error', () => {
        socket.destroy();
        if (Date.now() - start > timeoutMs) reject(new Error(`nothing listening on ${host}:${port} after ${timeoutMs} ms`));
        else setTimeout(attempt, 100);
      });
    };
    attempt();
  });
}

const port = await choosePort();
const child = spawn(process.execPath, [vite, 'preview', '--host', host, '--port', String(port), '--strictPort', '--bypass-lock', '--logLevel', 'warn'], {
  cwd: root,
  stdio: ['ignore', 'inherit', 'inherit'],
});

let stopping = false;
function stop(reason, signal = 'SIGTERM') {
  if (stopping) return;
  stopping = true;
  console.log(`\n[serve] ${reason}: stopping the server`);
  if (child.exitCode === null && child.signalCode === null) child.kill(signal);
  // If vite ignores the signal, do not hang forever.
  setTimeout(() => {
    child.kill('SIGKILL');
  }, 5000).unref();
}
for (const signal of ['SIGINT', 'SIGTERM', 'SIGHUP']) process.on(signal, () => stop(signal, signal));

// `npm start` runs this under `sh -c '... && node scripts/serve.mjs'`; a SIGTERM sent to npm alone
// ends npm and sh but is not passed on. Stop too when the parent process goes away.
const parent = process.ppid;
if (parent > 1) {
  setInterval(() => {
    if (process.ppid !== parent) stop('parent process exited');
  }, 500).unref();
}

child.on('exit', (code, signal) => {
  if (stopping) process.exit(0);
  console.error(`[serve] vite preview exited (${signal ?? `code ${code}`})`);
  process.exit(code || 1);
});

try {
  await waitForListening(port, child);
} catch (err) {
  if (!stopping) {
    child.kill('SIGTERM');
    fail(err.message);
  }
}
if (!stopping) {
  const url = `http://${host}:${port}/`;
  const line = '-'.repeat(url.length + 24);
  console.log(`\n${line}\n  Phago is running at ${url}\n${line}\n  Press Ctrl-C to stop.\n`);
}
