// window.phago.snapshot(): the stable inspection API (docs/snapshot.md). Plain JSON in world
// units; fields are only ever added, never renamed or removed.
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag, HeaderWord, Remodel, SoftBodyFlag, SoftBodyKind, Stage } from '../core/state_layout';
import type { RimReport } from '../render/amoeba_layer';
import type { Camera } from '../render/camera';
import type { Optics } from '../render/optics';
import type { SwallowCueReport } from '../render/swallow_layer';
import type { LabSnapshot } from './lab';
import type { PreyTally } from './round';
import type { ScaleBar } from './scale_bar_length';
import * as F from './state_fields';
import { fnv1aWords, hashHex } from './state_hash';
import type { Mode } from './url_params';

export type AppState = 'menu' | 'playing' | 'paused' | 'over';

export interface NearestAgar {
  x: number;
  y: number;
  radius: number;
  /** From the player's centroid to the pellet's centre. */
  distance: number;
}

export interface NearestRigidCell {
  x: number;
  y: number;
  /** End-to-end length at its current scale. */
  length: number;
  distance: number;
  /** The player could absorb it now (the green arrow). */
  absorbable: boolean;
}

export interface PlayerCell {
  id: number;
  x: number;
  y: number;
  area: number;
  particles: number;
  /** A split pressed now would divide it. */
  canDivide: boolean;
  /** Division or fusion under way: 'dividing', 'fusing' or null; `progress` 0..1. */
  remodel: 'dividing' | 'fusing' | null;
  progress: number;
  /** Seconds before it may fuse with a sister (0: it may). */
  fuseCooldown: number;
}

/** An AI rival cell (issue 17) as the player sees it. */
export interface RivalInfo {
  x: number;
  y: number;
  area: number;
  /** Big enough to engulf the player now: the red marker. */
  canEatPlayer: boolean;
  /** Small enough for the player to engulf now: a green marker. */
  playerCanEat: boolean;
  engulfingPlayer: boolean;
  /** Inside another cell (engulfed). */
  engulfed: boolean;
}

export interface Snapshot {
  frame: number;
  time: number;
  mode: Mode;
  player: { x: number; y: number; area: number; particles: number; links: number } | null;
  /** Every cell of the player's (issue 16: division adds them, fusion joins them): `player` is the first. */
  playerCells: PlayerCell[];
  counts: { amoebas: number; platelets: number; agar: number; particles: number; bodies: number; rigidCells: number; bacteria: number };
  leaked: number;
  camera: { x: number; y: number; zoom: number };
  error: string | null;
  // Absorption (issue 3).
  absorbed: { agar: number; rigidCells: number };
  consumed: { agar: number; rigidCells: number };
  improper: number;
  // The game (issue 4).
  state: AppState;
  paused: boolean;
  score: number;
  timeLeft: number | null;
  timeLimit: number | null;
  best: number | null;
  seed: number;
  scene: string | null;
  // Determinism and quality (issue 5).
  hash: string | null;
  hashAtStart: string | null;
  quality: string | null;
  qualityAuto: boolean;
  substeps: number;
  timeStep: number;
  detail: { fullPlatelets: number; sleepingRigidCells: number };
  nearestAgar: NearestAgar | null;
  nearestRigidCell: NearestRigidCell | null;
  absorbableRigidCells: number;
  /** The game's on-world hints (green arrows, consumption marker) are on: game mode only. */
  hints: boolean;
  notice: string | null;
  /** What the last frame drew of the amoeba rims (issue 11): crossings 0 = every rim simple. */
  rims: RimReport | null;
  /** The imaging mode the view shows (issue 18): brightfield, phase, darkfield or dic. */
  optics: Optics;
  // Rivals (issue 17).
  rivals: RivalInfo[];
  /** The player's cell is being pulled into another, or is inside one. */
  playerEngulfed: { being: boolean; done: boolean };
  /** Red danger arrows the last frame drew. */
  dangerMarkers: number;
  /** The swallow cues (issue 15) the last frame drew: where (world units), the ring's radius and
   * its opacity. Empty with the effects off or reduced motion. */
  swallowCues: SwallowCueReport[];
  /** The "+N" score popups the last frame drew over the world (each rises and fades over 2 s). */
  scorePopups: number;
  /** The chemical field (issue 17), or null in a scene without chemistry: its grid and attractant 0
   * at the player's centroid, as the core senses it. */
  chemistry: { columns: number; rows: number; attractants: number; atPlayer: number } | null;
  // The microscope to scale and the lab (issue 18, docs/lab.md).
  /** The scene's scale and time-lapse, and the scale bar the last frame showed. */
  microscope: MicroscopeReport | null;
  /** The lab's tools, in lab mode only. */
  lab: LabSnapshot | null;
  /** A clear round's prey (Chase, won on time, not on points): caught so far of the round's. */
  prey: PreyTally | null;
  /** The scene's best time in seconds when the round began (Chase: fastest clear; Survival:
   * longest), or null (none yet, or a score round). */
  record: number | null;
}

export interface MicroscopeReport {
  micrometresPerUnit: number;
  timeFactor: number;
  scaleBar: ScaleBar | null;
}

/** What the page knows besides the state buffer. */
export interface SnapshotContext {
  state: StateBuffer | null;
  camera: Camera;
  error: string | null;
  notice: string | null;
  mode: Mode;
  appState: AppState;
  score: number;
  timeLeft: number | null;
  timeLimit: number | null;
  best: number | null;
  seed: number;
  scene: string | null;
  hashAtStart: string | null;
  quality: string | null;
  qualityAuto: boolean;
  hints: boolean;
  rims?: RimReport | null;
  optics: Optics;
  microscope?: MicroscopeReport | null;
  lab?: LabSnapshot | null;
  dangerMarkers?: number;
  swallowCues?: SwallowCueReport[];
  scorePopups?: number;
  prey?: PreyTally | null;
  record?: number | null;
}

export function takeSnapshot(c: SnapshotContext): Snapshot {
  const s = c.state;
  const base = {
    mode: c.mode,
    camera: { x: c.camera.x, y: c.camera.y, zoom: c.camera.zoom },
    error: c.error,
    state: c.appState,
    paused: c.appState === 'paused',
    score: c.score,
    timeLeft: c.timeLeft,
    timeLimit: c.timeLimit,
    best: c.best,
    seed: c.seed,
    scene: c.scene,
    hashAtStart: c.hashAtStart,
    quality: c.quality,
    qualityAuto: c.qualityAuto,
    hints: c.hints,
    notice: c.notice,
    rims: c.rims ?? null,
    optics: c.optics,
    microscope: c.microscope ?? null,
    lab: c.lab ?? null,
    dangerMarkers: c.dangerMarkers ?? 0,
    swallowCues: c.swallowCues ?? [],
    scorePopups: c.scorePopups ?? 0,
    prey: c.prey ?? null,
    record: c.record ?? null,
  };
  if (!s) {
    return {
      ...base,
      frame: 0,
      time: 0,
      player: null,
      playerCells: [],
      counts: { amoebas: 0, platelets: 0, agar: 0, particles: 0, bodies: 0, rigidCells: 0, bacteria: 0 },
      leaked: 0,
      absorbed: { agar: 0, rigidCells: 0 },
      consumed: { agar: 0, rigidCells: 0 },
      improper: 0,
      hash: null,
      substeps: 1,
      timeStep: 0,
      detail: { fullPlatelets: 0, sleepingRigidCells: 0 },
      nearestAgar: null,
      nearestRigidCell: null,
      absorbableRigidCells: 0,
      rivals: [],
      playerEngulfed: { being: false, done: false },
      chemistry: null,
    };
  }
  const p = F.playerIndex(s);
  let platelets = 0;
  for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyKind(i) === SoftBodyKind.Platelet) platelets++;
  const px = p >= 0 ? s.amoebaCentroidX(p) : 0,
    py = p >= 0 ? s.amoebaCentroidY(p) : 0;
  return {
    ...base,
    frame: s.frame,
    time: s.time,
    player: p >= 0 ? { x: px, y: py, area: s.amoebaArea(p), particles: s.amoebaParticleCount(p), links: s.amoebaVertexCount(p) } : null,
    playerCells: F.playerCells(s).map((i) => ({
      id: s.amoebaId(i),
      x: s.amoebaCentroidX(i),
      y: s.amoebaCentroidY(i),
      area: s.amoebaArea(i),
      particles: s.amoebaParticleCount(i),
      canDivide: (s.amoebaFlags(i) & AmoebaFlag.CanDivide) !== 0,
      remodel: s.amoebaRemodel(i) === Remodel.Dividing ? 'dividing' : s.amoebaRemodel(i) === Remodel.Fusing ? 'fusing' : null,
      progress: s.amoebaRemodelProgress(i),
      fuseCooldown: s.amoebaFuseCooldown(i),
    })),
    counts: {
      amoebas: s.amoebaCount,
      platelets,
      agar: s.agarCount,
      particles: s.particlesInWorld,
      bodies: s.dynamicBodies,
      rigidCells: F.rigidCellCount(s),
      bacteria: s.bacteriumCount,
    },
    leaked: s.leaked,
    absorbed: p >= 0 ? { agar: s.amoebaAgarInside(p), rigidCells: s.amoebaRigidInside(p) } : { agar: 0, rigidCells: 0 },
    consumed: p >= 0 ? { agar: s.amoebaAgarConsumed(p), rigidCells: s.amoebaRigidConsumed(p) } : { agar: 0, rigidCells: 0 },
    improper: s.improperEntries,
    hash: stateHash(s),
    substeps: s.substeps,
    timeStep: s.timeStep,
    detail: { fullPlatelets: s.fullDetailPlatelets, sleepingRigidCells: s.dormantRigidCells },
    nearestAgar: p >= 0 ? nearestAgar(s, px, py) : null,
    nearestRigidCell: p >= 0 ? nearestRigidCell(s, px, py) : null,
    absorbableRigidCells: F.absorbableRigidCells(s),
    rivals: rivals(s),
    playerEngulfed: {
      being: p >= 0 && (s.amoebaFlags(p) & AmoebaFlag.BeingEngulfed) !== 0,
      done: p >= 0 && (s.amoebaFlags(p) & AmoebaFlag.Engulfed) !== 0,
    },
    chemistry: s.chemistryColumns > 0 ? chemistry(s) : null,
  };
}

function rivals(s: StateBuffer): RivalInfo[] {
  const out: RivalInfo[] = [];
  for (let i = 0; i < s.amoebaCount; i++) {
    const f = s.amoebaFlags(i);
    if (!(f & AmoebaFlag.Rival)) continue;
    out.push({
      x: s.amoebaCentroidX(i),
      y: s.amoebaCentroidY(i),
      area: s.amoebaArea(i),
      canEatPlayer: (f & AmoebaFlag.CanEatPlayer) !== 0,
      playerCanEat: (f & AmoebaFlag.PlayerCanEat) !== 0,
      engulfingPlayer: (f & AmoebaFlag.EngulfingPlayer) !== 0,
      engulfed: (f & AmoebaFlag.Engulfed) !== 0,
    });
  }
  return out;
}

function chemistry(s: StateBuffer): NonNullable<Snapshot['chemistry']> {
  const columns = s.chemistryColumns,
    rows = s.chemistryRows;
  return { columns, rows, attractants: Math.round(s.chemistryCellCount / (columns * rows)), atPlayer: s.playerConcentration };
}

/** FNV-1a over every word of the state buffer (the core's hash word taken as 0); equals the
 * core's own hash in header word `hash`. */
export function stateHashValue(s: StateBuffer): number {
  return fnv1aWords(s.u32, s.baseWord, s.totalWords, s.baseWord + HeaderWord.hash);
}

/** The state hash as 8 hex digits. */
export function stateHash(s: StateBuffer): string {
  return hashHex(stateHashValue(s));
}

/** The free (not absorbed) agar pellet nearest to (x, y). */
function nearestAgar(s: StateBuffer, x: number, y: number): NearestAgar | null {
  let best: NearestAgar | null = null;
  for (let i = 0; i < s.agarCount; i++) {
    if (s.agarStage(i) !== Stage.Free) continue;
    const d = Math.hypot(s.agarX(i) - x, s.agarY(i) - y);
    if (!best || d < best.distance) best = { x: s.agarX(i), y: s.agarY(i), radius: s.agarRadius(i), distance: d };
  }
  return best;
}

/** The free rigid cell nearest to (x, y), preferring one the player could absorb now. */
function nearestRigidCell(s: StateBuffer, x: number, y: number): NearestRigidCell | null {
  let best: NearestRigidCell | null = null;
  for (let i = 0; i < s.softBodyCount; i++) {
    if (s.softBodyKind(i) !== SoftBodyKind.RigidCell || s.softBodyStage(i) !== Stage.Free) continue;
    const cx = s.softBodyKernelX(i),
      cy = s.softBodyKernelY(i);
    const c: NearestRigidCell = {
      x: cx,
      y: cy,
      length: 2 * s.softBodyRestRadius(i),
      distance: Math.hypot(cx - x, cy - y),
      absorbable: (s.softBodyFlags(i) & SoftBodyFlag.Absorbable) !== 0,
    };
    if (!best || (c.absorbable && !best.absorbable) || (c.absorbable === best.absorbable && c.distance < best.distance)) best = c;
  }
  return best;
}
