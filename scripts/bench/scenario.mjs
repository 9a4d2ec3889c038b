// The benchmark's recorded session, mirrored from wasm/bench/scenario.h: the player's goal and
// the camera as functions of simulated time, so every build replays the same input.
export const VIEW_HALF_WIDTH = 42.5;
export const VIEW_HALF_HEIGHT = 26.5;

export function routeGoal(minX, minY, maxX, maxY, t) {
  const hx = 0.4 * (maxX - minX),
    hy = 0.4 * (maxY - minY);
  const a = (t * 2 * Math.PI) / 60;
  return [hx * Math.cos(a), hy * Math.sin(2 * a)];
}
