// window.phago.snapshot(): the stable inspection API (docs/snapshot.md). Plain JSON in world
// units; fields are only ever added, never renamed or removed.
import { SOFT_BODY_PLATELET, type StateBuffer } from '../core/state_buffer';
import type { Camera } from '../render/camera';

export interface Snapshot {
  frame: number;
  time: number;
  mode: 'simulation';
  player: { x: number; y: number; area: number; particles: number; links: number } | null;
  counts: { amoebas: number; platelets: number; agar: number; particles: number; bodies: number };
  leaked: number;
  camera: { x: number; y: number; zoom: number };
  error: string | null;
}

export function takeSnapshot(s: StateBuffer | null, camera: Camera, error: string | null): Snapshot {
  const cam = { x: camera.x, y: camera.y, zoom: camera.zoom };
  if (!s) {
    return {
      frame: 0, time: 0, mode: 'simulation', player: null,
      counts: { amoebas: 0, platelets: 0, agar: 0, particles: 0, bodies: 0 },
      leaked: 0, camera: cam, error,
    };
  }
  const p = s.playerIndex;
  let platelets = 0;
  for (let i = 0; i < s.softBodyCount; i++) if (s.softBodyKind(i) === SOFT_BODY_PLATELET) platelets++;
  return {
    frame: s.frame,
    time: s.time,
    mode: 'simulation',
    player:
      p >= 0 && p < s.amoebaCount
        ? {
            x: s.amoebaCentroidX(p),
            y: s.amoebaCentroidY(p),
            area: s.amoebaArea(p),
            particles: s.amoebaParticleCount(p),
            links: s.amoebaVertexCount(p),
          }
        : null,
    counts: {
      amoebas: s.amoebaCount,
      platelets,
      agar: s.agarCount,
      particles: s.particlesInWorld,
      bodies: s.dynamicBodies,
    },
    leaked: s.leaked,
    camera: cam,
    error,
  };
}
