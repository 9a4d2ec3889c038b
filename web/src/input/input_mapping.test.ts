// Input mapping: screen → world through the camera, the button bit set, the key map, wheel zoom.
import { describe, expect, it } from 'vitest';
import { Buttons } from '../core/phago_core';
import { Camera, DEFAULT_LIMITS } from '../render/camera';
import { buttonBits } from './buttons';
import { keyAction, keyCommand, KEY_ZOOM_STEP, pinchZoomFactor, wheelZoomFactor } from './key_map';
import { goalAhead, KEY_GOAL_AHEAD, steerDirection } from './key_steer';

describe('screen to world through the camera', () => {
  const cam = () => {
    const c = new Camera(10);
    c.setViewport(800, 600);
    c.x = 5;
    c.y = -3;
    return c;
  };

  it('maps the screen centre to the camera centre and flips y (world y is up)', () => {
    const c = cam();
    expect(c.screenToWorld(400, 300)).toEqual({ x: 5, y: -3 });
    expect(c.screenToWorld(500, 300)).toEqual({ x: 15, y: -3 });
    expect(c.screenToWorld(400, 200)).toEqual({ x: 5, y: 7 });
  });

  it('round-trips with worldToScreen at any zoom', () => {
    const c = cam();
    for (const z of [3, 7.5, 41]) {
      c.zoom = z;
      const w = c.screenToWorld(123, 456);
      const s = c.worldToScreen(w.x, w.y);
      expect(s.x).toBeCloseTo(123, 9);
      expect(s.y).toBeCloseTo(456, 9);
    }
  });

  it('gives a new goal for a still cursor when the camera moves', () => {
    const c = cam();
    const before = c.screenToWorld(600, 300);
    c.follow(25, -3, 0.5);
    const after = c.screenToWorld(600, 300);
    expect(after.x).toBeGreaterThan(before.x);
  });

  it('keeps the view over the dish, centring a dish smaller than the view', () => {
    const c = cam(); // 800 × 600 px at zoom 10: 80 × 60 world units
    c.x = -1000;
    c.keepInside(-100, -50, 100, 50, 5);
    expect(c.x).toBe(-105 + 40);
    c.zoom = 2; // 400 × 300 units: wider than the dish plus margins
    c.keepInside(-100, -50, 100, 50, 5);
    expect([c.x, c.y]).toEqual([0, 0]);
  });

  it('clamps zoom to its limits and eases toward the target', () => {
    const c = cam();
    c.zoomBy(1e6);
    expect(c.targetZoom).toBe(DEFAULT_LIMITS.maxZoom);
    c.zoomBy(1e-9);
    expect(c.targetZoom).toBe(DEFAULT_LIMITS.minZoom);
    c.zoomBy(NaN);
    expect(c.targetZoom).toBe(DEFAULT_LIMITS.minZoom);
    c.zoom = 10;
    c.follow(c.x, c.y, 0.05);
    expect(c.zoom).toBeLessThan(10);
    expect(c.zoom).toBeGreaterThan(DEFAULT_LIMITS.minZoom);
  });
});

describe('buttons and keys', () => {
  it('packs held controls into the core bit set', () => {
    expect(buttonBits({ move: false, consume: false, split: false })).toBe(0);
    expect(buttonBits({ move: true, consume: false, split: false })).toBe(Buttons.MOVE);
    expect(buttonBits({ move: false, consume: true, split: false })).toBe(Buttons.CONSUME);
    expect(buttonBits({ move: true, consume: true, split: false })).toBe(3);
    expect(buttonBits({ move: false, consume: false, split: true })).toBe(Buttons.SPLIT);
    expect([Buttons.MOVE, Buttons.CONSUME, Buttons.SPLIT]).toEqual([1, 2, 4]);
  });

  it('binds arrows and WASD to steer, - and + to zoom, Q to consume and Space to split, by physical key', () => {
    for (const [codes, action] of [
      [['ArrowUp', 'KeyW'], 'up'],
      [['ArrowDown', 'KeyS'], 'down'],
      [['ArrowLeft', 'KeyA'], 'left'],
      [['ArrowRight', 'KeyD'], 'right'],
      [['Minus', 'NumpadSubtract'], 'zoomOut'],
      [['Equal', 'NumpadAdd'], 'zoomIn'],
      [['KeyQ'], 'consume'],
      [['Space'], 'split'],
    ] as const)
      for (const code of codes) expect(keyAction(code), code).toBe(action);
    expect(keyAction('KeyE')).toBeNull();
    expect(KEY_ZOOM_STEP).toBeGreaterThan(1);
  });

  it('zooms out when the wheel scrolls down, in when up, bounded per event', () => {
    expect(wheelZoomFactor(100, 0)).toBeLessThan(1);
    expect(wheelZoomFactor(-100, 0)).toBeGreaterThan(1);
    expect(wheelZoomFactor(3, 1)).toBeCloseTo(wheelZoomFactor(48, 0), 9);
    expect(wheelZoomFactor(1e9, 0)).toBeGreaterThan(0.4);
  });
});

describe('keyboard steering', () => {
  const keys = (held: string) => ({ up: held.includes('u'), down: held.includes('d'), left: held.includes('l'), right: held.includes('r') });

  it('gives a unit direction per key, world y up, and combines two keys into a diagonal', () => {
    expect(steerDirection(keys('r'))).toEqual({ x: 1, y: 0 });
    expect(steerDirection(keys('u'))).toEqual({ x: 0, y: 1 });
    expect(steerDirection(keys('d'))).toEqual({ x: 0, y: -1 });
    const d = steerDirection(keys('ul'))!;
    expect(d.x).toBeCloseTo(-Math.SQRT1_2, 12);
    expect(d.y).toBeCloseTo(Math.SQRT1_2, 12);
  });

  it('gives no direction with no key or with opposite keys only', () => {
    expect(steerDirection(keys(''))).toBeNull();
    expect(steerDirection(keys('lr'))).toBeNull();
    expect(steerDirection(keys('udlr'))).toBeNull();
    expect(steerDirection(keys('lru'))).toEqual({ x: 0, y: 1 });
  });

  it('puts the goal ahead of the cell, beyond its radius, the same every time', () => {
    const area = Math.PI * 8 * 8,
      out = { x: 0, y: 0 };
    goalAhead(10, -4, area, { x: 0, y: 1 }, out);
    expect(out.x).toBe(10);
    expect(out.y).toBeCloseTo(-4 + 8 + KEY_GOAL_AHEAD, 12);
    const again = { x: 0, y: 0 };
    goalAhead(10, -4, area, { x: 0, y: 1 }, again);
    expect(again).toEqual(out);
  });
});

describe('page commands and touch', () => {
  it('binds Esc and P to pause, F to the FPS overlay, H to help; Q and WASD stay controls', () => {
    expect(keyCommand('Escape')).toBe('pause');
    expect(keyCommand('KeyP')).toBe('pause');
    expect(keyCommand('KeyF')).toBe('fps');
    expect(keyCommand('KeyH')).toBe('help');
    expect(keyCommand('KeyM')).toBe('mute');
    expect(keyCommand('KeyO')).toBe('optics');
    expect(keyCommand('KeyC')).toBe('chemistry');
    expect(keyCommand('KeyQ')).toBeNull();
    expect(keyAction('KeyP')).toBeNull();
  });

  it("zooms by the change of the fingers' spread when pinching, bounded per event", () => {
    expect(pinchZoomFactor(100, 150)).toBeCloseTo(1.5, 9);
    expect(pinchZoomFactor(200, 100)).toBeCloseTo(0.5, 9);
    expect(pinchZoomFactor(100, 1000)).toBe(2);
    expect(pinchZoomFactor(0, 100)).toBe(1);
  });
});
