// A seeded bot that plays game rounds on the real wasm build, going for one food kind first, and
// measures how long each kind takes to reach, absorb and digest (docs/game.md, "Balance"). The
// scoring table of web/src/app/game_rules.ts is derived from these times.
//
//   node scripts/bench/balance.mjs [--dishes N] [--seconds S] [--meals]
//
// Strategies: "agar" (nearest free agar pellet), "small" / "large" (the smallest / largest
// paramecium it could swallow now, agar while none is absorbable). Each dish is one seed of
// public/scenes/game.json at the default quality; the bot aims at its target, holds Q as soon as
// something is inside (standing still: the cell crawls slowly while it digests anyway) and picks
// the next target once it is empty. Prints one JSON object: per kind the median and mean times
// and how many were eaten, and per strategy what it ate and its points per second under the
// SCORING table of game_rules.ts (read from that file, so the table has one home), and per kind
// the area the cell gained by a meal (docs/game.md, "Growth").
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { checked, withString } from '../core_calls.mjs';
import {
  AgarWord,
  AmoebaWord,
  EventType,
  EventWord,
  HeaderWord,
  ObjectKind,
  recordWord,
  Section,
  SoftBodyFlag,
  SoftBodyKind,
  SoftBodyWord,
  Stage,
  TableEntry,
  SECTION_TABLE,
  TABLE_ENTRY_WORDS,
} from '../state_layout.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const gen = `${root}web/src/core/generated/`;
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const DISHES = arg('dishes', 8),
  SECONDS = arg('seconds', 90);
const { default: create } = await import(`${gen}phago_core.js`);
const m = await create({ wasmBinary: readFileSync(`${gen}phago_core.wasm`) });
const rules = readFileSync(`${root}web/src/app/game_rules.ts`, 'utf8');
const table = Object.fromEntries(
  [...rules.slice(rules.indexOf('SCORING = {'), rules.indexOf('} as const')).matchAll(/(\w+): ([\d.]+),/g)].map((x) => [x[1], Number(x[2])]),
);
const points = (kind, area) =>
  kind === ObjectKind.Agar
    ? table.agarPoints
    : Math.max(table.rigidMinPoints, Math.round((table.rigidBasePoints + area * table.rigidPointsPerArea) / table.rigidRounding) * table.rigidRounding);
const scene = readFileSync(`${root}public/scenes/game.json`, 'utf8');
const dt = JSON.parse(scene).physics.timeStep;

// The cell's area this long after a meal is digested, less its area when the swallow started, is
// the growth a player sees (the new particles go in a few a step).
const GROWTH_SETTLE = 1;

const count = (u32, b, s) => u32[b + SECTION_TABLE + s * TABLE_ENTRY_WORDS + TableEntry.count];

function play(seed, strategy) {
  const w = checked(
    m,
    withString(m, scene, (p, n) => m._phago_world_create(p, n, seed)),
    'create',
  );
  const meals = []; // { kind, size, reach, absorb, digest, grew }
  const settling = []; // meals digested less than GROWTH_SETTLE ago, with the area before the swallow
  let phaseStart = 0,
    started = 0,
    absorbed = 0,
    before = 0,
    current = null,
    leaks = 0;
  try {
    m._phago_world_step(w, 0);
    for (let step = 0; step * dt < SECONDS; step++) {
      const u32 = m.HEAPU32,
        f32 = m.HEAPF32,
        b = m._phago_world_state(w) >>> 2;
      const t = f32[b + HeaderWord.time];
      const me = recordWord(u32, b, Section.Amoebas, u32[b + HeaderWord.playerIndex]);
      const cx = f32[me + AmoebaWord.centroidX],
        cy = f32[me + AmoebaWord.centroidY];
      leaks = Math.max(leaks, u32[b + HeaderWord.leaked]);
      const area = f32[me + AmoebaWord.area];
      while (settling.length && t >= settling[0].until) {
        const s = settling.shift();
        s.meal.grew = area - s.before;
      }
      for (let i = 0, n = count(u32, b, Section.Events); i < n; i++) {
        const e = recordWord(u32, b, Section.Events, i);
        if (u32[e + EventWord.cell] !== u32[me + AmoebaWord.id]) continue;
        const type = u32[e + EventWord.type],
          kind = u32[e + EventWord.kind];
        if (kind === ObjectKind.Particle) continue;
        if (type === EventType.AbsorptionStarted) {
          started = t;
          before = area;
        } else if (type === EventType.Absorbed) {
          absorbed = t;
          current = { kind, size: f32[e + EventWord.size], reach: started - phaseStart, absorb: t - started, before };
        } else if (type === EventType.Consumed && current) {
          current.digest = t - absorbed;
          meals.push(current);
          settling.push({ meal: current, before: current.before, until: t + GROWTH_SETTLE });
          delete current.before;
          current = null;
          phaseStart = t;
        } else if (type === EventType.AbsorptionFailed) started = 0;
      }
      const inside = u32[me + AmoebaWord.agarInside] + u32[me + AmoebaWord.rigidInside];
      let buttons = 0,
        gx = cx,
        gy = cy;
      if (inside > 0) buttons = 2;
      else {
        const target = pick(u32, f32, b, cx, cy, strategy);
        if (target) {
          gx = target.x;
          gy = target.y;
          buttons = 1;
        }
      }
      checked(m, m._phago_world_set_input(w, gx, gy, buttons), 'input');
      checked(m, m._phago_world_step(w, 1), 'step');
    }
  } finally {
    m._phago_world_destroy(w);
  }
  return { meals, leaks };
}

function pick(u32, f32, b, cx, cy, strategy) {
  let best = null;
  if (strategy !== 'agar') {
    for (let i = 0, n = count(u32, b, Section.SoftBodies); i < n; i++) {
      const r = recordWord(u32, b, Section.SoftBodies, i);
      if (u32[r + SoftBodyWord.kind] !== SoftBodyKind.RigidCell || !(u32[r + SoftBodyWord.flags] & SoftBodyFlag.Absorbable)) continue;
      const size = f32[r + SoftBodyWord.restRadius];
      const x = f32[r + SoftBodyWord.kernelX],
        y = f32[r + SoftBodyWord.kernelY];
      const d = Math.hypot(x - cx, y - cy);
      const score = strategy === 'small' ? size * 100 + d : -size * 100 + d;
      if (!best || score < best.score) best = { x, y, score };
    }
    if (best) return best;
  }
  for (let i = 0, n = count(u32, b, Section.Agar); i < n; i++) {
    const a = recordWord(u32, b, Section.Agar, i);
    if (u32[a + AgarWord.stage] !== Stage.Free) continue;
    const x = f32[a + AgarWord.x],
      y = f32[a + AgarWord.y];
    const d = Math.hypot(x - cx, y - cy);
    if (!best || d < best.score) best = { x, y, score: d };
  }
  return best;
}

const quantile = (xs, q) => {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};
const round = (x, d = 2) => Math.round(x * 10 ** d) / 10 ** d;

const out = { dishes: DISHES, seconds: SECONDS, table, strategies: {}, kinds: {} };
const all = { agar: [], rigid: [] };
for (const strategy of ['agar', 'small', 'large']) {
  const per = { agar: 0, rigid: 0, rigidAreas: [], maxLeaks: 0, points: 0 };
  for (let d = 0; d < DISHES; d++) {
    const { meals, leaks } = play(1000 + d, strategy);
    per.maxLeaks = Math.max(per.maxLeaks, leaks);
    for (const meal of meals) {
      per.points += points(meal.kind, meal.size);
      if (meal.kind === ObjectKind.Agar) {
        per.agar++;
        all.agar.push(meal);
      } else {
        per.rigid++;
        per.rigidAreas.push(round(meal.size, 1));
        all.rigid.push(meal);
      }
    }
  }
  out.strategies[strategy] = {
    agarPerRound: round(per.agar / DISHES),
    rigidPerRound: round(per.rigid / DISHES),
    rigidAreas: per.rigidAreas,
    maxLeaks: per.maxLeaks,
    pointsPerSecond: round(per.points / (DISHES * SECONDS)),
  };
}
for (const [kind, meals] of Object.entries(all)) {
  const f = (k) => meals.map((x) => x[k]);
  const total = meals.map((x) => x.reach + x.absorb + x.digest);
  const grown = meals.filter((x) => x.grew !== undefined);
  const grewMedian = (f) => round(quantile(grown.map(f), 0.5));
  out.kinds[kind] = {
    n: meals.length,
    reachMedian: round(quantile(f('reach'), 0.5)),
    absorbMedian: round(quantile(f('absorb'), 0.5)),
    absorbP10: round(quantile(f('absorb'), 0.1)),
    absorbP90: round(quantile(f('absorb'), 0.9)),
    digestMedian: round(quantile(f('digest'), 0.5)),
    totalMean: round(total.reduce((a, b) => a + b, 0) / Math.max(1, total.length)),
    sizeMean: round(meals.reduce((a, x) => a + x.size, 0) / Math.max(1, meals.length)),
    // the cell's area gained per meal (units²) and per point scored
    grewMedian: grewMedian((x) => x.grew),
    grewPerPointMedian: grewMedian((x) => x.grew / points(x.kind, x.size)),
  };
}
if (process.argv.includes('--meals')) out.rigidMeals = all.rigid.map((x) => [round(x.size, 1), round(x.reach), round(x.absorb), round(x.digest)]);
console.log(JSON.stringify(out, null, 1));
