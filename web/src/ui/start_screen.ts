// The start screen: choose Game or Simulation (thesis B.1) or the Lab (docs/lab.md), with the
// controls explained, and the scenes of the progression (issue 17: Chase, Survival), each open after
// a first success in the one before it, with its best time. Its markup is start_screen_view.ts's:
// on the page the element came with index.html (links that work before any script) and is taken
// over here, in an embed it is built from the same markup (buttons).
import type { Mode } from '../app/url_params';
import type { Panel } from './dialogs';
import { toDom } from './markup';
import type { SceneProgress } from '../app/challenge';
import { briefItems, gameText, showEntries } from './start_screen_view';

export interface StartScreenActions {
  choose(mode: Mode): void;
  /** Plays `scene` as a game round (Chase, Survival). */
  play(scene: string): void;
  settings(): void;
  help(): void;
}

export class StartScreen implements Panel {
  readonly sub = false;
  private readonly gameText: HTMLElement;
  private readonly brief: HTMLElement;
  /** Whether the entries are links to the page (?mode=…), kept pointing at its current URL. */
  private readonly links: boolean;
  private progress: readonly SceneProgress[] = [];

  /** `el`: the start screen's section (start_screen_view.ts's markup). */
  constructor(
    readonly el: HTMLElement,
    actions: StartScreenActions,
  ) {
    this.links = el.querySelector('a[data-mode]') !== null;
    this.gameText = el.querySelector<HTMLElement>('#start-game .mode-text')!;
    this.brief = el.querySelector<HTMLElement>('.brief')!;
    for (const entry of el.querySelectorAll<HTMLElement>('[data-mode]')) {
      const mode = entry.dataset.mode as Mode,
        scene = entry.dataset.scene;
      entry.addEventListener('click', (e) => {
        if (entry.getAttribute('aria-disabled') === 'true') return;
        // A link opened elsewhere (a new tab or window) is the browser's.
        if (this.links && (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey)) return;
        e.preventDefault();
        if (scene) actions.play(scene);
        else actions.choose(mode);
      });
    }
    el.querySelector('#start-settings')!.addEventListener('click', () => actions.settings());
    el.querySelector('#start-help')!.addEventListener('click', () => actions.help());
  }

  /** Which scenes are open and their best times. */
  setProgress(progress: readonly SceneProgress[]): void {
    this.progress = progress;
    showEntries(this.el, progress, this.links ? location.search : null);
  }

  /** The links follow the page's URL (a new dish writes its seed there). */
  onShow(): void {
    if (this.links) showEntries(this.el, this.progress, location.search);
  }

  /** The controls in the words of the device: key caps for a keyboard, the finger and the on-screen
   * buttons for a touch screen. */
  setTouch(touch: boolean): void {
    this.brief.replaceChildren(...briefItems(touch).map(toDom));
  }

  setTimeLimit(seconds: number): void {
    this.gameText.textContent = gameText(seconds);
  }
}
