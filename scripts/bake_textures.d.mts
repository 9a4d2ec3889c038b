// Types of scripts/bake_textures.mjs for the vite configs.
import type { Plugin } from 'vite';

export const BAKED_SEED: number;
export function bakeTextures(dist: string): Promise<{ file: string; width: number; height: number; bytes: number }[]>;
export function bakedTextures(): Plugin;
