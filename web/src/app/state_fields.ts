// Reads of state-buffer fields the game and the snapshot need beyond the decoder's typed
// accessors (docs/state-buffer.md: the absorption fields appended to records, header words 15
// and 48–50). Every read checks the record's stride or the header's size first, so an older core
// that lacks a field reads as 0, never as a neighbour's word.
import { Section, type StateBuffer } from '../core/state_buffer';

// Header words.
const H_IMPROPER = 15;
const H_FULL_PLATELETS = 48;
const H_DORMANT_RIGID = 49;
const H_SUBSTEPS = 50;

// Amoeba record words (absorption).
const A_AGAR_INSIDE = 14;
const A_RIGID_INSIDE = 15;
const A_AGAR_CONSUMED = 16;
const A_RIGID_CONSUMED = 17;
const A_AREA_CONSUMED = 18;
const A_START_PARTICLES = 19;

// Soft-body record words.
const S_STAGE = 13;
const S_SCALE = 14;
const S_FLAGS = 15;
export const SOFT_BODY_RIGID_CELL = 1;
/** Soft-body flags bit 0: the player could absorb it now (the green arrow). */
export const SOFT_FLAG_ABSORBABLE = 1;

// Agar record words.
const G_STAGE = 4;

/** Object stages (soft bodies and agar). */
export const STAGE_FREE = 0;

// Event record words.
const E_KIND = 4;
const E_SIZE = 5;
const E_CELL = 6;
export const EVENT_ABSORPTION_STARTED = 2;
export const EVENT_ABSORBED = 3;
export const EVENT_CONSUMED = 4;

function u32At(s: StateBuffer, section: Section, i: number, word: number): number {
  return s.stride(section) > word ? s.u32[s.record(section, i) + word]! : 0;
}

function f32At(s: StateBuffer, section: Section, i: number, word: number): number {
  return s.stride(section) > word ? s.f32[s.record(section, i) + word]! : 0;
}

function header(s: StateBuffer, word: number): number {
  return s.headerWords > word ? s.u32[s.baseWord + word]! : 0;
}

export const improperEntries = (s: StateBuffer): number => header(s, H_IMPROPER);
export const fullDetailPlatelets = (s: StateBuffer): number => header(s, H_FULL_PLATELETS);
export const dormantRigidCells = (s: StateBuffer): number => header(s, H_DORMANT_RIGID);
/** Substeps of the active quality level; 1 for a core that does not report it. */
export const substeps = (s: StateBuffer): number => header(s, H_SUBSTEPS) || 1;

export const agarInside = (s: StateBuffer, a: number): number => u32At(s, Section.Amoebas, a, A_AGAR_INSIDE);
export const rigidInside = (s: StateBuffer, a: number): number => u32At(s, Section.Amoebas, a, A_RIGID_INSIDE);
export const agarConsumed = (s: StateBuffer, a: number): number => u32At(s, Section.Amoebas, a, A_AGAR_CONSUMED);
export const rigidConsumed = (s: StateBuffer, a: number): number => u32At(s, Section.Amoebas, a, A_RIGID_CONSUMED);
export const areaConsumed = (s: StateBuffer, a: number): number => f32At(s, Section.Amoebas, a, A_AREA_CONSUMED);
export const startParticles = (s: StateBuffer, a: number): number => u32At(s, Section.Amoebas, a, A_START_PARTICLES);

export const softBodyStage = (s: StateBuffer, i: number): number => u32At(s, Section.SoftBodies, i, S_STAGE);
export const softBodyScale = (s: StateBuffer, i: number): number =>
  s.stride(Section.SoftBodies) > S_SCALE ? s.f32[s.record(Section.SoftBodies, i) + S_SCALE]! : 1;
export const softBodyFlags = (s: StateBuffer, i: number): number => u32At(s, Section.SoftBodies, i, S_FLAGS);
export const agarStage = (s: StateBuffer, i: number): number => u32At(s, Section.Agar, i, G_STAGE);

export const eventKind = (s: StateBuffer, i: number): number => u32At(s, Section.Events, i, E_KIND);
export const eventSize = (s: StateBuffer, i: number): number => f32At(s, Section.Events, i, E_SIZE);
export const eventCell = (s: StateBuffer, i: number): number => u32At(s, Section.Events, i, E_CELL);

/** Index of the player's amoeba record, or -1. */
export function playerIndex(s: StateBuffer): number {
  const p = s.playerIndex;
  return p >= 0 && p < s.amoebaCount ? p : -1;
}

export function rigidCellCount(s: StateBuffer): number {
  let n = 0;
  for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyKind(i) === SOFT_BODY_RIGID_CELL) n++;
  return n;
}

/** Rigid cells the player could absorb now (soft-body flag bit 0). */
export function absorbableRigidCells(s: StateBuffer): number {
  let n = 0;
  for (let i = 0; i < s.softBodyCount; i++) {
    if (s.softBodyKind(i) === SOFT_BODY_RIGID_CELL && softBodyFlags(s, i) & SOFT_FLAG_ABSORBABLE) n++;
  }
  return n;
}
