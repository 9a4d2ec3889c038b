// Each guided experiment's id and the slide (scene) it opens on. The page's first script checks
// ?experiment= against this list, so the experiments' texts (experiments.ts) stay out of it.

export const EXPERIMENT_SCENES = {
  phagocytosis: 'blood-film',
  'neutrophil-speed': 'blood-film',
  'imaging-modes': 'blood-film',
  'pond-hunt': 'pond-drop',
  division: 'pond-drop',
} as const;

export type ExperimentId = keyof typeof EXPERIMENT_SCENES;

export function isExperimentId(id: string): id is ExperimentId {
  return Object.hasOwn(EXPERIMENT_SCENES, id);
}
