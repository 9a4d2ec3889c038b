// Readers for the state buffer's absorption fields (docs/state-buffer.md, appended to layout 1)
// that the shared decoder does not name yet. Each checks the section's stride first, so an older
// core that lacks the field reads as its neutral value.
import { Section, type StateBuffer } from '../core/state_buffer';

export const SOFT_BODY_RIGID = 1;

/** Absorption stages (soft bodies word 13, agar word 4). */
export const Stage = { Free: 0, Absorbing: 1, Absorbed: 2, Consuming: 3 } as const;

/** Event types (events word 0). */
export const EventType = { Leaked: 1, AbsorptionStarted: 2, Absorbed: 3, Consumed: 4, ImproperEntry: 5, AbsorptionFailed: 6 } as const;
/** Event object kinds (events word 4). */
export const EventKind = { Agar: 1, RigidCell: 2, Particle: 3 } as const;

export const SOFT_FLAG_ABSORBABLE = 1;
export const AMOEBA_FLAG_CONSUMING = 4;

function word(s: StateBuffer, section: Section, i: number, w: number): number {
  return s.stride(section) > w ? s.u32[s.record(section, i) + w]! : 0;
}

function float(s: StateBuffer, section: Section, i: number, w: number, fallback: number): number {
  return s.stride(section) > w ? s.f32[s.record(section, i) + w]! : fallback;
}

// Soft bodies
export const softFrontIndex = (s: StateBuffer, i: number): number => word(s, Section.SoftBodies, i, 12);
export const softStage = (s: StateBuffer, i: number): number => word(s, Section.SoftBodies, i, 13);
export const softScale = (s: StateBuffer, i: number): number => float(s, Section.SoftBodies, i, 14, 1);
export const softFlags = (s: StateBuffer, i: number): number => word(s, Section.SoftBodies, i, 15);
/** Owner of an absorbed rigid cell: not in layout 1 yet (word 16 proposed); 0 when absent. */
export const softOwner = (s: StateBuffer, i: number): number => word(s, Section.SoftBodies, i, 16);
export const hasSoftOwner = (s: StateBuffer): boolean => s.stride(Section.SoftBodies) > 16;

// Agar
export const agarStage = (s: StateBuffer, i: number): number => word(s, Section.Agar, i, 4);
export const agarOwner = (s: StateBuffer, i: number): number => word(s, Section.Agar, i, 5);

// Amoebas
export const amoebaRigidInside = (s: StateBuffer, i: number): number => word(s, Section.Amoebas, i, 15);

// Particles
/** Stable particle id (word 4); falls back to the record index on an older core. */
export const particleIdAt = (s: StateBuffer, i: number, record: number): number =>
  s.stride(Section.Particles) > 4 ? s.u32[record + 4]! : i;

// Events
export const eventKind = (s: StateBuffer, i: number): number => word(s, Section.Events, i, 4);
export const eventSize = (s: StateBuffer, i: number): number => float(s, Section.Events, i, 5, 0);
export const eventCell = (s: StateBuffer, i: number): number => word(s, Section.Events, i, 6);
