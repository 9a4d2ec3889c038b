// Controls and rules, opened from the start screen, from pause and with H.
import { pointsFor, rigidCellArea, SCORING, KIND_RIGID_CELL } from '../app/game_rules';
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
      return h('tr', {}, h('th', { scope: 'row' }, `Paramecium, ${len} long (area ${Math.round(area)})`), h('td', {}, `${pointsFor(KIND_RIGID_CELL, area)} points`));
    });
    const scoring = h(
      'table',
      { class: 'keys scoring' },
      h('caption', {}, 'Scoring (game)'),
      h('tr', {}, h('th', { scope: 'row' }, 'Agar pellet (dark dot)'), h('td', {}, `${SCORING.agarPoints} points`)),
      ...examples,
      h('tr', {}, h('th', { scope: 'row' }, 'Any paramecium'), h('td', {}, `${SCORING.rigidPointsPerArea} points per unit of area, at least ${SCORING.rigidMinPoints}`)),
    );
    this.el = h(
      'section',
      { id: 'help', class: 'panel panel-help', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title', hidden: true },
      h('h2', { id: 'help-title', class: 'panel-title' }, 'How to play'),
      h(
        'ol',
        { class: 'rules' },
        h('li', {}, 'Hold the mouse button (or your finger) where you want to go: the cell crawls toward it.'),
        h('li', {}, 'Push the front of the cell into agar (dark dots) to ', h('b', {}, 'swallow'), ' it. A ', h('b', { class: 'green' }, 'green arrow'), ' marks a cell that is small enough to swallow now; only one fits inside at a time.'),
        h('li', {}, 'Hold ', kbd('Q'), ' (EAT on touch screens) to ', h('b', {}, 'digest'), ' what is inside. Only digesting scores, and it makes you grow, so bigger cells become swallowable. You move slowly while digesting.'),
        h('li', {}, 'In the game you have a time limit; the clock stops while paused.'),
      ),
      keys,
      scoring,
      h('div', { class: 'row' }, h('button', { class: 'btn btn-primary', id: 'help-close', 'data-autofocus': true, onclick: () => close() }, 'Back')),
    );
  }
}
