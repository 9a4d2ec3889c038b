import { describe, expect, it } from 'vitest';
import { embedConfig, normaliseOrigin, parseCommand } from './iframe_protocol';
import { EmbedOptionError, validateOptions } from './options';

describe('embed options', () => {
  it('accepts the documented options, as numbers or strings', () => {
    expect(validateOptions({ mode: 'game', scene: 'demo', quality: 'auto', seed: 42, timeLimit: '30' })).toEqual({
      mode: 'game', scene: 'demo', quality: 'auto', seed: 42, timeLimit: 30,
    });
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
  ])('rejects %j naming the option', (o, text) => {
    expect(() => validateOptions(o)).toThrow(EmbedOptionError);
    expect(() => validateOptions(o)).toThrow(text);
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
      phago: 1, id: null, command: 'restart', options: { seed: 3, mode: 'game' },
    });
    for (const bad of [
      'pause', null, [], { phago: 2, command: 'pause' }, { phago: '1', command: 'pause' }, { phago: 1, command: 'eval' },
      { phago: 1, command: 'pause', options: {} }, { phago: 1, command: 'restart', options: { assetsUrl: 'https://evil' } },
      { phago: 1, command: 'restart', options: { seed: { toString: 'x' } } }, { phago: 1, command: 'snapshot', id: {} },
    ]) expect(parseCommand(bad)).toBeNull();
  });
});
