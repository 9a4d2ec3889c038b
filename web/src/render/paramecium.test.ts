// The paramecium's shared geometry: the ellipse UV mapping of the outline, orientations, the
// silhouette, cilia placement and the beat.
import { describe, expect, it } from 'vitest';
import { beatPhase, ciliaSites, ciliumPose, outlineUV, silhouette, TAU, textureAngle, toPhysical, vacuoleFill, wrapAngle, type EllipseUV } from './paramecium';

const E: EllipseUV = { cu: 0.75, cv: 0.11, ru: 0.24, rv: 0.1 };
const upright = { turned: false, mirrored: false };
const uv = (t: number, o = upright) => {
  const out = new Float32Array(2);
  outlineUV(t, o, E, out, 0);
  return [out[0]!, out[1]!];
};

describe('outline UVs on the texture ellipse', () => {
  it('maps satellite 0 and count/2 (the long axis ends) to the ends of the ellipse major axis', () => {
    const n = 28;
    const [u0, v0] = uv((0 / n) * TAU);
    const [uh, vh] = uv((n / 2 / n) * TAU);
    expect(u0).toBeCloseTo(E.cu + E.ru, 6);
    expect(v0).toBeCloseTo(E.cv, 6);
    expect(uh).toBeCloseTo(E.cu - E.ru, 6);
    expect(vh).toBeCloseTo(E.cv, 6);
  });

  it('puts the counter-clockwise quarter (t = π/2, the oral side) at the image top (v runs down)', () => {
    const [u, v] = uv(Math.PI / 2);
    expect(u).toBeCloseTo(E.cu, 6);
    expect(v).toBeCloseTo(E.cv - E.rv, 6);
  });

  it('keeps every outline vertex on the ellipse for any orientation', () => {
    for (const o of [upright, { turned: true, mirrored: false }, { turned: false, mirrored: true }, { turned: true, mirrored: true }]) {
      for (let k = 0; k < 40; k++) {
        const [u, v] = uv((k / 40) * TAU, o) as [number, number];
        expect(((u - E.cu) / E.ru) ** 2 + ((v - E.cv) / E.rv) ** 2).toBeCloseTo(1, 5);
      }
    }
  });

  it('half-turns the image so the other end leads, and mirrors it for the other side up', () => {
    const turned = { turned: true, mirrored: false },
      mirrored = { turned: false, mirrored: true };
    expect(uv(0, turned)[0]).toBeCloseTo(E.cu - E.ru, 6); // satellite 0 now shows the posterior end
    expect(uv(Math.PI / 2, mirrored)[1]).toBeCloseTo(E.cv + E.rv, 6); // the oral side at the bottom
    expect(textureAngle(0.3, turned)).toBeCloseTo(0.3 + Math.PI, 9);
    expect(textureAngle(0.3, mirrored)).toBeCloseTo(-0.3, 9);
  });

  it('maps organelle positions with the same orientation as the outline', () => {
    const p = { x: 0, y: 0 };
    // A point at texture angle θ, radius 1, lands where the outline vertex of that θ is.
    for (const o of [upright, { turned: true, mirrored: false }, { turned: false, mirrored: true }, { turned: true, mirrored: true }]) {
      for (const t of [0.2, 1.3, 2.9, 4.4]) {
        const th = textureAngle(t, o);
        toPhysical(Math.cos(th), Math.sin(th), o, p);
        expect(p.x).toBeCloseTo(Math.cos(t), 6);
        expect(p.y).toBeCloseTo(Math.sin(t), 6);
      }
    }
  });
});

describe('silhouette', () => {
  it('stays inside the ellipse, touches it at the ends and notches the oral side', () => {
    let min = 1;
    for (let k = 0; k < 720; k++) {
      const s = silhouette((k / 720) * TAU);
      expect(s).toBeLessThanOrEqual(1);
      expect(s).toBeGreaterThan(0.8);
      min = Math.min(min, s);
    }
    expect(silhouette(0)).toBeCloseTo(1, 3);
    expect(silhouette(Math.PI)).toBeGreaterThan(0.99);
    expect(silhouette(1.05)).toBeLessThan(silhouette(-1.05)); // the oral groove is on one side only
  });

  it('wraps angles into (-π, π]', () => {
    expect(wrapAngle(3 * Math.PI)).toBeCloseTo(Math.PI, 9);
    expect(wrapAngle((-3 * Math.PI) / 2)).toBeCloseTo(Math.PI / 2, 9);
    expect(silhouette(0.7 + TAU)).toBeCloseTo(silhouette(0.7), 9);
  });
});

describe('cilia', () => {
  it('are spaced evenly by arc length, not by parametric angle', () => {
    const aspect = 0.4,
      sites = ciliaSites(120, aspect, upright);
    expect(sites).toHaveLength(120);
    const pt = (t: number) => [Math.cos(t), aspect * Math.sin(t)] as const;
    const gaps = sites.map((s, i) => {
      const a = pt(s.t),
        b = pt(sites[(i + 1) % sites.length]!.t);
      return Math.hypot(a[0] - b[0], a[1] - b[1]);
    });
    const mean = gaps.reduce((x, y) => x + y, 0) / gaps.length;
    for (const g of gaps) expect(Math.abs(g - mean) / mean).toBeLessThan(0.05);
  });

  it('run from the anterior end (along 0) to the posterior (along 1) on both sides, longer in the caudal tuft', () => {
    const sites = ciliaSites(100, 0.42, upright);
    const nearFront = sites.reduce((a, b) => (b.along < a.along ? b : a));
    const nearBack = sites.reduce((a, b) => (b.along > a.along ? b : a));
    expect(nearFront.along).toBeLessThan(0.02);
    expect(nearBack.along).toBeGreaterThan(0.98);
    expect(nearBack.length).toBeGreaterThan(1.5);
    // On the counter-clockwise side (t in (0, π)) increasing t heads to the rear.
    const left = sites.find((s) => s.t > 1 && s.t < 2)!,
      right = sites.find((s) => s.t > 4 && s.t < 5)!;
    expect(left.rear).toBe(1);
    expect(right.rear).toBe(-1);
    // Half-turned, the tuft moves to satellite 0's end.
    const turned = ciliaSites(100, 0.42, { turned: true, mirrored: false });
    const tuft = turned.reduce((a, b) => (b.length > a.length ? b : a));
    expect(Math.cos(tuft.t)).toBeGreaterThan(0.9);
  });

  it('beat fast forward and slowly back, in a wave that travels toward the rear', () => {
    const pose = { angle: 0, bend: 0 };
    const angles = Array.from({ length: 100 }, (_, i) => ciliumPose(i / 100, pose).angle);
    const up = angles.findIndex((a, i) => i > 0 && a < angles[i - 1]!); // end of the effective stroke
    expect(up).toBeGreaterThan(20);
    expect(up).toBeLessThan(45); // a third of the cycle
    expect(Math.max(...angles)).toBeGreaterThan(0.8);
    expect(Math.min(...angles)).toBeLessThan(-0.7);
    expect(ciliumPose(0.65, pose).bend).toBeLessThan(-0.5); // curled in recovery
    expect(ciliumPose(1.2, pose).angle).toBeCloseTo(ciliumPose(0.2, { angle: 0, bend: 0 }).angle, 9);
    // A crest at the front now is a little farther back a moment later.
    const phaseAt = (along: number, beats: number) => beatPhase(along, beats, false);
    expect(phaseAt(0.1, 1.1)).toBeCloseTo(phaseAt(0.1 + 0.1 / 5, 1.2), 9);
  });
});

describe('contractile vacuoles', () => {
  it('fill slowly and empty fast, periodically', () => {
    expect(vacuoleFill(0)).toBeCloseTo(0, 6);
    expect(vacuoleFill(0.5)).toBeGreaterThan(0.4);
    const peak = Array.from({ length: 1000 }, (_, i) => vacuoleFill(i / 1000));
    const top = peak.indexOf(Math.max(...peak));
    expect(top).toBeGreaterThan(800); // most of the cycle filling
    expect(vacuoleFill(0.3)).toBeCloseTo(vacuoleFill(2.3), 9);
  });
});
