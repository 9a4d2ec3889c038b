// Step cost of two native builds against each other (issue 13's "at most 5 % above today's"):
// `phago_bench cost` runs of the two binaries interleaved (A, B, A, B, ...) per level and round,
// so a load that moves on a shared machine moves both; the median of each side, their ratio, and
// the median of the rounds' own ratios (each round's two runs are next to each other in time).
//   node scripts/bench/cost_ratio.mjs <baseline phago_bench> <candidate phago_bench> [rounds] [seconds] [scene] [levels]
// Levels are the entries of public/quality.json (all, or those named, comma-separated), written to
// a temporary file each.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';

const [base, cand, roundsArg = '5', secondsArg = '20', scene = 'public/scenes/demo.json', only] = process.argv.slice(2);
if (!base || !cand) {
  console.error('usage: cost_ratio.mjs <baseline phago_bench> <candidate phago_bench> [rounds] [seconds] [scene] [levels]');
  process.exit(2);
}
const rounds = Number(roundsArg);
const dir = mkdtempSync(join(tmpdir(), 'phago-cost-'));
const named = (l) => !only || only.split(',').includes(l.name);
const levels = JSON.parse(readFileSync('public/quality.json', 'utf8'))
  .levels.filter(named)
  .map((l) => {
    const file = join(dir, `${l.name}.json`);
    writeFileSync(file, JSON.stringify(l));
    return { name: l.name, file };
  });
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const run = (bin, file) => JSON.parse(execFileSync(bin, ['cost', scene, file, secondsArg], { encoding: 'utf8' }));

const load0 = loadavg()[0];
const rows = [];
for (const { name, file } of levels) {
  const a = [],
    b = [];
  const info = {};
  for (let r = 0; r < rounds; ++r) {
    // Alternate which goes first, so neither always runs on a warmer (or busier) machine.
    const order =
      r % 2
        ? [
            ['b', cand],
            ['a', base],
          ]
        : [
            ['a', base],
            ['b', cand],
          ];
    for (const [side, bin] of order) {
      const out = run(bin, file);
      (side === 'a' ? a : b).push(out.msPerFrame);
      info[side] = out;
    }
  }
  const row = {
    level: name,
    baseMs: median(a),
    candMs: median(b),
    ratio: median(b) / median(a),
    pairedRatio: median(a.map((x, i) => b[i] / x)),
    baseBodies: info.a.dynamicBodies,
    candBodies: info.b.dynamicBodies,
  };
  rows.push(row);
  console.log(
    `${name.padEnd(7)} base ${row.baseMs.toFixed(3)} ms  cand ${row.candMs.toFixed(3)} ms  ` +
      `ratio ${row.ratio.toFixed(3)} (${(100 * (row.ratio - 1)).toFixed(1)} %)  paired ${row.pairedRatio.toFixed(3)}  ` +
      `base [${a.map((x) => x.toFixed(3)).join(' ')}] cand [${b.map((x) => x.toFixed(3)).join(' ')}]`,
  );
}
console.log(JSON.stringify({ rounds, seconds: Number(secondsArg), scene, loadBefore: load0, loadAfter: loadavg()[0], rows }));
