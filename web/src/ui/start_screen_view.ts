// The start screen's markup and its state, shared by the three that show it: the build writes it
// into index.html (scripts/start_screen_html.ts) so the page paints it before any script has run,
// the page's first script (start_prefill.ts) fills in what is kept in localStorage, and the app
// (start_screen.ts) takes the same elements over, or builds them from the same markup in an embed.
// On the page every entry is a link (?mode=…), which works before the app does; in an embed a button.
import { CHALLENGES, formatSeconds, type SceneProgress } from '../app/challenge';
import type { Mode } from '../app/url_params';
import { m, type Markup } from './markup';

export interface StartScreenLook {
  /** Entries as links (the page) or buttons (an embed). */
  links: boolean;
  /** Seconds of a game round. */
  timeLimit: number;
  /** The controls in touch words. */
  touch: boolean;
}

/** The look of a first visit with the default launch parameters: what index.html holds. */
export const FIRST_LOOK: StartScreenLook = { links: true, timeLimit: 90, touch: false };

/** Whether the start screen uses touch words at first (a later touch switches them too). */
export function touchFirst(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(pointer: coarse)').matches;
}

/** One entry: a link to the page with `mode` (and `scene`), or a button. A locked link has no
 * href and says it is disabled; a locked button is disabled. */
function entry(
  look: StartScreenLook,
  attrs: { class: string; id: string; mode: Mode; scene?: string; locked?: boolean; autofocus?: boolean },
  ...children: Markup[]
): Markup {
  const { mode, scene, locked = false, autofocus = false, ...rest } = attrs;
  // The page's browser focuses the first entry as it loads (an embed's must not take the host's focus).
  const data = { ...rest, 'data-mode': mode, 'data-scene': scene, 'data-autofocus': autofocus, autofocus: autofocus && look.links };
  if (!look.links) return m('button', { ...data, disabled: locked }, ...children);
  const link = locked ? { role: 'link', 'aria-disabled': 'true' } : { href: `?${entryQuery('', mode, scene)}` };
  return m('a', { ...data, ...link }, ...children);
}

/** The query of an entry's link: the page's own parameters with its mode (and scene). */
export function entryQuery(search: string, mode: string, scene: string | undefined): string {
  const q = new URLSearchParams(search);
  q.set('mode', mode);
  if (scene) q.set('scene', scene);
  return q.toString();
}

export function gameText(seconds: number): string {
  const t = seconds < 120 || seconds % 60 !== 0 ? `${seconds}-second` : `${seconds / 60}-minute`;
  return `A ${t} round: swallow agar and smaller cells, digest them for points, grow big enough for the large ones.`;
}

const kbd = (key: string) => m('kbd', {}, key);
const b = (text: string) => m('b', {}, text);

/** The controls in the words of the device: key caps for a keyboard, the finger and the on-screen
 * buttons for a touch screen. */
export function briefItems(touch: boolean): Markup[] {
  const swallow = m('li', {}, 'Push into a dark dot (agar) or a smaller cell to ', b('swallow'), ' it.');
  if (touch) {
    return [
      m('li', {}, b('Touch and hold'), ': your cell crawls toward your finger.'),
      swallow,
      m('li', {}, 'Hold the ', b('EAT'), ' button to ', b('digest'), ' what is inside: only that scores, and it makes you grow.'),
      m('li', {}, b('Pinch'), ' to zoom · the ', b('pause'), ' button, top right, pauses'),
    ];
  }
  return [
    m('li', {}, b('Hold the mouse'), ' or the ', b('arrow keys'), ' (', kbd('WASD'), '): your cell crawls toward the pointer or that way.'),
    swallow,
    m('li', {}, 'Hold ', kbd('Q'), ' to ', b('digest'), ' what is inside: only that scores, and it makes you grow.'),
    m('li', {}, kbd('-'), ' ', kbd('+'), ' or wheel: zoom · ', kbd('Esc'), ' pause · ', kbd('H'), ' help'),
  ];
}

/** The note under a scene of the progression. */
export function levelNote(p: SceneProgress): string {
  if (!p.unlocked) {
    const after = CHALLENGES.find((c) => c.scene === p.scene)?.after;
    return `Locked: succeed once in ${CHALLENGES.find((c) => c.scene === after)?.title ?? ''} first`;
  }
  return p.record !== null ? `Best: ${formatSeconds(p.record)}` : 'No best time yet';
}

/** The progression of a first visit: only the first scene open, no best times. */
const firstProgress = (scene: string, after: string | null): SceneProgress => ({ scene, unlocked: after === null, record: null });

export function startScreenMarkup(look: StartScreenLook, hidden: boolean): Markup {
  const levels = CHALLENGES.filter((c) => c.goal !== 'score').map((c) =>
    entry(
      look,
      { class: 'mode mode-level', id: `start-${c.scene}`, mode: 'game', scene: c.scene, locked: c.after !== null },
      m('span', { class: 'mode-name' }, c.title),
      m('span', { class: 'mode-text' }, c.text),
      m('span', { class: 'mode-note' }, levelNote(firstProgress(c.scene, c.after))),
    ),
  );
  return m(
    'section',
    {
      id: 'start',
      class: hidden ? 'panel panel-start' : 'panel panel-start panel-at-load',
      role: 'dialog',
      'aria-modal': 'true',
      'aria-labelledby': 'start-title',
      hidden,
    },
    m('h1', { id: 'start-title', class: 'title' }, 'Phago'),
    m('p', { class: 'subtitle' }, 'A single cell under a light microscope, on real physics.'),
    m(
      'div',
      { class: 'modes' },
      entry(
        look,
        { class: 'mode mode-game', id: 'start-game', mode: 'game', autofocus: true },
        m('span', { class: 'mode-name' }, 'Game'),
        m('span', { class: 'mode-text' }, gameText(look.timeLimit)),
      ),
      entry(
        look,
        { class: 'mode mode-sim', id: 'start-simulation', mode: 'simulation' },
        m('span', { class: 'mode-name' }, 'Simulation'),
        m('span', { class: 'mode-text' }, 'The sandbox: no rules, no timer, no hints. Crawl, engulf and watch the cells move.'),
      ),
      entry(
        look,
        { class: 'mode mode-lab', id: 'start-lab', mode: 'lab' },
        m('span', { class: 'mode-name' }, 'Lab'),
        m('span', { class: 'mode-text' }, 'For the classroom: slides to scale, real speeds, tools to inspect, measure and track, and guided experiments.'),
      ),
    ),
    m('div', { class: 'modes modes-levels' }, ...levels),
    m('ul', { class: 'brief', id: 'start-brief', 'aria-label': 'Controls' }, ...briefItems(look.touch)),
    m(
      'div',
      { class: 'row' },
      m('button', { class: 'btn', id: 'start-settings' }, 'Settings'),
      m('button', { class: 'btn', id: 'start-help' }, 'Controls and rules'),
    ),
  );
}

/** The instance's box as the UI (ui.ts) takes it over: the view, the UI's root and its modal layer
 * holding the start screen, open (the page's first paint) or not (an embed). */
export function boxMarkup(look: StartScreenLook, open: boolean): Markup {
  return m(
    'div',
    { class: 'phago-box', tabindex: '0' },
    m('div', { class: 'phago-view' }),
    m('div', { class: open ? 'phago-ui modal-open' : 'phago-ui', id: 'ui' }, m('div', { class: 'overlay', hidden: !open }, startScreenMarkup(look, !open))),
  );
}

/** Shows each entry open or locked, each scene's note, and points the links at the page's
 * parameters (`search`; null: no links, an embed's buttons). */
export function showEntries(root: ParentNode, progress: readonly SceneProgress[], search: string | null): void {
  for (const el of root.querySelectorAll<HTMLElement>('[data-mode]')) {
    const scene = el.dataset.scene;
    const p = scene === undefined ? undefined : progress.find((x) => x.scene === scene);
    if (p) {
      setLocked(el, !p.unlocked);
      const note = el.querySelector('.mode-note');
      if (note) note.textContent = levelNote(p);
    }
    if (search !== null && el instanceof HTMLAnchorElement && el.getAttribute('aria-disabled') !== 'true') {
      el.setAttribute('href', `?${entryQuery(search, el.dataset.mode ?? '', scene)}`);
    }
  }
}

function setLocked(el: HTMLElement, locked: boolean): void {
  if (el instanceof HTMLButtonElement) {
    el.disabled = locked;
  } else if (locked) {
    el.removeAttribute('href');
    el.setAttribute('role', 'link');
    el.setAttribute('aria-disabled', 'true');
  } else {
    el.removeAttribute('role');
    el.removeAttribute('aria-disabled');
  }
}
