// Start-up milestones as performance marks (`phago:*`), so a profile or the start-up bench
// (scripts/bench/startup.mjs) can split the first second into network, wasm compile, world
// creation, renderer creation and first draw, and say when the app's start screen took over the one
// index.html painted. Only the first of each name counts: a relaunch or a second instance on the
// page does not move them.
export type StartupMark = 'start-screen' | 'wasm-fetched' | 'core-ready' | 'world-created' | 'renderer-created' | 'first-frame';

export function markStartup(name: StartupMark): void {
  if (typeof performance === 'undefined' || typeof performance.mark !== 'function') return;
  if (performance.getEntriesByName(`phago:${name}`, 'mark').length === 0) performance.mark(`phago:${name}`);
}
