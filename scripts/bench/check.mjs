// Checks that a bench result (performance.json) has every field, each a finite number where a
// number belongs: `node scripts/bench/check.mjs <performance.json>`. npm test runs it on --quick.
import { readFileSync } from 'node:fs';

const r = JSON.parse(readFileSync(process.argv[2], 'utf8'));
const problems = [];
const num = (v, path) => {
  if (typeof v !== 'number' || !Number.isFinite(v)) problems.push(`${path} is ${JSON.stringify(v)}`);
};
for (const level of r.levels) {
  const a = r.accuracy?.[level];
  for (const k of [
    'areaDrift',
    'maxStretch',
    'leaksPerMinute',
    'returnError',
    'pathDeviation',
    'energyDrift',
    'roundness',
    'squeezeGap',
    'squeezePassed',
    'squeezeSeconds',
    'squeezeAreaDrift',
    'squeezeElongation',
    'squeezeOutside',
  ])
    num(a?.[k], `accuracy.${level}.${k}`);
  const c = r.cost?.[level];
  for (const build of ['native', 'wasm']) for (const k of ['medianMs', 'p95Ms', 'dynamicBodies']) num(c?.[build]?.[k], `cost.${level}.${build}.${k}`);
  num(c?.wasmOverNative, `cost.${level}.wasmOverNative`);
}
for (const k of [
  'areaDrift',
  'maxStretch',
  'leaksPerMinute',
  'returnError',
  'x10',
  'y10',
  'energyRatio',
  'roundness',
  'squeezeGap',
  'squeezePassed',
  'squeezeSeconds',
  'squeezeAreaDrift',
  'squeezeElongation',
  'squeezeOutside',
])
  num(r.reference?.[k], `reference.${k}`);
if (!Array.isArray(r.table41) || r.table41.length === 0) problems.push('table41 is empty');
for (const [i, t] of (r.table41 ?? []).entries()) for (const k of ['platelets', 'dynamicBodies', 'nativeMs', 'wasmMs']) num(t[k], `table41[${i}].${k}`);
for (const build of ['native', 'wasm']) for (const k of ['medianMs', 'p95Ms', 'dynamicBodies']) num(r.bigDish?.[build]?.[k], `bigDish.${build}.${k}`);
for (const k of ['playerDistance', 'wasmHash', 'nativeHash']) num(r.divergence?.[k], `divergence.${k}`);
if (!Array.isArray(r.page) || r.page.length === 0) problems.push('page is empty');
for (const [i, p] of (r.page ?? []).entries()) {
  num(p.stats?.stepMsPerStep, `page[${i}].stats.stepMsPerStep`);
  num(p.stats?.updateMs, `page[${i}].stats.updateMs`);
  num(p.stats?.renderMs, `page[${i}].stats.renderMs`);
  num(p.loadToFirstFrameMs, `page[${i}].loadToFirstFrameMs`);
  num(p.bodies, `page[${i}].bodies`);
}
for (const k of ['wasm', 'wasmGzip', 'firstFrameJs', 'firstFrameJsGzip', 'allJsGzip']) num(r.sizes?.[k], `sizes.${k}`);
for (const page of ['simulation', 'game', 'start screen']) {
  num(r.startup?.pages?.[page]?.medianMs, `startup.${page}.medianMs`);
  num(r.startup?.pages?.[page]?.jsBeforeReadyGzip, `startup.${page}.jsBeforeReadyGzip`);
}
for (const page of ['simulation', 'game'])
  for (const k of ['network', 'wasm compile', 'world creation', 'renderer creation', 'first draw'])
    num(r.startup?.pages?.[page]?.phases?.[k], `startup.${page}.phases.${k}`);
if (problems.length) {
  console.error(`bench result is missing fields:\n  ${problems.join('\n  ')}`);
  process.exit(1);
}
console.log(`bench result complete: ${r.levels.length} levels, ${r.table41.length} table rows, ${r.page.length} page runs`);
