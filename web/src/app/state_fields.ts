// What the game and the snapshot derive from the state buffer beyond single fields (those are
// read by name through StateBuffer's generated readers, docs/state-buffer.md).
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag, SoftBodyFlag, SoftBodyKind } from '../core/state_layout';

/** Index of the player's amoeba record, or -1. */
export function playerIndex(s: StateBuffer): number {
  const p = s.playerIndex;
  return p >= 0 && p < s.amoebaCount ? p : -1;
}

/** Indices of the player's amoeba records: after a division (issue 16) it has more than one. */
export function playerCells(s: StateBuffer): number[] {
  const out: number[] = [];
  for (let i = 0; i < s.amoebaCount; i++) if (s.amoebaFlags(i) & AmoebaFlag.Player) out.push(i);
  return out;
}

export function rigidCellCount(s: StateBuffer): number {
  let n = 0;
  for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyKind(i) === SoftBodyKind.RigidCell) n++;
  return n;
}

/** Rigid cells the player could absorb now. */
export function absorbableRigidCells(s: StateBuffer): number {
  let n = 0;
  for (let i = 0; i < s.softBodyCount; i++) {
    if (s.softBodyKind(i) === SoftBodyKind.RigidCell && s.softBodyFlags(i) & SoftBodyFlag.Absorbable) n++;
  }
  return n;
}
