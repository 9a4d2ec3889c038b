// Why Space (SPLIT) did nothing: a refused press is otherwise silent, and a newcomer takes it for a
// broken key. The core decides division (wasm/src/division.cpp Division::canDivide: each daughter
// at least the scene's division.minArea, no swallowed paramecium held, not swallowing, the player's
// cells under division.maxCells, the dish under division.maxAmoebas); this words those refusals
// from the state buffer. Pure, tested in split_hint.test.ts.

/** The core's defaults (wasm/src/scene.h, DivisionDef). */
export const DEFAULT_MIN_AREA = 100;
export const DEFAULT_MAX_CELLS = 8;
export const DEFAULT_MAX_AMOEBAS = 16;

export interface SplitCell {
  area: number;
  /** The core's canDivide flag: a press now divides it. */
  canDivide: boolean;
  /** Dividing or fusing already (the furrow is on screen). */
  remodelling: boolean;
  /** Paramecia swallowed and not yet digested (amoebaRigidInside): it divides once they are. */
  holdsParamecium: boolean;
  /** Frozen: swallowing a paramecium, engulfing a cell or being engulfed (holds still for seconds). */
  frozen: boolean;
}

/** The scene's division rules the hint words (the core has checked them). */
export interface SplitRules {
  minArea: number;
  maxCells: number;
  maxAmoebas: number;
}

/** The hint for a split pressed now, or null when the press does something (a cell divides, one
 * is already dividing or fusing) or is refused for a reason the core resolves itself (a pellet in
 * its gate or a meal's cytoplasm still growing: the press waits for it). `amoebas`: every amoeboid
 * cell in the dish, all kinds. */
export function splitRefusal(cells: readonly SplitCell[], amoebas: number, rules: SplitRules): string | null {
  if (cells.length === 0 || cells.some((c) => c.canDivide || c.remodelling)) return null;
  if (cells.length >= rules.maxCells) return `No more splits: you have ${cells.length} cells, the most a dish allows. Two that touch fuse into one.`;
  if (amoebas >= rules.maxAmoebas) return `No room to divide: the dish holds ${rules.maxAmoebas} amoeboid cells at most.`;
  const need = 2 * rules.minArea;
  const big = cells.filter((c) => c.area >= need);
  if (big.length === 0) {
    const biggest = Math.max(...cells.map((c) => c.area));
    return `Too small to divide: a cell splits from ${Math.ceil(need)} units², yours is ${Math.floor(biggest)}. Eat to grow.`;
  }
  if (big.some((c) => c.frozen)) return 'Busy swallowing: a cell divides once what it takes in is inside.';
  if (big.some((c) => c.holdsParamecium)) return 'Digest the paramecium first: a cell holding one divides once it is digested.';
  return null;
}

/** The scene's division rules (the core has checked them), each else the core's default. */
export function sceneSplitRules(sceneText: string): SplitRules {
  let d: Record<string, unknown> = {};
  try {
    const v = (JSON.parse(sceneText) as { division?: unknown }).division;
    if (v && typeof v === 'object') d = v as Record<string, unknown>;
  } catch {
    // not JSON: the defaults
  }
  const num = (v: unknown, dflt: number) => (typeof v === 'number' && Number.isFinite(v) && v > 0 ? v : dflt);
  return { minArea: num(d.minArea, DEFAULT_MIN_AREA), maxCells: num(d.maxCells, DEFAULT_MAX_CELLS), maxAmoebas: num(d.maxAmoebas, DEFAULT_MAX_AMOEBAS) };
}
