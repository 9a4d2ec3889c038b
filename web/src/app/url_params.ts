// ?scene=<name>&seed=<n>: which scene file to load and the seed for all randomness.

export interface LaunchParams {
  scene: string;
  seed: number;
}

export const DEFAULT_SCENE = 'demo';
export const DEFAULT_SEED = 1;

export class ParamError extends Error {
  override name = 'ParamError';
}

export function parseLaunchParams(search: string): LaunchParams {
  const q = new URLSearchParams(search);
  const scene = q.get('scene') ?? DEFAULT_SCENE;
  // A plain name only: it becomes part of a URL path, so no dots, slashes or escapes.
  if (!/^[a-z0-9-]+$/.test(scene)) {
    throw new ParamError(`invalid ?scene=${JSON.stringify(scene)}: a scene name uses only a-z, 0-9 and "-"`);
  }
  const seedText = q.get('seed');
  let seed = DEFAULT_SEED;
  if (seedText !== null) {
    if (!/^\d+$/.test(seedText) || Number(seedText) > 0xffffffff) {
      throw new ParamError(`invalid ?seed=${JSON.stringify(seedText)}: the seed is an integer from 0 to 4294967295`);
    }
    seed = Number(seedText);
  }
  return { scene, seed };
}
