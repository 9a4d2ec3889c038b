import { describe, expect, it } from 'vitest';
import { formatTimeFactor, KIND_NAMES, objectName, readMicroscope } from './microscope';

const scene = JSON.stringify({
  amoebas: [{ player: true }],
  rigidCells: [{ count: 2 }],
  platelets: [
    { count: 3 },
    {
      at: [
        [0, 0],
        [5, 5],
      ],
    },
  ],
  agar: [{ count: 4 }],
  microscope: { micrometresPerUnit: 0.65, timeFactor: 10, names: { amoebas: ['neutrophil'], platelets: ['red blood cell', 'platelet'], agar: ['bacterium'] } },
});

describe('the scene microscope block', () => {
  it('gives the scale and the time-lapse, with the defaults where left out', () => {
    const m = readMicroscope(scene);
    expect(m.micrometresPerUnit).toBe(0.65);
    expect(m.timeFactor).toBe(10);
    const bare = readMicroscope('{"agar":[{"count":1}]}');
    expect(bare.micrometresPerUnit).toBe(1);
    expect(bare.timeFactor).toBe(1);
    expect(objectName(bare, 'agar', 1)).toBe('agar pellet');
  });

  it('names each object by the list entry its id came from (ids in build order: amoebas, rigid cells, platelets, agar)', () => {
    const m = readMicroscope(scene);
    expect(objectName(m, 'amoeba', 1)).toBe('neutrophil');
    expect(objectName(m, 'rigidCell', 2)).toBe(KIND_NAMES.rigidCell);
    expect(objectName(m, 'rigidCell', 3)).toBe(KIND_NAMES.rigidCell);
    expect([4, 5, 6].map((id) => objectName(m, 'platelet', id))).toEqual(['red blood cell', 'red blood cell', 'red blood cell']);
    expect([7, 8].map((id) => objectName(m, 'platelet', id))).toEqual(['platelet', 'platelet']);
    expect([9, 12].map((id) => objectName(m, 'agar', id))).toEqual(['bacterium', 'bacterium']);
    expect(objectName(m, 'agar', 13)).toBe('agar pellet'); // made later: the kind's name
  });

  it("calls the thesis's platelets what they look like", () => {
    expect(KIND_NAMES.platelet).toBe('red blood cell');
  });

  it('shows the time factor as a time-lapse film does', () => {
    expect(formatTimeFactor(30)).toBe('×30');
    expect(formatTimeFactor(1)).toBe('×1');
    expect(formatTimeFactor(0.5)).toBe('×0.5');
  });
});
