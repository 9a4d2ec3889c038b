// The lab's guided experiments (docs/lab.md): each is a scene and a short text a teacher can hand
// out as a link, ?mode=lab&experiment=<id>. The text is plain strings in the page (never baked into
// images), so it can be translated. Which scene each opens on is in experiment_scenes.ts.

import { type ExperimentId } from './experiment_scenes';

export interface Experiment {
  id: ExperimentId;
  title: string;
  /** What to do, one step a line. */
  steps: readonly string[];
  /** Other views of the same slide, e.g. the imaging modes. */
  links?: readonly { label: string; query: string }[];
  /** Said when part of the experiment is not in this version yet. */
  missing?: string;
}

export const EXPERIMENTS: readonly Experiment[] = [
  {
    id: 'phagocytosis',
    title: 'Watch phagocytosis, from contact to digestion',
    steps: [
      'Choose Steer and hold the pointer beside a bacterium: the neutrophil crawls toward it, as it would toward the chemicals bacteria release.',
      'Watch the membrane flow around the bacterium until it is inside (engulfed, in a food vacuole). Pause and use Inspect on it.',
      'Hold Q (or the EAT button) so the cell digests it: the bacterium shrinks and the cell grows. Inspect it again: "being digested".',
      'Question: which steps of phagocytosis did you see? Which parts of the cell moved first?',
    ],
  },
  {
    id: 'neutrophil-speed',
    title: 'Measure how fast a neutrophil crawls',
    steps: [
      'Choose Track and click the neutrophil (the large clear cell). Then choose Steer and hold the pointer far to one side.',
      'After a minute of the cells’ time, read its speed in µm/min under the toolbar, or download the track (CSV) and work it out from time and position.',
      'Compare with the literature: neutrophils crawl about 10–20 µm per minute. Is yours in that range? Why might real cells be slower or faster?',
      'Use Measure to check the scale: drag across a red blood cell (about 7–8 µm) and across the neutrophil (about 12–15 µm).',
    ],
  },
  {
    id: 'imaging-modes',
    title: 'Compare four imaging modes on the same cell',
    steps: [
      'Pause, and open the same slide in bright field, phase contrast, dark field and differential interference contrast (links below).',
      'In each, find the neutrophil’s edge, a red cell’s centre and a bacterium. Which mode shows each best?',
      'Question: why does a living, unstained cell show so little contrast in bright field?',
    ],
    links: [
      { label: 'Bright field', query: 'optics=brightfield' },
      { label: 'Phase contrast', query: 'optics=phase' },
      { label: 'Dark field', query: 'optics=darkfield' },
      { label: 'DIC', query: 'optics=dic' },
    ],
  },
  {
    id: 'pond-hunt',
    title: 'Sizes and speeds in a pond drop',
    steps: [
      'Measure an Amoeba proteus and a Paramecium: the amoeba is several hundred µm across, a paramecium 150–300 µm long.',
      'Track a paramecium for a few seconds: it swims about 1 mm (1,000 µm) a second. How many of its own lengths is that?',
      'Track the Amoeba proteus while you steer it (Real time ×1 helps: at ×0.25 it hardly moves): it creeps about 5 µm a second. How many times faster is the paramecium?',
      'Compare with the neutrophil of the blood film (about 15 µm a minute): how many times faster is the paramecium?',
    ],
  },
  {
    id: 'division',
    title: 'Follow a division',
    steps: [
      'Measure the amoeba across, then point where one daughter should go and press Space (or SPLIT): a furrow pinches it in the middle and it parts into two daughter cells.',
      'Pause and measure each daughter: how do their sizes compare with the mother’s? Is anything lost?',
      'After a while, steer the two daughters together: sister cells that touch fuse back into one.',
    ],
  },
];

export function findExperiment(id: string): Experiment | undefined {
  return EXPERIMENTS.find((e) => e.id === id);
}
