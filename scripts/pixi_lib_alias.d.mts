// Types of scripts/pixi_lib_alias.mjs for the vite configs.
export declare const pixiLibAlias: { find: RegExp; replacement: string };
