// The lab's view of one object: which one lies under a point, and what it is, how big and what it
// is doing now, all read from the state buffer of the frame (names and scale from the scene's
// microscope block, microscope.ts).
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag, SoftBodyKind, Stage } from '../core/state_layout';
import { objectName, type Microscope, type ObjectKind } from './microscope';

export interface ObjectRef {
  kind: ObjectKind;
  id: number;
}

export interface ObjectInfo extends ObjectRef {
  name: string;
  /** Where it is now (centroid, kernel or centre), world units. */
  x: number;
  y: number;
  /** Its size across (amoebas, discs) or end to end (paramecia), µm. */
  sizeMicrometres: number;
  /** What it is doing now, in a few words ("crawling", "being digested"). */
  activity: string;
}

/** What an object in `stage` (state buffer enum) is doing, for the card. */
export function stageActivity(stage: number, free: string): string {
  switch (stage) {
    case Stage.Absorbing:
      return 'being engulfed';
    case Stage.Absorbed:
      return 'engulfed, inside a food vacuole';
    case Stage.Consuming:
      return 'being digested';
    default:
      return free;
  }
}

/** What an amoeboid cell is doing, from its flags and what it holds. */
export function amoebaActivity(flags: number, inside: number): string {
  if (flags & AmoebaFlag.Consuming) return inside > 0 ? 'digesting' : 'trying to digest (nothing inside)';
  if (flags & AmoebaFlag.Frozen) return 'engulfing a cell';
  const holding = inside > 0 ? `, holding ${inside} engulfed` : '';
  return (flags & AmoebaFlag.Moving ? 'crawling' : 'resting') + holding;
}

/** Index of object `ref` in this frame's buffer, or -1 once it is gone. */
export function indexOf(s: StateBuffer, ref: ObjectRef): number {
  if (ref.kind === 'amoeba') {
    for (let i = 0; i < s.amoebaCount; i++) if (s.amoebaId(i) === ref.id) return i;
  } else if (ref.kind === 'agar') {
    for (let i = 0; i < s.agarCount; i++) if (s.agarId(i) === ref.id) return i;
  } else {
    for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyId(i) === ref.id) return i;
  }
  return -1;
}

/** Everything the card shows about `ref` now, or null once it is gone. */
export function describe(s: StateBuffer, m: Microscope, ref: ObjectRef): ObjectInfo | null {
  const i = indexOf(s, ref);
  if (i < 0) return null;
  const name = objectName(m, ref.kind, ref.id);
  const um = m.micrometresPerUnit;
  if (ref.kind === 'amoeba') {
    // The outline's widest extent, chain circles included.
    const v0 = s.amoebaFirstVertex(i),
      n = s.amoebaVertexCount(i);
    let across = 0;
    for (let a = 0; a < n; a++)
      for (let b = a + 1; b < n; b++) across = Math.max(across, Math.hypot(s.vertexX(v0 + a) - s.vertexX(v0 + b), s.vertexY(v0 + a) - s.vertexY(v0 + b)));
    return {
      ...ref,
      name,
      x: s.amoebaCentroidX(i),
      y: s.amoebaCentroidY(i),
      sizeMicrometres: (across + 2 * s.amoebaLinkRadius(i)) * um,
      activity: amoebaActivity(s.amoebaFlags(i), s.amoebaAgarInside(i) + s.amoebaRigidInside(i)),
    };
  }
  if (ref.kind === 'agar') {
    return {
      ...ref,
      name,
      x: s.agarX(i),
      y: s.agarY(i),
      sizeMicrometres: 2 * s.agarRadius(i) * um,
      activity: stageActivity(s.agarStage(i), 'free in the fluid'),
    };
  }
  const rigid = s.softBodyKind(i) === SoftBodyKind.RigidCell;
  // A rigid cell's rest radius is half its outer length; a platelet's reaches its satellites' centres.
  const half = rigid ? s.softBodyRestRadius(i) : s.softBodyRestRadius(i) + s.softBodySatelliteRadius(i);
  return {
    ...ref,
    name,
    x: s.softBodyKernelX(i),
    y: s.softBodyKernelY(i),
    sizeMicrometres: 2 * half * um,
    activity: rigid ? stageActivity(s.softBodyStage(i), 'swimming') : 'lying on the glass',
  };
}

/** The object under world point (x, y), `slack` world units of grace for small ones: the smallest
 * first, so a pellet inside a cell is found rather than the cell. */
export function pick(s: StateBuffer, x: number, y: number, slack: number): ObjectRef | null {
  let best: ObjectRef | null = null,
    bestSize = Infinity;
  const consider = (ref: ObjectRef, size: number) => {
    if (size < bestSize) {
      best = ref;
      bestSize = size;
    }
  };
  for (let i = 0; i < s.agarCount; i++) {
    const r = s.agarRadius(i);
    if (Math.hypot(s.agarX(i) - x, s.agarY(i) - y) <= r + slack) consider({ kind: 'agar', id: s.agarId(i) }, r);
  }
  for (let i = 0; i < s.softBodyCount; i++) {
    const first = s.softBodyFirstVertex(i),
      n = s.softBodyVertexCount(i);
    if (insideOutline(s, first, n, x, y, s.softBodySatelliteRadius(i) + slack)) {
      const kind: ObjectKind = s.softBodyKind(i) === SoftBodyKind.RigidCell ? 'rigidCell' : 'platelet';
      consider({ kind, id: s.softBodyId(i) }, s.softBodyRestRadius(i));
    }
  }
  for (let i = 0; i < s.amoebaCount; i++) {
    if (insideOutline(s, s.amoebaFirstVertex(i), s.amoebaVertexCount(i), x, y, s.amoebaLinkRadius(i) + slack))
      consider({ kind: 'amoeba', id: s.amoebaId(i) }, Math.sqrt(s.amoebaArea(i)));
  }
  return best;
}

/** Whether (x, y) is inside the outline of vertices [first, first + n) or within `margin` of it. */
function insideOutline(s: StateBuffer, first: number, n: number, x: number, y: number, margin: number): boolean {
  let inside = false,
    near = Infinity;
  for (let a = 0, b = n - 1; a < n; b = a++) {
    const ax = s.vertexX(first + a),
      ay = s.vertexY(first + a),
      bx = s.vertexX(first + b),
      by = s.vertexY(first + b);
    if (ay > y !== by > y && x < ((bx - ax) * (y - ay)) / (by - ay) + ax) inside = !inside;
    near = Math.min(near, segmentDistance(x, y, ax, ay, bx, by));
  }
  return inside || near <= margin;
}

function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax,
    dy = by - ay,
    l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}
