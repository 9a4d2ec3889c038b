// The smooth step every drawing rule fades and edges with (GLSL's smoothstep): 0 up to e0, 1 from
// e1, the cubic 3t² − 2t³ between; with e0 > e1 it runs downward.
export function smooth(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}
