// Types of scripts/png_recompress.mjs.
export function recompressPng(png: Buffer): Buffer;
