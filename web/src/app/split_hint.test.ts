import { describe, expect, it } from 'vitest';
import { DEFAULT_MAX_AMOEBAS, DEFAULT_MAX_CELLS, DEFAULT_MIN_AREA, sceneSplitRules, splitRefusal } from './split_hint';

const cell = (area: number, o: { canDivide?: boolean; remodelling?: boolean; holdsParamecium?: boolean; frozen?: boolean } = {}) => ({
  area,
  canDivide: false,
  remodelling: false,
  holdsParamecium: false,
  frozen: false,
  ...o,
});
const rules = (minArea = 100, maxCells = 8, maxAmoebas = 16) => ({ minArea, maxCells, maxAmoebas });

describe('the hint for a split that did nothing', () => {
  it('says a cell too small to divide is too small, how big it must be and how big it is', () => {
    expect(splitRefusal([cell(111.6)], 1, rules(60))).toBe('Too small to divide: a cell splits from 120 units², yours is 111. Eat to grow.');
    expect(splitRefusal([cell(90), cell(70)], 2, rules(50))).toBe('Too small to divide: a cell splits from 100 units², yours is 90. Eat to grow.');
    // Too small and holding a paramecium: growing is what it needs (digesting grows it too).
    expect(splitRefusal([cell(150, { holdsParamecium: true })], 1, rules())).toMatch(/^Too small to divide/);
  });
  it('says a big enough cell holding a swallowed paramecium divides once it is digested', () => {
    expect(splitRefusal([cell(260, { holdsParamecium: true })], 3, rules())).toBe(
      'Digest the paramecium first: a cell holding one divides once it is digested.',
    );
  });
  it('says a big enough cell still swallowing (or engulfing) divides once what it takes in is inside', () => {
    expect(splitRefusal([cell(260, { frozen: true, holdsParamecium: true })], 3, rules())).toBe(
      'Busy swallowing: a cell divides once what it takes in is inside.',
    );
  });
  it("says the player's cells are at the scene's cap, and how they come down from it", () => {
    const eight = Array.from({ length: 8 }, () => cell(300));
    expect(splitRefusal(eight, 8, rules())).toBe('No more splits: you have 8 cells, the most a dish allows. Two that touch fuse into one.');
    expect(splitRefusal([cell(300), cell(300)], 2, rules(100, 2))).toMatch(/^No more splits: you have 2 cells/);
  });
  it('says a full dish (every kind of amoeboid cell counts) has no room for another', () => {
    expect(splitRefusal([cell(300)], 16, rules())).toBe('No room to divide: the dish holds 16 amoeboid cells at most.');
  });
  it('says nothing when the press divides, a cell is already dividing, or the core waits for a pellet', () => {
    expect(splitRefusal([cell(300, { canDivide: true })], 1, rules())).toBeNull();
    expect(splitRefusal([cell(80), cell(300, { canDivide: true })], 2, rules())).toBeNull();
    expect(splitRefusal([cell(150, { remodelling: true })], 1, rules())).toBeNull();
    expect(splitRefusal([cell(250)], 1, rules())).toBeNull(); // big enough: refused for a while only (a pellet in the gate)
    expect(splitRefusal([], 0, rules())).toBeNull();
  });
  it("reads the scene's division rules, each else the core's default", () => {
    expect(sceneSplitRules('{"division":{"minArea":60,"maxCells":4}}')).toEqual({ minArea: 60, maxCells: 4, maxAmoebas: DEFAULT_MAX_AMOEBAS });
    expect(sceneSplitRules('{"amoebas":[]}')).toEqual({ minArea: DEFAULT_MIN_AREA, maxCells: DEFAULT_MAX_CELLS, maxAmoebas: DEFAULT_MAX_AMOEBAS });
    expect(sceneSplitRules('not json')).toEqual({ minArea: DEFAULT_MIN_AREA, maxCells: DEFAULT_MAX_CELLS, maxAmoebas: DEFAULT_MAX_AMOEBAS });
  });
});
