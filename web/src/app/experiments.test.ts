import { describe, expect, it } from 'vitest';
import { opticsChoices } from '../render/optics';
import { EXPERIMENT_SCENES } from './experiment_scenes';
import { EXPERIMENTS, findExperiment } from './experiments';
import { parseLaunchParams } from './url_params';

describe('the guided experiments', () => {
  it('every experiment has a scene and every scene listed has its experiment, in the same order', () => {
    expect(EXPERIMENTS.map((e) => e.id)).toEqual(Object.keys(EXPERIMENT_SCENES));
  });

  it('the imaging-modes experiment names as many modes as it links, and links every mode there is', () => {
    const e = findExperiment('imaging-modes')!;
    const words = ['one', 'two', 'three', 'four', 'five', 'six'];
    const counted = words.findIndex((w) => new RegExp(`\\b${w}\\b`, 'i').test(e.title)) + 1;
    expect(counted, e.title).toBe(e.links!.length);
    const linked = e.links!.map((l) => parseLaunchParams(`?${l.query}`).optics);
    expect(linked.join(', ')).toBe(opticsChoices());
  });

  it("every experiment's links are valid page parameters", () => {
    for (const e of EXPERIMENTS) for (const l of e.links ?? []) expect(() => parseLaunchParams(`?${l.query}`), `${e.id}: ${l.query}`).not.toThrow();
  });
});
