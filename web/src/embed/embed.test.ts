import { describe, expect, it } from 'vitest';
import { commandFault } from './command_fault';
import { embedConfig, normaliseOrigin, parseCommand } from './iframe_protocol';
import { EmbedOptionError, mergeOptions, mutedOption, opticsOption, validateOptions } from './options';

describe('embed options', () => {
  it('accepts the documented options, as numbers or strings', () => {
    expect(validateOptions({ mode: 'game', scene: 'demo', quality: 'auto', seed: 42, timeLimit: '30' })).toEqual({
      mode: 'game',
      scene: 'demo',
      quality: 'auto',
      seed: 42,
      timeLimit: 30,
      optics: null,
      experiment: null,
    });
    expect(validateOptions({ optics: 'darkfield' })).toMatchObject({ optics: 'darkfield' });
    expect(validateOptions(undefined)).toMatchObject({ mode: null, seed: 1, timeLimit: 90 });
  });
  it.each([
    [{ mode: 'arcade' }, 'mode="arcade"'],
    [{ seed: 'x' }, 'seed="x"'],
    [{ seed: -1 }, 'seed="-1"'],
    [{ timeLimit: 0 }, 'timeLimit="0"'],
    [{ scene: '../etc' }, 'scene='],
    [{ quality: 'a b' }, 'quality='],
    [{ colour: 'red' }, 'unknown Phago option "colour"'],
    [{ seed: { x: 1 } }, 'seed='],
    [{ optics: 'sepia' }, 'optics="sepia": the imaging mode is one of brightfield, phase, darkfield, dic'],
  ])('rejects %j naming the option', (o, text) => {
    expect(() => validateOptions(o)).toThrow(EmbedOptionError);
    expect(() => validateOptions(o)).toThrow(text);
  });
  it('takes muted as a boolean or an attribute string, and rejects anything else', () => {
    expect(mutedOption({ muted: true })).toBe(true);
    expect(mutedOption({ muted: '' })).toBe(true);
    expect(mutedOption({ muted: 'false' })).toBe(false);
    expect(mutedOption({})).toBeNull();
    expect(() => validateOptions({ muted: 'loud' })).toThrow('muted="loud"');
    expect(validateOptions({ muted: true, seed: 3 })).toMatchObject({ seed: 3 });
  });
  it("takes the lab's experiment, which implies the lab, and names the experiments when it refuses one", () => {
    expect(validateOptions({ experiment: 'division', seed: 4 })).toMatchObject({ mode: 'lab', experiment: 'division', seed: 4 });
    expect(() => validateOptions({ experiment: 'alchemy' })).toThrow(/experiment="alchemy": the experiments are "phagocytosis"/);
  });
  it("restart(options) keeps the lab's experiment unless another mode is named", () => {
    const lab = { mode: 'lab' as const, experiment: 'division', seed: 3 };
    expect(validateOptions(mergeOptions(lab, { seed: 8 }))).toMatchObject({ mode: 'lab', experiment: 'division', seed: 8 });
    expect(validateOptions(mergeOptions(lab, { mode: 'game' }))).toMatchObject({ mode: 'game', experiment: null, seed: 3 });
    expect(validateOptions(mergeOptions(lab, { experiment: 'pond-hunt' }))).toMatchObject({ mode: 'lab', experiment: 'pond-hunt' });
    expect(parseCommand({ phago: 1, command: 'restart', options: { experiment: 'division' } })).toMatchObject({ options: { experiment: 'division' } });
  });
  it('takes an imaging mode for setOptics() and names the modes when it refuses one', () => {
    expect(opticsOption('phase')).toBe('phase');
    for (const bad of ['sepia', '', 3, null]) expect(() => opticsOption(bad)).toThrow(/brightfield, phase, darkfield, dic/);
  });
});

describe('iframe protocol', () => {
  it('reads the allow-list, dropping anything that is not an http(s) origin', () => {
    expect(embedConfig('?embed=1&allow=https://a.example,http://localhost:8080/,*,https://b.example/path,javascript:alert(1)')).toEqual({
      allow: ['https://a.example', 'http://localhost:8080'],
    });
    expect(embedConfig('?allow=https://a.example')).toBeNull();
    expect(normaliseOrigin('https://A.example')).toBe('https://a.example');
  });
  it('passes only well-formed version-1 commands', () => {
    expect(parseCommand({ phago: 1, id: 7, command: 'pause' })).toEqual({ phago: 1, id: 7, command: 'pause' });
    expect(parseCommand({ phago: 1, command: 'restart', options: { seed: 3, mode: 'game' } })).toEqual({
      phago: 1,
      id: null,
      command: 'restart',
      options: { seed: 3, mode: 'game' },
    });
    expect(parseCommand({ phago: 1, command: 'mute' })).toEqual({ phago: 1, id: null, command: 'mute', muted: true });
    expect(parseCommand({ phago: 1, command: 'mute', muted: false })).toEqual({ phago: 1, id: null, command: 'mute', muted: false });
    expect(parseCommand({ phago: 1, id: 'o', command: 'optics', optics: 'dic' })).toEqual({ phago: 1, id: 'o', command: 'optics', optics: 'dic' });
    // A name the frame does not know is passed on: the frame answers it with an error naming it.
    expect(parseCommand({ phago: 1, command: 'optics', optics: 'sepia' })).toMatchObject({ command: 'optics', optics: 'sepia' });
    expect(parseCommand({ phago: 1, command: 'restart', options: { optics: 'phase' } })).toMatchObject({ options: { optics: 'phase' } });
    for (const bad of [
      { phago: 1, command: 'mute', muted: 'no' },
      { phago: 1, command: 'pause', muted: true },
      { phago: 1, command: 'optics' },
      { phago: 1, command: 'optics', optics: 3 },
      { phago: 1, command: 'pause', optics: 'dic' },
      { phago: 1, command: 'restart', options: { muted: true } },
      'pause',
      null,
      [],
      { phago: 2, command: 'pause' },
      { phago: '1', command: 'pause' },
      { phago: 1, command: 'eval' },
      { phago: 1, command: 'pause', options: {} },
      { phago: 1, command: 'restart', options: { assetsUrl: 'https://evil' } },
      { phago: 1, command: 'restart', options: { seed: { toString: 'x' } } },
      { phago: 1, command: 'snapshot', id: {} },
    ])
      expect(parseCommand(bad)).toBeNull();
  });
  it('names the fault of a version-1 command it refuses, so the frame can answer it', () => {
    expect(commandFault({ phago: 1, id: 5, command: 'restart', options: { timelimit: 30 } })).toEqual({
      id: 5,
      command: 'restart',
      error: 'unknown Phago option "timelimit" (did you mean "timeLimit"?): the options are mode, scene, quality, seed, timeLimit, optics, experiment',
    });
    const said = (data: unknown) => commandFault(data)?.error;
    expect(said({ phago: 1, command: 'restart', options: { colour: 'red' } })).toMatch(/^unknown Phago option "colour": the options are mode, /);
    expect(said({ phago: 1, command: 'restart', options: { seed: true } })).toBe('invalid Phago option seed: expected a string or a number');
    expect(said({ phago: 1, command: 'restart', options: 'seed=2' })).toMatch(/must be an object/);
    expect(said({ phago: 1, command: 'restart', options: { muted: true } })).toMatch(/send \{ command: "mute"/);
    expect(said({ phago: 1, command: 'restart', options: { assetsUrl: 'https://evil' } })).toMatch(/not accepted from outside/);
    expect(said({ phago: 1, command: 'pause', options: {} })).toBe('"pause" takes no options (only "restart" does)');
    expect(said({ phago: 1, command: 'mute', muted: 'no' })).toBe('"muted" must be true or false');
    expect(said({ phago: 1, command: 'pause', muted: true })).toBe('"muted" goes with the "mute" command, not "pause"');
    expect(said({ phago: 1, command: 'optics' })).toMatch(/needs optics: "brightfield", "phase", "darkfield" or "dic"/);
    expect(said({ phago: 1, command: 'pause', optics: 'dic' })).toBe('"optics" goes with the "optics" command, not "pause"');
    // Not a version-1 command with a usable id: nothing to answer (another protocol's message, or no id to echo).
    for (const other of ['pause', null, { phago: 2, command: 'pause' }, { phago: 1, command: 'eval' }, { phago: 1, command: 'snapshot', id: {} }])
      expect(commandFault(other)).toBeNull();
    // A command it takes has no fault.
    expect(commandFault({ phago: 1, command: 'restart', options: { seed: 3 } })).toBeNull();
  });
});
