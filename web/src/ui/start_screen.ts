// The start screen: choose Game or Simulation (thesis B.1) or the Lab (docs/lab.md), with the
// controls explained, and the scenes of the progression (issue 17: Chase, Survival), each open after
// a first success in the one before it, with its best time.
import { CHALLENGES, formatSeconds } from '../app/challenge';
import type { Mode } from '../app/url_params';
import type { Panel } from './dialogs';
import { h, kbd, setChildren } from './dom';

export interface StartScreenActions {
  choose(mode: Mode): void;
  /** Plays `scene` as a game round (Chase, Survival). */
  play(scene: string): void;
  settings(): void;
  help(): void;
}

/** What the start screen shows of one scene of the progression. */
export interface SceneProgress {
  scene: string;
  unlocked: boolean;
  /** Best time, seconds, or null. */
  record: number | null;
}

export class StartScreen implements Panel {
  readonly el: HTMLElement;
  readonly sub = false;
  private readonly gameText: HTMLElement;
  private readonly brief: HTMLElement;
  private readonly levels = new Map<string, { button: HTMLButtonElement; note: HTMLElement }>();

  constructor(actions: StartScreenActions) {
    this.gameText = h('span', { class: 'mode-text' });
    const game = h(
      'button',
      { class: 'mode mode-game', id: 'start-game', 'data-autofocus': true, onclick: () => actions.choose('game') },
      h('span', { class: 'mode-name' }, 'Game'),
      this.gameText,
    );
    const sim = h(
      'button',
      { class: 'mode mode-sim', id: 'start-simulation', onclick: () => actions.choose('simulation') },
      h('span', { class: 'mode-name' }, 'Simulation'),
      h('span', { class: 'mode-text' }, 'The sandbox: no rules, no timer, no hints. Crawl, engulf and watch the cells move.'),
    );
    const lab = h(
      'button',
      { class: 'mode mode-lab', id: 'start-lab', onclick: () => actions.choose('lab') },
      h('span', { class: 'mode-name' }, 'Lab'),
      h('span', { class: 'mode-text' }, 'For the classroom: slides to scale, real speeds, tools to inspect, measure and track, and guided experiments.'),
    );
    this.el = h(
      'section',
      { id: 'start', class: 'panel panel-start', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'start-title', hidden: true },
      h('h1', { id: 'start-title', class: 'title' }, 'Phago'),
      h('p', { class: 'subtitle' }, 'A single cell under a light microscope, on real physics.'),
      h('div', { class: 'modes' }, game, sim, lab),
      h('div', { class: 'modes modes-levels' }, ...this.levelButtons(actions)),
      (this.brief = h('ul', { class: 'brief', id: 'start-brief', 'aria-label': 'Controls' })),
      h(
        'div',
        { class: 'row' },
        h('button', { class: 'btn', id: 'start-settings', onclick: () => actions.settings() }, 'Settings'),
        h('button', { class: 'btn', id: 'start-help', onclick: () => actions.help() }, 'Controls and rules'),
      ),
    );
    this.setTimeLimit(90);
    this.setTouch(false);
  }

  private levelButtons(actions: StartScreenActions): HTMLElement[] {
    return CHALLENGES.filter((c) => c.goal !== 'score').map((c) => {
      const note = h('span', { class: 'mode-note' });
      const button = h(
        'button',
        { class: 'mode mode-level', id: `start-${c.scene}`, onclick: () => actions.play(c.scene) },
        h('span', { class: 'mode-name' }, c.title),
        h('span', { class: 'mode-text' }, c.text),
        note,
      );
      this.levels.set(c.scene, { button, note });
      return button;
    });
  }

  /** Which scenes are open and their best times. */
  setProgress(progress: readonly SceneProgress[]): void {
    for (const p of progress) {
      const level = this.levels.get(p.scene);
      if (!level) continue;
      const c = CHALLENGES.find((x) => x.scene === p.scene)!;
      level.button.disabled = !p.unlocked;
      const before = CHALLENGES.find((x) => x.scene === c.after)?.title ?? '';
      level.note.textContent = !p.unlocked
        ? `Locked: succeed once in ${before} first`
        : p.record !== null
          ? `Best: ${formatSeconds(p.record)}`
          : 'No best time yet';
    }
  }

  /** The controls in the words of the device: key caps for a keyboard, the finger and the on-screen
   * buttons for a touch screen. */
  setTouch(touch: boolean): void {
    const swallow = h('li', {}, 'Push into a dark dot (agar) or a smaller cell to ', h('b', {}, 'swallow'), ' it.');
    if (touch) {
      setChildren(
        this.brief,
        h('li', {}, h('b', {}, 'Touch and hold'), ': your cell crawls toward your finger.'),
        swallow,
        h('li', {}, 'Hold the ', h('b', {}, 'EAT'), ' button to ', h('b', {}, 'digest'), ' what is inside: only that scores, and it makes you grow.'),
        h('li', {}, h('b', {}, 'Pinch'), ' to zoom · the ', h('b', {}, 'pause'), ' button, top right, pauses'),
      );
      return;
    }
    setChildren(
      this.brief,
      h('li', {}, h('b', {}, 'Hold the mouse'), ' or the ', h('b', {}, 'arrow keys'), ' (', kbd('WASD'), '): your cell crawls toward the pointer or that way.'),
      swallow,
      h('li', {}, 'Hold ', kbd('Q'), ' to ', h('b', {}, 'digest'), ' what is inside: only that scores, and it makes you grow.'),
      h('li', {}, kbd('-'), ' ', kbd('+'), ' or wheel: zoom · ', kbd('Esc'), ' pause · ', kbd('H'), ' help'),
    );
  }

  setTimeLimit(seconds: number): void {
    const t = seconds < 120 || seconds % 60 !== 0 ? `${seconds}-second` : `${seconds / 60}-minute`;
    this.gameText.textContent = `A ${t} round: swallow agar and smaller cells, digest them for points, grow big enough for the large ones.`;
  }
}
