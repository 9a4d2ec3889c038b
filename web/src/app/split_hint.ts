// Why Space (SPLIT) did nothing: a press on a cell too small to divide is otherwise silent, and a
// newcomer takes it for a broken key. The core decides division (wasm/src/division.cpp: each
// daughter at least the scene's division.minArea); this only words the commonest refusal. Pure,
// tested in split_hint.test.ts.

/** The core's default division.minArea (wasm/src/scene.h, DivisionDef), units². */
export const DEFAULT_MIN_AREA = 100;

export interface SplitCell {
  area: number;
  /** The core's canDivide flag: a press now divides it. */
  canDivide: boolean;
  /** Dividing or fusing already (the furrow is on screen). */
  remodelling: boolean;
}

/** The hint for a split pressed now, or null when the press does something (a cell divides, one
 * is already dividing or fusing) or is refused for a reason the core resolves itself (a pellet in
 * its gate: the press waits for it). */
export function splitRefusal(cells: readonly SplitCell[], minArea: number): string | null {
  if (cells.length === 0 || cells.some((c) => c.canDivide || c.remodelling)) return null;
  const need = 2 * minArea;
  const biggest = Math.max(...cells.map((c) => c.area));
  if (biggest >= need) return null;
  return `Too small to divide: a cell splits from ${Math.ceil(need)} units², yours is ${Math.floor(biggest)}. Eat to grow.`;
}

/** The scene's division.minArea (the core has checked it), or the default. */
export function sceneMinArea(sceneText: string): number {
  try {
    const v = (JSON.parse(sceneText) as { division?: { minArea?: unknown } }).division?.minArea;
    return typeof v === 'number' && Number.isFinite(v) && v > 0 ? v : DEFAULT_MIN_AREA;
  } catch {
    return DEFAULT_MIN_AREA;
  }
}
