// The frame loop's fixed-step clock and the launch parameters.
import { describe, expect, it } from 'vitest';
import { FixedStepClock, MAX_SIM_SECONDS_PER_FRAME } from './fixed_step';
import { launchError, parseLaunchParams, parseMuted, sceneFor, unknownParamsNotice } from './url_params';

describe('fixed-step clock', () => {
  it('turns real time into whole steps and carries the remainder', () => {
    const c = new FixedStepClock(1 / 60);
    expect(c.advance(1 / 120)).toBe(0);
    expect(c.advance(1 / 120 + 1e-9)).toBe(1);
    expect(c.advance(2.5 / 60)).toBe(2);
    expect(c.advance(0.6 / 60)).toBe(1);
  });

  it('caps the simulated time per frame and drops the backlog of a stalled tab', () => {
    const c = new FixedStepClock(1 / 60);
    expect(c.advance(10)).toBe(Math.round(MAX_SIM_SECONDS_PER_FRAME * 60));
    expect(c.advance(0)).toBe(0);
    expect(c.advance(-1)).toBe(0);
  });

  it('caps in seconds, not steps: two substeps (half the step) get twice the steps per frame', () => {
    const one = new FixedStepClock(1 / 60),
      two = new FixedStepClock(1 / 120);
    const a = one.advance(10),
      b = two.advance(10);
    expect(b).toBe(2 * a);
    expect(a / 60).toBeCloseTo(b / 120, 9);
    expect(a / 60).toBeCloseTo(MAX_SIM_SECONDS_PER_FRAME, 9);
  });

  it('stops at a limit (the end of a round) and forgets time on reset', () => {
    const c = new FixedStepClock(1 / 60);
    expect(c.advance(3 / 60, 1)).toBe(1);
    expect(c.advance(0)).toBe(0); // the rest was dropped, not saved for later
    c.advance(0.9 / 60);
    c.reset();
    expect(c.advance(0.2 / 60)).toBe(0);
  });
});

describe('URL parameters', () => {
  it('defaults: no scene (the mode picks it), seed 1, start screen, 90-second round, quality from settings', () => {
    expect(parseLaunchParams('')).toEqual({ scene: null, seed: 1, mode: null, timeLimit: 90, quality: null, optics: null, experiment: null });
    expect(parseLaunchParams('?scene=test-invalid&seed=4242')).toMatchObject({ scene: 'test-invalid', seed: 4242 });
  });

  it('picks the demo scene for the simulation and the game scene for the game unless ?scene= is given', () => {
    expect(sceneFor({ scene: null }, 'simulation')).toBe('demo');
    expect(sceneFor({ scene: null }, 'game')).toBe('game');
    expect(sceneFor({ scene: 'zoo' }, 'game')).toBe('zoo');
  });

  it('reads ?mode=, ?timeLimit= and ?quality=', () => {
    expect(parseLaunchParams('?mode=game&timeLimit=2.5&quality=low')).toMatchObject({ mode: 'game', timeLimit: 2.5, quality: 'low' });
    expect(parseLaunchParams('?mode=simulation').mode).toBe('simulation');
    expect(parseLaunchParams('?mode=lab').mode).toBe('lab');
    expect(parseLaunchParams('?experiment=neutrophil-speed')).toMatchObject({ mode: 'lab', experiment: 'neutrophil-speed' });
    expect(sceneFor(parseLaunchParams('?experiment=pond-hunt'), 'lab')).toBe('pond-drop');
    expect(sceneFor(parseLaunchParams('?mode=lab'), 'lab')).toBe('blood-film');
    expect(() => parseLaunchParams('?experiment=nope')).toThrow(/experiment="nope".*"phagocytosis"/);
    expect(() => parseLaunchParams('?mode=game&experiment=phagocytosis')).toThrow(/belongs to the lab/);
  });

  it('reads ?optics= as one of the four imaging modes and refuses anything else, naming the value and the modes', () => {
    for (const m of ['brightfield', 'phase', 'darkfield', 'dic'] as const) expect(parseLaunchParams(`?optics=${m}`).optics).toBe(m);
    for (const bad of ['sepia', 'Phase', '', 'dic2'])
      expect(() => parseLaunchParams(`?optics=${bad}`), bad).toThrow(
        `invalid ?optics=${JSON.stringify(bad)}: the imaging mode is one of brightfield, phase, darkfield, dic`,
      );
  });

  it('refuses a parameter given twice, naming both values, instead of playing the first', () => {
    expect(() => parseLaunchParams('?mode=game&mode=lab')).toThrow('?mode= is given 2 times ("game", "lab"): give it once');
    expect(() => parseLaunchParams('?seed=1&seed=2&seed=1')).toThrow(/\?seed= is given 3 times/);
    expect(() => parseLaunchParams('?quality=low&quality=high')).toThrow(/\?quality= is given 2 times/);
  });

  it('names an unknown parameter and the known ones in a notice, with the one meant for a near miss', () => {
    expect(unknownParamsNotice('?qualty=low&mode=game')).toBe(
      'Unknown parameter ?qualty= (did you mean ?quality=?) ignored. The parameters are scene, seed, mode, experiment, timeLimit, quality, optics, muted, embed, allow.',
    );
    expect(unknownParamsNotice('?timelimit=30')).toContain('?timelimit= (did you mean ?timeLimit=?)');
    expect(unknownParamsNotice('?zzzzzz=1&b=2')).toMatch(/^Unknown parameters \?zzzzzz=, \?b= ignored\./);
    expect(unknownParamsNotice(`?${'x'.repeat(300)}=1`)!.length).toBeLessThan(200);
    expect(unknownParamsNotice('?mode=game&seed=3&timeLimit=30&quality=low&optics=dic&muted=1&embed=1&allow=https://a.example')).toBeNull();
    expect(unknownParamsNotice('')).toBeNull();
    // The rest still launches: an unknown name is no error.
    expect(launchError('?qualty=low&mode=game')).toBeNull();
  });

  it('takes ?muted=1 or 0 and refuses anything else; launchError reports what the page would stop on', () => {
    expect(parseMuted('?muted=1')).toBe(true);
    expect(parseMuted('?muted=0')).toBe(false);
    expect(parseMuted('')).toBeNull();
    expect(() => parseMuted('?muted=yes')).toThrow('invalid ?muted="yes": expected 1 or 0');
    expect(String(launchError('?seed=x'))).toContain('invalid ?seed="x"');
    expect(String(launchError('?muted=2'))).toContain('invalid ?muted="2"');
    expect(launchError('?mode=game&seed=4')).toBeNull();
  });

  it('refuses an overlong scene name without echoing it', () => {
    const long = 'a'.repeat(5000);
    expect(() => parseLaunchParams(`?scene=${long}`)).toThrow('invalid ?scene= (5000 characters): a scene name is at most 64 characters');
    expect(parseLaunchParams(`?scene=${'a'.repeat(64)}`).scene).toHaveLength(64);
  });

  it('refuses path characters, non-integer seeds, unknown modes and bad time limits, naming the value', () => {
    expect(() => parseLaunchParams('?scene=..%2Findex')).toThrow(/scene/);
    expect(() => parseLaunchParams('?scene=Demo')).toThrow(/scene/);
    expect(() => parseLaunchParams('?seed=abc')).toThrow(/seed.*abc/);
    expect(() => parseLaunchParams('?seed=-1')).toThrow(/seed/);
    expect(() => parseLaunchParams('?seed=1.5')).toThrow(/seed/);
    expect(() => parseLaunchParams('?seed=99999999999')).toThrow(/seed/);
    expect(() => parseLaunchParams('?mode=arcade')).toThrow(/mode.*arcade/);
    for (const bad of ['abc', '0', '-5', '1e3', '3601', '', ' 30']) {
      expect(() => parseLaunchParams(`?timeLimit=${encodeURIComponent(bad)}`), bad).toThrow(/timeLimit.*seconds/);
    }
  });
});
