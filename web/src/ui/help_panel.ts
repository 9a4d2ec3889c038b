// Controls and rules, opened from the start screen, from pause and with H.
import { formatArea, pointsFor, rigidCellArea, SCORING, KIND_RIGID_CELL } from '../app/game_rules';
import { KEY_HELP } from '../input/key_map';
import type { Panel } from './dialogs';
import { h, kbd } from './dom';

export class HelpPanel implements Panel {
  readonly el: HTMLElement;
  readonly sub = true;

  constructor(close: () => void) {
    const keys = h(
      'table',
      { class: 'keys' },
      h('caption', {}, 'Controls'),
      ...KEY_HELP.map((k) =>
        h('tr', {}, h('th', { scope: 'row' }, ...k.keys.flatMap((key, i) => [i > 0 ? ' / ' : null, key.length <= 5 ? kbd(key) : key])), h('td', {}, k.action)),
      ),
    );
    const examples = [8, 12, 16].map((len) => {
      const area = rigidCellArea(len);
      return h(
        'tr',
        {},
        h('th', { scope: 'row' }, `Paramecium ${len} units long (area ${formatArea(area)})`),
        h('td', {}, `${pointsFor(KIND_RIGID_CELL, area)} points`),
      );
    });
    const scoring = h(
      'table',
      { class: 'keys scoring' },
      h('caption', {}, 'Scoring (game)'),
      h('tr', {}, h('th', { scope: 'row' }, 'Agar pellet (dark dot)'), h('td', {}, `${SCORING.agarPoints} points`)),
      ...examples,
      h(
        'tr',
        {},
        h('th', { scope: 'row' }, 'Any paramecium'),
        h('td', {}, `${SCORING.rigidBasePoints} points + ${SCORING.rigidPointsPerArea} per unit² of area, rounded, at least ${SCORING.rigidMinPoints}`),
      ),
    );
    this.el = h(
      'section',
      { id: 'help', class: 'panel panel-help', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title', hidden: true },
      h('h2', { id: 'help-title', class: 'panel-title' }, 'How to play'),
      // The content scrolls under a title and a Back button that stay in view (and so does the
      // focus ring on Back); focusable, so the keyboard can scroll it too.
      h(
        'div',
        { class: 'panel-scroll', id: 'help-content', tabindex: 0, role: 'region', 'aria-label': 'Rules, controls and scoring' },
        h(
          'ol',
          { class: 'rules' },
          h(
            'li',
            {},
            'Hold the mouse button (or your finger) where you want to go: the cell crawls toward it. Or steer with the arrow keys or ',
            kbd('WASD'),
            '.',
          ),
          h(
            'li',
            {},
            'Push the front of the cell into agar (dark dots) to ',
            h('b', {}, 'swallow'),
            ' it. A ',
            h('b', { class: 'green' }, 'green arrow'),
            ' marks a cell that is small enough to swallow now; only one fits inside at a time.',
          ),
          h(
            'li',
            {},
            'Hold ',
            kbd('Q'),
            ' (EAT on touch screens) to ',
            h('b', {}, 'digest'),
            ' what is inside. Only digesting scores, and it makes you grow, so bigger cells become swallowable. You move slowly while digesting.',
          ),
          h('li', {}, 'In the game you have a time limit; the clock stops while paused.'),
        ),
        keys,
        scoring,
      ),
      h(
        'div',
        { class: 'row panel-foot' },
        h('button', { class: 'btn btn-primary', id: 'help-close', 'data-autofocus': true, onclick: () => close() }, 'Back'),
      ),
    );
  }
}
