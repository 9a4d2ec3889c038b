// The scale bar's length: the longest round length (1, 2 or 5 times a power of ten micrometres)
// that fits the bar's room at the current zoom, so the bar stays true at every zoom.

/** The largest of …0.5, 1, 2, 5, 10, 20, 50, 100… that is at most `max` (> 0). */
export function roundLength(max: number): number {
  if (!(max > 0) || !Number.isFinite(max)) return 0;
  const decade = 10 ** Math.floor(Math.log10(max));
  // Compared with a little slack so 10 is not read as 9.999… and demoted to 5.
  for (const step of [5, 2, 1]) if (step * decade <= max * (1 + 1e-9)) return step * decade;
  return decade;
}

export interface ScaleBar {
  /** The round length shown, µm. */
  micrometres: number;
  /** Its length on screen, CSS px. */
  pixels: number;
}

/** The bar for `zoom` CSS px per world unit and `micrometresPerUnit`, at most `maxPixels` long. */
export function scaleBar(zoom: number, micrometresPerUnit: number, maxPixels: number): ScaleBar {
  const micrometresPerPixel = micrometresPerUnit / zoom;
  const um = roundLength(maxPixels * micrometresPerPixel);
  return { micrometres: um, pixels: um / micrometresPerPixel };
}

/** "10 µm", "0.5 µm", "1 mm" for 1000 µm and more. */
export function formatLength(um: number): string {
  if (um >= 1000) return `${Number((um / 1000).toPrecision(3))} mm`;
  return `${Number(um.toPrecision(3))} µm`;
}
