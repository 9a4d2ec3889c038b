// Types of scripts/pixi_lib_alias.mjs for the vite configs.
import type { Plugin } from 'vite';

export declare const pixiLibAlias: { find: RegExp; replacement: string };
export declare function pixiSkippedImports(): Plugin;
