// Steering from the keyboard (arrows and WASD): the held direction keys give a direction, and the
// goal goes that far ahead of the cell's centroid. It is sent through the same setInput call as a
// held pointer's goal, so the input log (docs/replay.md) records it and replays reproduce it.

/** The held direction keys. */
export interface SteerKeys {
  up: boolean;
  down: boolean;
  left: boolean;
  right: boolean;
}

/** World units beyond the cell's radius where a keyboard goal sits (the crawl's speed does not
 * depend on the goal's distance, so this only has to lie outside the cell). */
export const KEY_GOAL_AHEAD = 25;

/** The unit direction of the held keys (world y up; diagonals combine, opposite keys cancel), or
 * null when they give none. */
export function steerDirection(k: SteerKeys): { x: number; y: number } | null {
  const x = (k.right ? 1 : 0) - (k.left ? 1 : 0),
    y = (k.up ? 1 : 0) - (k.down ? 1 : 0);
  if (x === 0 && y === 0) return null;
  const l = Math.hypot(x, y);
  return { x: x / l, y: y / l };
}

/** The goal `KEY_GOAL_AHEAD` beyond a cell of `area` centred at (cx, cy), in direction `dir`. */
export function goalAhead(cx: number, cy: number, area: number, dir: { x: number; y: number }, out: { x: number; y: number }): void {
  const reach = KEY_GOAL_AHEAD + Math.sqrt(Math.max(0, area) / Math.PI);
  out.x = cx + dir.x * reach;
  out.y = cy + dir.y * reach;
}
