import { describe, expect, it } from 'vitest';
import { DEFAULT_MIN_AREA, sceneMinArea, splitRefusal } from './split_hint';

const cell = (area: number, canDivide = false, remodelling = false) => ({ area, canDivide, remodelling });

describe('the hint for a split that did nothing', () => {
  it('says a cell too small to divide is too small, how big it must be and how big it is', () => {
    expect(splitRefusal([cell(111.6)], 60)).toBe('Too small to divide: a cell splits from 120 units², yours is 111. Eat to grow.');
    expect(splitRefusal([cell(90), cell(70)], 50)).toBe('Too small to divide: a cell splits from 100 units², yours is 90. Eat to grow.');
  });
  it('says nothing when the press divides, a cell is already dividing, or the core waits for a pellet', () => {
    expect(splitRefusal([cell(300, true)], 100)).toBeNull();
    expect(splitRefusal([cell(80), cell(300, true)], 100)).toBeNull();
    expect(splitRefusal([cell(150, false, true)], 100)).toBeNull();
    expect(splitRefusal([cell(250)], 100)).toBeNull(); // big enough: refused for a while only (a pellet in the gate)
    expect(splitRefusal([], 100)).toBeNull();
  });
  it("reads the scene's division.minArea, else the core's default", () => {
    expect(sceneMinArea('{"division":{"minArea":60}}')).toBe(60);
    expect(sceneMinArea('{"amoebas":[]}')).toBe(DEFAULT_MIN_AREA);
    expect(sceneMinArea('not json')).toBe(DEFAULT_MIN_AREA);
  });
});
