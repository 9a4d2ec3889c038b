// node scripts/micrograph_figure.mjs [out.jpg]: docs/optics-micrographs.jpg (docs/optics.md), our
// four imaging modes of the same cell, each beside a freely licensed real micrograph of the same
// kind (docs/micrographs/README.md). The built site (dist/) in headless Chromium: the
// blood film of the lab, seed 1, the page's panels hidden, each mode shot after 60 frames; then the
// figure is laid out as a page in the same browser and shot. Every caption is text of this script.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { withPreviewBrowser } from './bench/page.mjs';
import { shootCanvas } from './canvas_shot.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const out = process.argv[2] ?? join(root, 'docs/optics-micrographs.jpg');
const SHOT = { width: 400, height: 300 };

/** Per mode: the real micrograph (docs/micrographs/) and what the reference says. */
const ROWS = [
  {
    mode: 'brightfield',
    title: 'Bright field',
    real: {
      file: 'blood-film-brightfield-bccd-00012.jpg',
      caption: 'A neutrophil among red cells, bright field, Wright-stained blood film (BCCD data set, MIT licence).',
    },
    ours: 'Unstained: the same cells pale on a bright field, the nucleus lobes and granules faint.',
  },
  {
    mode: 'phase',
    title: 'Phase contrast',
    real: {
      file: 's-aureus-phase-ehooke.jpg',
      caption: 'Staphylococcus aureus cocci (about 1 µm) in phase contrast: dark cells, a bright halo round each (napari-eHooke sample image, BSD-3 licence).',
    },
    ours: 'A mid-grey field; cells and inclusions darker, a bright halo around every edge; large flat areas fade back toward the background (shade-off).',
  },
  {
    mode: 'darkfield',
    title: 'Dark field',
    real: {
      file: 'cells-darkfield-nci-2304.jpg',
      caption: 'Cultured human connective-tissue cells in dark field, ×500 (NCI Visuals Online 2304, C. Fox, public domain).',
    },
    ours: 'A black field; edges, granules and bacteria bright; large flat interiors nearly dark.',
  },
  {
    mode: 'dic',
    title: 'DIC',
    real: {
      file: 'red-cells-dic-bbbc009-6hr-001.jpg',
      caption:
        'Human red blood cells (about 8 µm) in DIC: a grey field, each rim bright on one side and dark on the other (Cell Image Library 27221 / BBBC009, public domain).',
    },
    ours: 'A grey field and a relief look, as if lit obliquely from one side: one edge bright, the opposite dark; no halo.',
  },
];

const shots = await withPreviewBrowser({ portBase: 4590 }, async (browser, base) => {
  const got = {};
  for (const { mode } of ROWS) {
    const page = await browser.newPage({ viewport: SHOT });
    await page.goto(`${base}?mode=lab&scene=blood-film&seed=1&optics=${mode}`);
    const { snapshot, png } = await shootCanvas(page, { afterFrame: 60 });
    if (snapshot.optics !== mode) throw new Error(`asked for ${mode}, the page shows ${snapshot.optics}`);
    got[mode] = png.toString('base64');
    await page.close();
  }

  const dataUrl = (file) => `data:image/jpeg;base64,${readFileSync(join(root, 'docs/micrographs', file)).toString('base64')}`;
  const cell = (img, caption) => `<figure><img src="${img}"><figcaption>${caption}</figcaption></figure>`;
  const rows = ROWS.map(
    (r) =>
      `<h2>${r.title}</h2>${cell(`data:image/png;base64,${got[r.mode]}`, `Phago, the blood film (?optics=${r.mode}). ${r.ours}`)}` +
      cell(dataUrl(r.real.file), r.real.caption),
  ).join('');
  const page = await browser.newPage({ viewport: { width: 1000, height: 400 } });
  await page.setContent(`<style>
    body { margin: 12px; font: 14px/1.35 sans-serif; color: #222; background: #fff;
           display: grid; grid-template-columns: 120px ${SHOT.width}px ${SHOT.width}px; gap: 8px 16px; width: max-content }
    h2 { font-size: 16px; margin: 4px 0 }
    figure { margin: 0; width: ${SHOT.width}px }
    img { width: ${SHOT.width}px; height: ${SHOT.height}px; object-fit: cover; display: block }
    figcaption { margin-top: 4px }
  </style>${rows}`);
  await page.screenshot({ path: out, fullPage: true, type: 'jpeg', quality: 85 });
  await page.close();
  return got;
});
console.log(`${out}: ${Object.keys(shots).join(', ')}`);
