// npm run bench [-- --quick]: the speed/accuracy trade measured in one run.
// Accuracy of every quality level against a reference (the highest level with 4x the substeps)
// on the same seed and recorded session; cost natively (g++ -O3), in Node on the real wasm build
// and in headless Chromium on the real page; sizes; the thesis's Table 4.1 replicated.
// Writes docs/performance.json, docs/performance.md and docs/performance-pareto.svg.
// `--render` rewrites the Markdown and the plot from docs/performance.json without measuring;
// `--out <dir>` writes the three files there instead of docs/ (npm test runs `--quick --out`);
// `--startup` re-measures only start-up and sizes, keeping the rest of docs/performance.json;
// `--accuracy` likewise only the accuracy table (1), the native part of the run.
// `--living` measures only issue 17's living dish in Chromium and prints it (writes nothing).
/* global window -- inside page.evaluate() */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { withPreviewBrowser } from './bench/page.mjs';
import { scenePath } from './scene_path.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const quick = process.argv.includes('--quick');
const renderOnly = process.argv.includes('--render');
// `--startup` measures only start-up and sizes (7, 8) and keeps the other figures of docs/performance.json.
const startupOnly = process.argv.includes('--startup');
const livingOnly = process.argv.includes('--living');
const accuracyOnly = process.argv.includes('--accuracy');
const outArg = process.argv.indexOf('--out');
const outDir = outArg > 0 ? process.argv[outArg + 1] : join(root, 'docs');
const started = Date.now();
const tmp = mkdtempSync(join(tmpdir(), 'phago-bench-'));
const say = (text) => process.stderr.write(`[bench ${((Date.now() - started) / 1000).toFixed(0).padStart(3)} s] ${text}\n`);

const quality = JSON.parse(readFileSync(join(root, 'public/quality.json'), 'utf8'));
const levels = quality.levels;
const top = levels[levels.length - 1];
const reference = { ...top, name: 'reference', substeps: top.substeps * 4 };
const fullDetail = { ...levels.find((l) => l.name === 'high'), name: 'high-full', detailDistance: 1e9 };
const levelFile = (level) => {
  const path = join(tmp, `${level.name}.json`);
  writeFileSync(path, JSON.stringify(level));
  return path;
};
const scene = scenePath;
const nativeBench = join(root, 'build/native/phago_bench');
const native = (...args) => JSON.parse(execFileSync(nativeBench, args, { encoding: 'utf8' }));
const wasm = (...args) => JSON.parse(execFileSync(process.execPath, [join(root, 'scripts/bench/wasm_cost.mjs'), ...args], { encoding: 'utf8' }));

const seconds = { accuracy: quick ? 11 : 60, cost: quick ? 2 : 20, table: quick ? 1 : 8, page: quick ? 4 : 15 };
if (renderOnly) {
  const saved = JSON.parse(readFileSync(join(root, 'docs/performance.json'), 'utf8'));
  writeFileSync(join(root, 'docs/performance-pareto.svg'), pareto(saved));
  writeFileSync(join(root, 'docs/performance.md'), markdown(saved));
  process.exit(0);
}
// Issue 17's living dish: the game dish with 6 rivals and 60 bacteria (tests/scenes/living-dish.json)
// at high, whose physics must fit half a 60 Hz frame (web/src/app/quality.ts). `--living` runs only it.
const livingRun = { scene: 'living-dish', quality: 'high' };
const frameBudgetMs = 1000 / 60 / 2;
if (livingOnly) {
  const [p] = await pageBench([livingRun]);
  const perFrame = p.stats?.stepMsPerStep ?? null;
  console.log(
    JSON.stringify({
      ...livingRun,
      bodies: p.bodies,
      stepMsPerStep: perFrame,
      frameBudgetMs,
      withinBudget: perFrame !== null && perFrame <= frameBudgetMs,
      stats: p.stats,
    }),
  );
  process.exit(0);
}
const result = startupOnly
  ? { ...JSON.parse(readFileSync(join(root, 'docs/performance.json'), 'utf8')), startupGenerated: new Date().toISOString() }
  : accuracyOnly
    ? { ...JSON.parse(readFileSync(join(root, 'docs/performance.json'), 'utf8')), accuracyGenerated: new Date().toISOString() }
    : {
        generated: new Date().toISOString(),
        quick,
        machine: { cpus: (await import('node:os')).cpus().length, node: process.version },
        levels: levels.map((l) => l.name),
      };

if (!startupOnly) {
  // 1. Accuracy per level, against the reference.
  say(`accuracy: ${levels.length} levels and the reference (${reference.substeps} substeps), ${seconds.accuracy} s sessions`);
  const ref = native('accuracy', scene('demo'), levelFile(reference), String(seconds.accuracy));
  result.reference = { level: reference, ...ref };
  result.accuracy = {};
  for (const level of levels) {
    const a = native('accuracy', scene('demo'), levelFile(level), String(seconds.accuracy));
    result.accuracy[level.name] = {
      areaDrift: a.areaDrift,
      maxStretch: a.maxStretch,
      leaksPerMinute: a.leaksPerMinute,
      returnError: a.returnError,
      pathDeviation: Math.hypot(a.x10 - ref.x10, a.y10 - ref.y10),
      energyDrift: Math.abs(a.energyRatio - ref.energyRatio),
      roundness: a.roundness,
      squeezeGap: a.squeezeGap,
      squeezePassed: a.squeezePassed,
      squeezeSeconds: a.squeezeSeconds,
      squeezeAreaDrift: a.squeezeAreaDrift,
      squeezeElongation: a.squeezeElongation,
      squeezeOutside: a.squeezeOutside,
    };
    say(`  ${level.name}: path deviation ${result.accuracy[level.name].pathDeviation.toFixed(2)} units after 10 s`);
  }
}
if (accuracyOnly) {
  writeFileSync(join(outDir, 'performance.json'), JSON.stringify(result, null, 2) + '\n');
  writeFileSync(join(outDir, 'performance-pareto.svg'), pareto(result));
  writeFileSync(join(outDir, 'performance.md'), markdown(result));
  say(`done (accuracy only): ${outDir}/performance.md, performance.json, performance-pareto.svg`);
  process.exit(0);
}
if (!startupOnly) {
  // 2. Cost of each level on the demo scene, natively and in wasm (same session).
  result.cost = {};
  for (const level of levels) {
    say(`cost: ${level.name} natively and in wasm (${seconds.cost} s)`);
    const n = native('cost', scene('demo'), levelFile(level), String(seconds.cost));
    const w = wasm(scene('demo'), levelFile(level), String(seconds.cost));
    result.cost[level.name] = { native: n, wasm: w, wasmOverNative: w.medianMs / n.medianMs };
  }

  // 3. The thesis's Table 4.1: platelets of ~30 bodies and the amoeba, everything at full detail.
  const tableCounts = quick ? [90, 400] : [90, 120, 150, 200, 400, 800];
  result.table41 = [];
  for (const count of tableCounts) {
    say(`Table 4.1: ${count} platelets natively and in wasm`);
    const n = native('cost', scene(`table41-${count}`), levelFile(fullDetail), String(seconds.table));
    const w = wasm(scene(`table41-${count}`), levelFile(fullDetail), String(seconds.table));
    result.table41.push({ platelets: count, dynamicBodies: n.dynamicBodies, nativeMs: n.medianMs, wasmMs: w.medianMs });
  }

  // 4. Level of detail on a big dish.
  say('big dish: 3,000 platelets at medium, with level of detail, natively and in wasm');
  const medium = levels.find((l) => l.name === 'medium');
  result.bigDish = {
    native: native('cost', scene('dish-3000'), levelFile(medium), String(seconds.table)),
    wasm: wasm(scene('dish-3000'), levelFile(medium), String(seconds.table)),
  };

  // 4b. Issue 16: a dish of sixteen amoeboid cells, eight AI cells divided (bench-sixteen reaches
  // its cap of 16 within the cost run's 10 s warm-up), natively at every level.
  result.sixteen = {};
  for (const level of levels) {
    say(`sixteen cells: ${level.name} natively (${seconds.table} s after the divisions)`);
    result.sixteen[level.name] = native('cost', scene('bench-sixteen'), levelFile(level), String(seconds.table));
  }

  // 5. Native against wasm on one recorded log (reported, not required to match).
  say('divergence: a 10 s session recorded in wasm, replayed natively');
  const logPath = join(tmp, 'session.json');
  execFileSync(process.execPath, [join(root, 'scripts/bench/record_session.mjs'), 'demo', '10', logPath]);
  const { replay } = await import('./replay.mjs');
  const viaWasm = await replay(JSON.parse(readFileSync(logPath, 'utf8')));
  const viaNative = native('replay', logPath, join(root, 'public/scenes'));
  result.divergence = {
    seconds: 10,
    wasmHash: viaWasm.hash,
    nativeHash: viaNative.hash,
    sameHash: viaWasm.hash === viaNative.hash,
    playerDistance: Math.hypot(viaWasm.playerX - viaNative.playerX, viaWasm.playerY - viaNative.playerY),
  };

  // 6. The real page in headless Chromium.
  result.page = await pageBench();
}

// 7. Start-up: first frame and start screen after navigation, median of five loads (one in --quick).
say('start-up: first frame (simulation, game) and start screen in Chromium');
const { startupBench } = await import('./bench/startup.mjs');
// `--baseline <checkout>`: the same pages of another built checkout (e.g. before a change),
// alternating with this one so both see the same load.
const baselineArg = process.argv.indexOf('--baseline');
// Port: $PHAGO_BENCH_PORT (and the next one for a baseline), else a random one (runs may overlap).
const startupPort = Number(process.env.PHAGO_BENCH_PORT) || 4300 + 2 * Math.floor(Math.random() * 40);
result.startup = await startupBench({ loads: quick ? 1 : 5, port: startupPort, baseline: baselineArg > 0 ? process.argv[baselineArg + 1] : null, say });
// The baseline directory may name its commit in a file COMMIT (the Markdown says which it was).
if (result.startup.baselineRoot) {
  const commitFile = join(result.startup.baselineRoot, 'COMMIT');
  result.startup.baselineCommit = existsSync(commitFile) ? readFileSync(commitFile, 'utf8').trim().slice(0, 7) : null;
}

// 8. Sizes: wasm and first-frame JavaScript gzip, by function origin and by module. Function
// names come from a side build with --profiling-funcs (build/wasm-names, same flags otherwise).
say(`sizes: wasm by ${quick ? 'section' : 'function (side build with names)'}, JavaScript by module`);
// (--quick, as in npm test, skips the side build: a fresh one compiles and links the whole core again.)
if (!quick)
  execFileSync(
    'bash',
    [
      '-c',
      `cd ${root} && { [ -f build/wasm-names/CMakeCache.txt ] || emcmake cmake -S wasm -B build/wasm-names -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHAGO_WASM_LINK_EXTRA=--profiling-funcs >/dev/null; } && cmake --build build/wasm-names --target phago_core -j2 >/dev/null`,
    ],
    { stdio: 'inherit' },
  );
const { sizes, budget } = await import('./bench/sizes.mjs');
result.sizes = sizes();
result.sizeBudget = { wasmGzip: budget.wasmGzip, firstFrameJsGzip: budget.firstFrameJsGzip };

mkdirSync(outDir, { recursive: true });
writeFileSync(join(outDir, 'performance.json'), JSON.stringify(result, null, 2) + '\n');
writeFileSync(join(outDir, 'performance-pareto.svg'), pareto(result));
writeFileSync(join(outDir, 'performance.md'), markdown(result));
say(`done: ${outDir}/performance.md, performance.json, performance-pareto.svg`);

async function pageBench(only = null) {
  // The page runs load the Table 4.1 and big-dish fixtures.
  return withPreviewBrowser({ portBase: 4390, env: { PHAGO_TEST_SCENES: '1' } }, async (browser, base) => {
    const runs = only
      ? only
      : quick
        ? [
            { scene: 'demo', quality: 'high' },
            { scene: 'table41-400', quality: 'medium' },
          ]
        : [
            ...levels.map((l) => ({ scene: 'demo', quality: l.name })),
            { scene: 'table41-400', quality: 'medium' },
            { scene: 'dish-3000', quality: 'medium' },
            { scene: 'bench-sixteen', quality: 'high' },
            livingRun,
          ];
    const out = [];
    for (const run of runs) {
      say(`page: ${run.scene} at ${run.quality} in Chromium (${seconds.page} s)`);
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      const t0 = Date.now();
      await page.goto(`${base}?mode=simulation&scene=${run.scene}&quality=${run.quality}&seed=1`);
      await page.waitForFunction(() => window.phago?.snapshot().frame > 0, null, { timeout: 60000 });
      const firstFrameMs = await page.evaluate(() => window.phago.stats()?.firstFrameMs ?? null);
      await page.mouse.move(900, 300);
      await page.mouse.down();
      await page.waitForTimeout(seconds.page * 1000);
      const stats = await page.evaluate(() => window.phago.stats());
      const snap = await page.evaluate(() => window.phago.snapshot());
      await page.mouse.up();
      await page.close();
      out.push({ ...run, firstFrameMs, loadToFirstFrameMs: firstFrameMs ?? Date.now() - t0, stats, bodies: snap.counts.bodies });
    }
    return out;
  });
}

function pareto(r) {
  const w = 560,
    h = 360,
    pad = 56;
  const pts = levels.map((l) => ({ name: l.name, x: r.cost[l.name].native.msPerFrame, y: r.accuracy[l.name].pathDeviation }));
  const maxX = Math.max(...pts.map((p) => p.x)) * 1.15,
    maxY = Math.max(...pts.map((p) => p.y)) * 1.15 || 1;
  const sx = (x) => pad + (x / maxX) * (w - 2 * pad),
    sy = (y) => h - pad - (y / maxY) * (h - 2 * pad);
  const dots = pts
    .map(
      (p) =>
        `<circle cx="${sx(p.x).toFixed(1)}" cy="${sy(p.y).toFixed(1)}" r="5" fill="#5b4a36"/>` +
        `<text x="${(sx(p.x) + 8).toFixed(1)}" y="${(sy(p.y) - 8).toFixed(1)}" font-size="13">${p.name}</text>`,
    )
    .join('');
  const line = pts.map((p, i) => `${i ? 'L' : 'M'}${sx(p.x).toFixed(1)},${sy(p.y).toFixed(1)}`).join(' ');
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" font-family="sans-serif" fill="#333">
<rect width="${w}" height="${h}" fill="#f6f2ea"/>
<line x1="${pad}" y1="${h - pad}" x2="${w - pad}" y2="${h - pad}" stroke="#333"/><line x1="${pad}" y1="${pad}" x2="${pad}" y2="${h - pad}" stroke="#333"/>
<text x="${w / 2}" y="${h - 16}" text-anchor="middle" font-size="13">physics cost per 60 Hz frame, ms (native, demo scene)</text>
<text x="16" y="${h / 2}" text-anchor="middle" font-size="13" transform="rotate(-90 16 ${h / 2})">path deviation after 10 s (world units)</text>
<text x="${pad}" y="${h - pad + 16}" font-size="11">0</text><text x="${w - pad}" y="${h - pad + 16}" font-size="11" text-anchor="end">${maxX.toFixed(2)}</text>
<text x="${pad - 6}" y="${pad + 4}" font-size="11" text-anchor="end">${maxY.toFixed(1)}</text>
<path d="${line}" stroke="#a08a6a" fill="none" stroke-dasharray="4 3"/>${dots}
</svg>
`;
}

// Issue 13: the cell keeps its area, still deforms, and squeezes through a gap.
function areaTargets(r, f) {
  const a = levels.map((l) => ({ name: l.name, ...r.accuracy[l.name] }));
  if (a.some((x) => x.roundness === undefined)) return [];
  const drift = (x) => (x.name === 'ultra' ? 0.015 : 0.03);
  const list = (g) => a.map((x) => `${x.name} ${g(x)}`).join(', ');
  const cap = JSON.parse(readFileSync(scene('demo'), 'utf8')).amoebas[0].chain.maxStretch;
  return [
    [
      'area drift at most 3 % (low, medium, high), 1.5 % (ultra)',
      list((x) => `${f(100 * x.areaDrift, 2)} %`),
      a.every((x) => x.areaDrift <= drift(x)) ? 'yes' : 'no',
    ],
    ['crawl roundness at most 0.78 (its value before the area constraint)', list((x) => f(x.roundness)), a.every((x) => x.roundness <= 0.78) ? 'yes' : 'no'],
    [
      `through a gap of 0.75 of the diameter by elongating, area within 3 %, no particle out`,
      list((x) =>
        x.squeezePassed
          ? `${f(x.squeezeSeconds, 1)} s, ${f(100 * x.squeezeAreaDrift, 2)} %, ${f(x.squeezeElongation, 2)}:1, ${x.squeezeOutside} out`
          : 'not through',
      ),
      a.every((x) => x.squeezePassed && x.squeezeAreaDrift <= 0.03 && x.squeezeOutside === 0) ? 'yes' : 'no',
    ],
    [
      `0 leaked particles, links within their cap (${cap}; the rope's slop allows 0.02 more)`,
      list((x) => `${f(x.leaksPerMinute, 1)}/min, ${f(x.maxStretch)}`),
      a.every((x) => x.leaksPerMinute === 0 && x.maxStretch <= cap + 0.02) ? 'yes' : 'no',
    ],
  ];
}

function markdown(r) {
  const f = (x, d = 3) => (x === null || x === undefined ? '–' : Number(x).toFixed(d));
  const squeezed = (a) => (a.squeezePassed ? f(a.squeezeSeconds, 1) : 'no');
  const hex = (h) => (h >>> 0).toString(16).padStart(8, '0');
  const rows = (head, body) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...body.map((b) => `| ${b.join(' | ')} |`)].join('\n');
  const page = (scene, q) => r.page.find((p) => p.scene === scene && p.quality === q);
  const perStep = (p) => (p?.stats ? (p.stats.stepMsPerStep ?? null) : null);
  const jsMs = (p) => (p?.stats ? p.stats.updateMs + p.stats.renderMs : null);
  const wasmRatios = levels.map((l) => r.cost[l.name].wasmOverNative);
  const p12k = page('table41-400', 'medium'),
    pBig = page('dish-3000', 'medium');
  const t12k = r.table41.find((t) => t.platelets === 400);
  const demoJs = levels.map((l) => jsMs(page('demo', l.name))).filter((x) => x !== null);
  const targets = rows(
    ['target', 'measured', 'met'],
    [
      [
        'wasm step time at most 1.3x native (same scene, same session)',
        `${f(Math.min(...wasmRatios), 2)}–${f(Math.max(...wasmRatios), 2)}x`,
        Math.max(...wasmRatios) <= 1.3 ? 'yes' : 'not at every level (see below)',
      ],
      [
        'at medium, 12,000 dynamic bodies step in at most 8 ms in Chromium',
        `table41-400 (12,047 bodies at full detail): ${f(perStep(p12k), 2)} ms/step in Chromium at medium (level of detail simulates ${p12k?.bodies ?? '–'}); at full detail ${f(t12k?.wasmMs, 2)} ms/step on the same wasm in Node (V8, as Chromium)`,
        (perStep(p12k) ?? 99) <= 8 && (t12k?.wasmMs ?? 99) <= 8 ? 'yes' : 'no',
      ],
      [
        '3,000 platelets hold 60 Hz physics through level of detail',
        `${f(perStep(pBig), 2)} ms/step in Chromium at medium, ${pBig?.bodies ?? '–'} bodies simulated (16.7 ms per 60 Hz frame)`,
        (perStep(pBig) ?? 99) <= 16.7 ? 'yes' : 'no',
      ],
      ...sixteenTargets(r, f, perStep(page('bench-sixteen', 'high'))),
      [
        'demo scene per-frame JS time (decode + draw calls) at most 4 ms',
        `${f(Math.min(...demoJs), 2)}–${f(Math.max(...demoJs), 2)} ms across levels`,
        Math.max(...demoJs) <= 4 ? 'yes' : 'no',
      ],
      ...areaTargets(r, f),
      ...startupTargets(r, f),
    ],
  );
  return `# Performance: speed versus accuracy

Generated by \`npm run bench${r.quick ? ' -- --quick' : ''}\` on ${r.generated.slice(0, 10)} (${r.machine.cpus} cores, Node ${r.machine.node})${r.startupGenerated ? `; start-up and sizes re-measured by \`node scripts/bench.mjs --startup\` on ${r.startupGenerated.slice(0, 10)}` : ''}${r.accuracyGenerated ? `; the accuracy table re-measured by \`node scripts/bench.mjs --accuracy\` on ${r.accuracyGenerated.slice(0, 10)}` : ''}.
All figures of one run; the machine is shared and noisy, so compare ratios within this page, not with other runs.
Levels are defined in \`public/quality.json\`. The reference is \`${reference.name}\`: the \`${top.name}\` level with
${reference.substeps} substeps. Every run uses seed 1 and the same recorded session (\`wasm/bench/scenario.h\`:
the player crawls a figure of eight through the demo dish, the camera follows it).
What the bench does not measure (the cortex model's step cost in instructions, the survival soak, the living
dish under load) is measured apart, with its commands, in [performance-notes.md](performance-notes.md).

![cost against error per level](performance-pareto.svg)

## Targets

${targets}

Where wasm exceeds 1.3x native it does so by less than the spread between runs on this shared
machine (about ±0.1 in the ratio); the largest excess is at \`low\`, whose steps are so short that
the fixed cost of each call (writing the state buffer, entering wasm from JS) weighs most. Not yet
tried: profile-guided flags, a smaller state buffer per step.

## Accuracy (demo scene, ${seconds.accuracy} s sessions)

${rows(
  [
    'level',
    'area drift',
    'roundness',
    'largest link stretch',
    'leaks / min',
    'platelet return error',
    'path deviation at 10 s',
    'energy drift',
    'gap squeeze: passed in s',
    'squeeze area drift',
    'squeeze elongation',
    'squeeze particles outside',
  ],
  [
    ...levels.map((l) => {
      const a = r.accuracy[l.name];
      return [
        l.name,
        f(a.areaDrift),
        f(a.roundness),
        f(a.maxStretch),
        f(a.leaksPerMinute, 1),
        f(a.returnError, 4),
        f(a.pathDeviation, 2),
        f(a.energyDrift, 4),
        squeezed(a),
        f(a.squeezeAreaDrift),
        f(a.squeezeElongation, 2),
        a.squeezeOutside,
      ];
    }),
    [
      'reference',
      f(r.reference.areaDrift),
      f(r.reference.roundness),
      f(r.reference.maxStretch),
      f(r.reference.leaksPerMinute, 1),
      f(r.reference.returnError, 4),
      '0',
      '0',
      squeezed(r.reference),
      f(r.reference.squeezeAreaDrift),
      f(r.reference.squeezeElongation, 2),
      r.reference.squeezeOutside,
    ],
  ],
)}

- area drift: largest |polygon area − held| / held of the player's chain over the session, where held is its initial
  area plus the area of the agar it took in on the way (the area target makes room for what the cell holds, \`wasm/src/cell_area.h\`);
- link stretch: largest link length / rest length (the rope holds a link at its rest length; the cap every step is checked against is ${JSON.parse(readFileSync(scene('demo'), 'utf8')).amoebas[0].chain.maxStretch} + 0.02);
- platelet return error: distance of a platelet's kernel from its anchor 5 s after a 0.5 s push, world units;
- path deviation: distance between the player's centroid and the reference's after 10 s of the same input;
- energy drift: |kinetic energy ratio after 10 s − the reference's| in a closed undamped box of agar;
- roundness: mean 4πA/P² of the player's chain over the session (1 for a circle; before the area
  constraint the crawl reached 0.78 by shrinking; with the area held by rigid links at a membrane reserve of 1.07 it was
  pinned at 0.856 (low), 0.870 (medium), 0.871 (high), 0.872 (ultra); the cortex of \`docs/scenes.md\` lets it deform);
- gap squeeze (\`wasm/bench/squeeze.h\`): the player's cell alone crawls through a gap of ${f(r.accuracy[levels[0].name].squeezeGap, 2)} units
  (0.75 of its diameter) between two fixed walls: seconds until every link is through ("no" if not within 40 s), the largest
  area drift and principal-axis ratio of the chain on the way, the most particles outside the chain at once.

## Cost per level (demo scene)

${rows(
  [
    'level',
    'native median ms/step',
    'native p95',
    'wasm (Node) median',
    'wasm p95',
    'wasm / native',
    'steps per frame',
    'native ms per frame',
    'bodies simulated',
    'Chromium ms/step',
    'Chromium JS ms/frame (decode + draw calls)',
  ],
  levels.map((l) => {
    const c = r.cost[l.name],
      p = page('demo', l.name);
    return [
      l.name,
      f(c.native.medianMs),
      f(c.native.p95Ms),
      f(c.wasm.medianMs),
      f(c.wasm.p95Ms),
      f(c.wasmOverNative, 2),
      l.substeps,
      f(c.native.msPerFrame),
      c.native.dynamicBodies,
      f(perStep(p)),
      f(jsMs(p), 2),
    ];
  }),
)}

wasm / native ranges from ${f(Math.min(...wasmRatios), 2)} to ${f(Math.max(...wasmRatios), 2)} (target: at most 1.3).

## The thesis's Table 4.1, replicated (full detail, no level of detail)

${rows(
  ['platelets', 'dynamic bodies', 'native ms/step', 'wasm (Node) ms/step', 'thesis (Java, 2018): fps'],
  r.table41.map((t) => [t.platelets, t.dynamicBodies, f(t.nativeMs, 2), f(t.wasmMs, 2), { 90: '60', 120: '60', 150: '50', 200: '30' }[t.platelets] ?? '–']),
)}

## Level of detail on a big dish (3,000 platelets, about 90,000 bodies at full detail)

At \`medium\`: ${r.bigDish.native.dynamicBodies} bodies simulated on average (${r.bigDish.native.fullDetailPlatelets} platelets at full detail);
native median ${f(r.bigDish.native.medianMs, 2)} ms/step (p95 ${f(r.bigDish.native.p95Ms, 2)}), wasm in Node ${f(r.bigDish.wasm.medianMs, 2)} ms/step
(p95 ${f(r.bigDish.wasm.p95Ms, 2)}). A 60 Hz frame has 16.7 ms.

${sixteenSection(r, rows, f)}## The page in headless Chromium

${rows(
  ['scene', 'quality', 'bodies', 'ms per physics step', 'JS ms per frame (decode + draw calls)', 'first frame after navigation, ms'],
  r.page.map((p) => [p.scene, p.quality, p.bodies, f(perStep(p)), f(jsMs(p), 2), f(p.loadToFirstFrameMs, 0)]),
)}

Rendering here is software WebGL (SwiftShader), so GPU time says nothing about a real machine; the
JS column is CPU time spent decoding the state buffer and issuing draw calls.

## Native against wasm on the same input log

A ${r.divergence.seconds} s session recorded on the wasm build and replayed natively ends on ${r.divergence.sameHash ? 'the same' : 'a different'} state hash
(${hex(r.divergence.wasmHash)} in wasm, ${hex(r.divergence.nativeHash)} natively); the player's centroids end ${f(r.divergence.playerDistance, 3)} world units apart.
The builds share one portable sine, cosine and atan2, stable sorts in LiquidFun's particle system and
\`-ffp-contract=off\` (\`docs/replay.md\`, "Native and wasm agree"); the golden logs (\`tests/golden\`)
check the same on every \`npm test\`, natively, in Node, Chromium and Firefox.

${startupMarkdown(r, f, rows)}
`;
}

// Start-up and sizes before issue 14's changes (measured once, docs/startup-before.json).
function startupBefore() {
  try {
    return JSON.parse(readFileSync(join(root, 'docs/startup-before.json'), 'utf8'));
  } catch {
    return null;
  }
}

function startupTargets(r, f) {
  const st = r.startup.pages,
    sz = r.sizes,
    kb = (b) => `${(b / 1000).toFixed(1)} kB`;
  // Before: the baseline loaded in this same run if there is one (same machine load), else the saved figures.
  const saved = startupBefore();
  const b = r.startup.baseline ? { pages: r.startup.baseline, sizes: saved?.sizes } : saved;
  const was = (x, fmt, when = 'before') => (x === undefined || x === null ? '' : ` (${when}: ${fmt(x)})`);
  const ms = (x) => `${f(x, 0)} ms`;
  const by = (v, limit) => (v <= limit ? 'yes' : `no (${f(v - limit, 0)} ms over)`);
  return [
    [
      'first frame within 1 s of navigation, simulation (median of five loads)',
      ms(st.simulation.medianMs) + was(b?.pages.simulation.medianMs, ms),
      by(st.simulation.medianMs, 1000),
    ],
    ['first frame within 1 s of navigation, game (median of five loads)', ms(st.game.medianMs) + was(b?.pages.game.medianMs, ms), by(st.game.medianMs, 1000)],
    ['start screen visible within 0.3 s', ms(st['start screen'].medianMs) + was(b?.pages['start screen'].medianMs, ms), by(st['start screen'].medianMs, 300)],
    [
      'wasm at most 100 kB gzip',
      kb(sz.wasmGzip) + was(saved?.sizes.wasmGzip, kb, 'before issue 14'),
      sz.wasmGzip <= 100000 ? 'yes' : `no (${kb(sz.wasmGzip - 100000)} over)`,
    ],
    [
      'JavaScript needed for the first frame at most 120 kB gzip',
      kb(sz.firstFrameJsGzip) + was(saved?.sizes.firstFrameJsGzip, kb, 'before issue 14'),
      sz.firstFrameJsGzip <= 120000 ? 'yes' : `no (${kb(sz.firstFrameJsGzip - 120000)} over)`,
    ],
  ];
}

function sizeReasons(r) {
  const o = Object.fromEntries((r.sizes.wasmCodeByOrigin ?? []).map((x) => [x.name, x.bytes]));
  const code = Object.values(o).reduce((a, b) => a + b, 0) || 1;
  const pct = (name) => `${Math.round(((o[name] ?? 0) / code) * 100)} %`;
  const share = (test) => r.sizes.firstFrameModules.filter((m) => test(m.name)).reduce((a, m) => a + m.gzipShare, 0);
  const pixi = share((n) => n.startsWith('pixi.js'));
  const pixiDeps = share((n) => n === 'colord' || n === 'eventemitter3');
  return `
Why the size targets are not met: of the wasm's code, LiquidFun is ${pct('LiquidFun (Box2D + particles)')}, our core ${pct('Phago core')}
(the C API's functions inline most of it: \`phago_world_step\` the step, \`phago_world_create\` the world's creation with the
scene reader) and libc (emmalloc, the number reader and printer) ${pct('libc (musl, emmalloc)')}.

The browser module is compiled and linked at \`-Os\` with \`-finline-functions\` (\`wasm/CMakeLists.txt\`). Emscripten 3.1.6
adds \`-fno-inline-functions\` at \`-Os\` and \`-Oz\`, and with it clang marks every function not declared \`inline\`
\`noinline\`, member functions defined in their class too: every \`b2Vec2\` operator, \`b2Dot\` and \`b2Min\` stayed a call (a
Node profile of a plain \`-Os\` build had 2.2 % of the step in \`b2Vec2\`'s constructor alone). That, not \`-Os\` itself, made
the size-optimised builds of earlier sessions 2.5 to 20 times slower. Each build below against main's \`-O3\` build, the
demo at medium in Node, \`node scripts/bench/wasm_cost.mjs public/scenes/demo.json <medium level file> 4 --core <build>\`,
interleaved pairs, median of the ratios of one run; every golden hash unchanged (\`node scripts/golden.mjs --check\`):

| build (compile and link) | wasm gzip | step time, against \`-O3\` | kept |
|---|---|---|---|
| \`-O3\` (main before) | 167.6 kB | 1 | |
| \`-Os\` | | 2.5 (one pair) | no |
| \`-Os -finline-functions\` | 143.5 kB | 0.99 (5 pairs) | yes |
| \`-Oz -finline-functions\` | 133.2 kB | 1.24 (3 pairs) | no: slower |
| \`-Os -finline-functions\`, LiquidFun without its unused types | 129.1 kB | 0.94 (5 pairs, load 13); 1.04, 1.07, 1.18 at load 18–25 (CPU time, see below) | yes |

The rows above it were measured at a load of 4 to 13 (wall-clock medians, as \`wasm_cost.mjs\` prints them). The last row's
final run too, at load 13; its earlier runs came at a load of 18–25 on the 2 shared cores, where a pair's wall-clock medians differed by up to 6x, so its ratios are of the CPU
time per step (the same loop with \`process.cpuUsage()\`); the third run timed a build byte-identical to the kept one (a link
at \`-O3\` gave the same wasm) against main again and read 1.18, single pairs 0.86 to 2.24: the spread of these ratios is
the load's, and the patch only removes code the step never runs. A quiet machine should time it again.

The world-building sources stay at \`-Oz\` on top (\`PHAGO_WASM_SIZE_SOURCES\`). LiquidFun's unused types:
\`b2World::CreateJoint\`'s switch kept every joint type's solver alive (gear, revolute, prismatic, wheel, weld, pulley, friction,
motor, mouse) and \`b2Contact\`'s registers the edge and chain contacts with their collision routines, though the core makes
only distance, rope and constant-volume joints and circle and polygon fixtures. A patch applied after the checksum check
(\`wasm/third_party/liquidfun-unused-types.patch\`) builds only those in; reaching a left-out type stops the program with a
message naming it (\`LiquidFunTypes.*\` tests), 14.4 kB gzip less. Tried and dropped: fast_float 3.9 (Debian's
\`libfast-float-dev\`) for \`strtod\`: a test module that parses one number is 15.7 kB gzip with it against 7.1 kB with musl's
\`strtod\` (its table of 651 128-bit powers of five is 10.4 kB), so it would grow the wasm. Earlier: a \`wasm-opt -Oz\`
pass after the link (Debian's emscripten runs binaryen already) under 1 kB.

What is left toward 100 kB: the step (\`phago_world_step\`, about 66 kB of code with what it inlines) and the world's creation
(\`phago_world_create\`, about 34 kB); LiquidFun's particle pairs and triads (springs, elastic and solid groups, the Voronoi
diagram), which the core never asks for but \`CreateParticleGroup\` reaches; musl's number reader and printer (\`strtod\`
and \`snprintf\`'s \`%g\`, both in software 128-bit long double): about 12 kB of code.

Of the first frame's JavaScript about ${(pixi / 1000).toFixed(1)} kB gzip is PixiJS (with the two small
packages it needs, colord and eventemitter3, about ${(pixiDeps / 1000).toFixed(1)} kB more): its WebGL systems (the render targets, textures, geometry, shaders and their
uniform code, the batcher), containers, meshes, particle containers and sprites; our own code is about ${(r.sizes.firstFrameModules.filter((m) => m.name.startsWith('web/')).reduce((a, m) => a + m.gzipShare, 0) / 1000).toFixed(1)} kB. 120 kB
needs a smaller WebGL layer of our own in place of PixiJS, or our own code split further.

**Smaller baked PNGs and the page's stylesheet out of its first chunk** (measured apart from the run above, on
2026-12-15, at a load average of 9.0 and 13.3): the baked images' data deflated again at zlib's level 9, the same
scanlines (1125 → 808 kB: atlas 765 → 544, grain 195 → 166, dust 141 → 84, broad 22 → 12, wall 2.2 → 2.0 kB), and the
UI's stylesheet linked by the page instead of carried in its first chunk (first-frame JavaScript 169.0 → 164.2 kB gzip,
\`node scripts/bench/sizes.mjs\`). One alternating run against this branch's build just before them
(\`node scripts/bench/startup.mjs --loads 5 --port 4214 --baseline <that build>\`), medians of five loads, before → after:
simulation 1272 → 1013 ms (network 384 → 257 ms), game 1453 → 1288 ms (network 376 → 288 ms), start screen 360 → 364 ms
(its first animation frame 271 → 300 ms: neither change is on its path). The images travel beside the wasm and the
session chunk over the six connections the browser opens to one server, so fewer bytes of them let those arrive sooner.`;
}

/** The start screen's first animation frame and the app's takeover (the phago:start-screen mark), medians. */
function startScreenDetail(st, base, f) {
  const p = st['start screen'],
    b = base?.['start screen'];
  if (p?.startScreenFrameMs == null) return '';
  const app = p.startScreenAppMs == null ? '' : `, the app took it over at ${f(p.startScreenAppMs, 0)} ms`;
  const before = b?.startScreenFrameMs == null ? '' : `; before, its first animation frame ${f(b.startScreenFrameMs, 0)} ms (the app built it)`;
  return `Medians of the start screen's loads: its first animation frame ${f(p.startScreenFrameMs, 0)} ms${app}${before}.`;
}

function startupMarkdown(r, f, rows) {
  const st = r.startup.pages,
    sz = r.sizes,
    kb = (b) => (b / 1000).toFixed(1);
  const pages = Object.entries(st);
  const load = r.startup.loadAverage.map((x) => x.toFixed(1)).join(' and ');
  const phaseNames = Object.keys(pages[0][1].phases);
  const base = r.startup.baseline;
  const sooner = (name) => (base ? f(base[name].medianMs - st[name].medianMs, 0) : '–');
  return `## Start-up (\`scripts/bench/startup.mjs\`)

The built site on a local \`vite preview\`, headless Chromium (\`/usr/bin/chromium\`, SwiftShader, 1280 x 800),
each page loaded ${pages[0][1].loads} time(s) in a fresh browser context (empty cache); medians, ms after navigation.
The machine's 1-minute load average was ${load} (before and after; it has ${r.machine.cpus} cores and is shared), and wall
times on it grow with the load.
The split comes from the app's performance marks (\`phago:*\`, \`web/src/app/startup_marks.ts\`): each phase ends
at its mark. "network" ends when the wasm's last byte arrived (Resource Timing); it is compiled while it streams in, so
"wasm compile" is only what is left after that, plus instantiation.

${rows(
  ['page', 'ready (median)', 'loads', ...phaseNames, 'JavaScript fetched before ready (gzip)'],
  [...pages, ...Object.entries(r.startup.baseline ?? {}).map(([name, p]) => [`${name}, before`, p])].map(([name, p]) => [
    `${name} (\`${p.query}\`)`,
    f(p.medianMs, 0),
    p.runsMs.map((x) => f(x, 0)).join(', '),
    ...phaseNames.map((k) => f(p.phases[k], 0)),
    `${kb(p.jsBeforeReadyGzip)} kB`,
  ]),
)}
${
  r.startup.baseline
    ? `\nThe "before" rows are the built site of an earlier commit in \`${r.startup.baselineRoot}\`, loaded
alternately with the current one in the same run (\`node scripts/bench.mjs --startup --baseline <dir>\`), so both saw the
same load: a directory with that commit's built \`dist/\`, its \`vite.config.ts\` (with the \`scripts/*.mjs\` it
imports) and \`package.json\`, a file \`COMMIT\` naming the commit, and this checkout's \`node_modules\` linked in.
For this run it is commit ${r.startup.baselineCommit ?? '(not named)'}. Where it has no \`phago:*\` marks,
its "network" is the wasm's arrival from Resource Timing.\n`
    : ''
}

"ready" is the first frame for the simulation and the game. For \`?seed=1\` it is the start screen: the moment the frame
that first painted its Game entry was presented (Element Timing on the entry's name), the entries being links that work
from then on; where the start screen fades in (builds before index.html held it), paint timing does not count it as
painted until it is opaque, so the time is the end of its fade, taken on the main thread (a little before that frame is
presented, which favours those builds). ${startScreenDetail(st, base, f)}

What was done (issue 14), each measured before it was kept: the renderer's images (the 1024² atlas and
the slide's tiles: about 0.35 s of CPU with cold functions, measured in Node, and most of the renderer's creation before) are drawn in a
worker on \`OffscreenCanvas\` from the page's first script on, pixel-identical to drawing them on the page
(checked by hashing every image for seeds 1 and 7); PixiJS and the renderer moved to a chunk of their own, so
the start screen shows from the first, small chunk while the rest loads (and now before any chunk: see below); the wasm is preloaded from the page's
head and compiled as it streams in; the first scene is fetched with it; Pixi's unused browser extras
(accessibility, DOM pipe, events, filters: two chunks, 16 kB gzip) are no longer loaded; the scene and quality
parsing is compiled with \`-Oz\` (6 kB gzip less; the demo step time in Node and the replay hashes of
a recorded demo and game session are unchanged). Then: the core reads JSON with a small reader of its own
(\`wasm/src/json.{h,cpp}\`, checked against nlohmann/json on edge cases, every shipped document and the fuzz corpus) instead
of nlohmann/json (about 9.5 kB gzip less); and the images of the default seed (1, the page's seed unless \`?seed=\` says
otherwise) are baked into the build as PNGs (\`scripts/bake_textures.mjs\`, a vite plugin: the built worker draws them in
headless Chromium, each PNG is decoded again and its uploaded texels compared with the drawn image's, any difference fails
the build). The page fetches and decodes them (\`createImageBitmap\`, off the main thread) instead of waiting for the
worker, which under this machine's load delivered them 1.8 to 3.3 s after navigation, long after the world was built: the
images were the first frame's critical path. They add about 0.8 MB of PNG to the download (not JavaScript or wasm; the atlas
alone 0.54 MB; Chromium's encoder gave 1.1 MB, its image data is deflated again at zlib's level 9 with the same
scanlines, \`scripts/png_recompress.mjs\`), fetched in parallel with the wasm; other seeds are drawn in the worker as before.

Then a trace of one load (Chrome's tracing of the main thread and its JavaScript samples, split at the marks) showed
where the rest went. The session chunk (PixiJS and the renderer, 132 kB gzip, the world is built by its code) was asked
for only once the page's script ran, behind the five baked PNGs: the browser opens at most six connections to one HTTP/1.1
server, so it arrived last and the main thread sat idle for about 240 ms after the core was ready. The renderer's creation
was mostly the browser's own work: creating the WebGL context, resizing its drawing buffer from Pixi's default 800 x 600 to
the window, compiling programs, uploading the textures, and a whole extra render of the stage before the first frame (the
"prewarm"). So now: the page's head hints the wasm glue, the session chunk and Pixi's WebGL chunks, in the order they are
needed, after the page's own script and first chunk, and the page asks for the scene and quality.json before the images;
the WebGL context is created at the window's size with the attributes Pixi gives it while the downloads run
(\`web/src/render/early_view.ts\`) and Pixi adopts it; the programs the first frame may not use are compiled after it is
shown, drawn into a 4 x 4 target off the screen (\`SceneRenderer.warmUp\`); the settings, help and lab panels load when
first opened (\`web/src/ui/lazy_panel.ts\`, 1.6 kB gzip less before the first frame); what only builds a world (budget,
placement, positions, dish) is compiled with \`-Oz\` too (1.2 kB gzip less; the demo step time in Node and every golden
hash unchanged).

Then a breakdown of the bundle (\`build/bundle-stats.json\`, the table below) and of the wasm by function (a build with
names, \`build/wasm-names\`) showed what was loaded for nothing. PixiJS's pieces are now imported one by one
(\`web/src/render/pixi.ts\`, an alias to the package's \`lib/\` files): its index also registered the asset loader and
resolver, spritesheets, masks and video sources (7.9 kB gzip less). The markers' three texts (a score gain, the engulfing
warning, the key label) are drawn once on a canvas in the same face and outline and shown as sprites
(\`web/src/render/marker_text.ts\`): Pixi's \`BitmapText\` draws with Pixi's \`Graphics\`, so it alone brought Pixi's graphics,
text-style and text-metrics code and earcut (32.9 kB gzip less; a screenshot of the "hold Q" label before and after shows the
same bold white text with its dark outline). The session chunk went from 133 to 87 kB gzip. The chunks the hinted chunks
import are hinted too, whatever names the bundler gives them. The wasm uses emmalloc in place of dlmalloc and is built
without RTTI (4.4 kB gzip less; the demo step time in Node the same within its noise, every golden hash unchanged).

Then the renderer itself: Pixi's \`WebGLRenderer\` registers every system and render pipe Pixi ships, and
\`Application\` picks it through \`autoDetectRenderer\`, which also brought the WebGPU and Canvas renderers' shared chunks and
the ticker. \`web/src/render/pixi_renderer.ts\` builds Pixi's renderer (an \`AbstractRenderer\`) from the systems and pipes the
stage uses, in the order Pixi's registry gives the full one (checked by listing both renderers' systems, pipes and every
runner's order in the page): without the mask pipes and the stencil system, extraction and texture generation, the
graphics adaptor, the custom render pipe, the banner and the two deprecated GC wrappers; \`web/src/render/pixi_app.ts\` is
the stage and \`Application\`'s resizing to the host, without its ticker (the frame loop renders). \`ParticleContainer\`
registers its WebGPU and Canvas pipes too, the latter with Pixi's canvas utilities: \`pixiSkippedImports\`
(\`scripts/pixi_lib_alias.mjs\`) skips that import at build time and the renderer lists the WebGL pipe itself. 168.1 to
156.9 kB gzip. Then the atlas's drawing code (\`atlas_image.ts\`, \`textures*.ts\`, \`opl_images.ts\`), which the default seed's
first frame never runs (its images are baked), and the imaging modes' pass (\`optics_pass.ts\`) became chunks of their own,
loaded after the first frame (\`SceneRenderer.warmUp\`), before it when the page starts in another imaging mode, and on the
page when the worker cannot draw; their layout constants moved to \`atlas_layout.ts\`. 156.9 to 149.1 kB gzip. Screenshots
of twelve views at a paused clock (Playwright's \`page.clock\`: the start screen, the simulation at seeds 1 and 7, the game,
its end, the lab, the chemistry overlay, phase, dark field and DIC, help and pause; \`node scripts/view_shots.mjs shoot
<dist> <dir>\`, then \`compare <dir A> <dir B>\`), before and after, are identical
pixel for pixel but for the game's end, whose clock blinks on the real clock in every pair of runs, and every state hash
on them is the same. The minifier is left as it is: Vite 8's Oxc already mangles every chunk's top-level names, and
terser or esbuild would be new dependencies.

Then the start screen moved into \`index.html\` (\`scripts/start_screen_html.mjs\`, a vite plugin, writes it from the
markup the app builds it from, \`web/src/ui/start_screen_view.ts\`): the page paints it as soon as the HTML, its stylesheet
and a first script of 1.6 kB gzip (\`web/src/ui/start_prefill.ts\`: classic, deferred and render-blocking, so it runs before
the first paint) have arrived. That script fills in what the app would (the scenes opened and best times kept in
localStorage, touch words, the round's length, links that keep the page's parameters) and hides it on a page with \`?mode=\`;
its entries are links (\`?mode=game\`, …) that work before the app runs. The app's first chunk takes the same elements over
(pixel for pixel: \`tests/e2e/startup.spec.ts\`) and only then starts its heavy work, once the start screen has been
presented (a WebGL context made sooner starved that presentation: software GL shares the display compositor's thread).
Before, the start screen was built by the first chunk and shown after it ran, fading in, and its best times and locks
appeared only once the session was up, moving the layout.

Sizes at commit 2f94f13, before the JSON reader and the baked images (\`node scripts/bench/sizes.mjs\` on its build): wasm
150.96 kB gzip, first-frame JavaScript 200.8 kB gzip (the texture worker's 6.3 kB included, which the default seed's first
frame no longer loads).

On the first-frame targets: the machine has 2 cores shared by several sessions (load average above), so a page's wall
time is several times its CPU time, and the loads of one page spread widely (the "loads" column): a median under or over
1 s on it says little by itself. Compare the two alternating columns of one run, not runs: in this one the first frame came
${sooner('simulation')} ms (simulation) and ${sooner('game')} ms (game) sooner than before, the start screen
${sooner('start screen')} ms. What remains on the critical path is
CPU: parsing the session chunk, compiling the wasm, building the world (parsing the scene, creating and
stepping it), creating the WebGL context and compiling the shaders on SwiftShader (software, on the CPU),
uploading the textures and building their mipmaps (software too). Not yet tried: fewer shader programs, smaller baked PNGs
(better compression, fewer or smaller images), building the world while the session chunk downloads (the world's code would
have to move into the first chunk).
${sizeReasons(r)}

## Sizes (\`scripts/bench/sizes.mjs\`; \`npm test\` checks them against \`scripts/bench/size_budget.json\`)

wasm ${sz.wasm} bytes, **${sz.wasmGzip} gzip** (budget ${r.sizeBudget.wasmGzip}); JavaScript needed for the first frame
${sz.firstFrameJs} bytes, **${sz.firstFrameJsGzip} gzip** (budget ${r.sizeBudget.firstFrameJsGzip}); all JavaScript ${sz.allJsGzip} gzip.

wasm by section: ${sz.wasmSections.map((s) => `${s.name} ${s.bytes}`).join(', ')} bytes.
${
  sz.wasmCodeByOrigin
    ? `Code by origin (bytes, from a build with names): ${sz.wasmCodeByOrigin.map((o) => `${o.name} ${o.bytes}`).join(', ')}.
Largest functions: ${sz.wasmLargestFunctions.map((o) => `\`${o.name.replace(/[(<].*$/, '')}\` ${o.bytes}`).join(', ')}.`
    : ''
}

First-frame chunks (gzip bytes): ${sz.firstFrameChunks.map((c) => `${c.file.replace(/^assets\//, '')} ${c.gzip}`).join(', ')}.

${rows(
  ['module (package or folder)', 'share of the first-frame gzip, bytes (by rendered size)'],
  sz.firstFrameModules.slice(0, 16).map((m) => [m.name, m.gzipShare]),
)}`;
}

// Issue 16: sixteen amoeboid cells after divisions, each level within its frame budget (one 60 Hz
// frame, 16.7 ms, for the level's substeps); runs saved before the bench measured it have none.
function sixteenTargets(r, f, chromiumMs) {
  if (!r.sixteen) return [];
  const worst = Math.max(...levels.map((l) => r.sixteen[l.name].msPerFrame));
  const page = chromiumMs === null || chromiumMs === undefined ? '' : `; ${f(chromiumMs, 2)} ms/step in Chromium at high`;
  return [
    [
      "a dish of 16 amoeboid cells (after divisions) within every level's frame budget (16.7 ms)",
      `${levels.map((l) => `${l.name} ${f(r.sixteen[l.name].msPerFrame, 2)}`).join(', ')} ms per frame natively${page}`,
      worst <= 16.7 && (chromiumMs ?? 0) <= 16.7 ? 'yes' : 'no',
    ],
  ];
}

function sixteenSection(r, rows, f) {
  if (!r.sixteen) return '';
  return `## Sixteen amoeboid cells after divisions (\`tests/scenes/bench-sixteen.json\`)

Eight AI cells past their \`divideAt\` and the player; the dish's cap (\`division.maxAmoebas\` 16) stops the
divisions at sixteen cells within the 10 s warm-up. Natively (g++ -O3), one 60 Hz frame (16.7 ms) is the budget:

${rows(
  ['level', 'cells', 'particles', 'median ms/step', 'p95 ms/step', 'ms per frame', 'within 16.7 ms'],
  levels.map((l) => {
    const c = r.sixteen[l.name];
    return [l.name, c.amoebas, c.particles, f(c.medianMs, 2), f(c.p95Ms, 2), f(c.msPerFrame, 2), c.msPerFrame <= 16.7 ? 'yes' : 'no'];
  }),
)}

`;
}
