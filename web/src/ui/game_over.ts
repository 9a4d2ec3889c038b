// The end of a round: final score, best score, what was eaten, play again without reloading.
import { formatSeconds, type Outcome } from '../app/challenge';
import { formatArea, type RoundSummary } from '../app/game_rules';
import type { RoundResult } from '../app/round';
import type { Panel } from './dialogs';
import { h, setChildren, setText } from './dom';

export interface GameOverActions {
  again(): void;
  newDish(): void;
  menu(): void;
}

/** The results panel's title: how the round ended. */
export const OUTCOME_TITLE: Record<Outcome, string> = { time: "Time's up!", engulfed: 'Engulfed!', cleared: 'All caught!' };

export class GameOverPanel implements Panel {
  readonly el: HTMLElement;
  readonly sub = false;
  private readonly score: HTMLElement;
  private readonly best: HTMLElement;
  private readonly eaten: HTMLElement;
  private readonly dish: HTMLElement;
  private readonly title: HTMLElement;
  private readonly time: HTMLElement;
  private readonly label: HTMLElement;

  constructor(actions: GameOverActions) {
    this.score = h('div', { class: 'final-score', id: 'final-score' });
    this.best = h('p', { class: 'best', id: 'final-best' });
    this.eaten = h('ul', { class: 'eaten', id: 'final-eaten', 'aria-label': 'What you ate' });
    this.dish = h('p', { class: 'panel-note' });
    this.title = h('h2', { id: 'over-title', class: 'panel-title' }, "Time's up!");
    this.time = h('p', { class: 'best', id: 'final-time', hidden: true });
    this.el = h(
      'section',
      { id: 'game-over', class: 'panel panel-over', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'over-title', hidden: true },
      this.title,
      this.time,
      (this.label = h('p', { class: 'final-label', id: 'final-label' }, 'Final score')),
      this.score,
      this.best,
      this.eaten,
      h(
        'div',
        { class: 'stack' },
        h('button', { class: 'btn btn-primary', id: 'over-again', 'data-autofocus': true, onclick: () => actions.again() }, 'Play again'),
        h('button', { class: 'btn', id: 'over-new-dish', onclick: () => actions.newDish() }, 'New dish'),
        h('button', { class: 'btn', id: 'over-menu', onclick: () => actions.menu() }, 'Main menu'),
      ),
      this.dish,
    );
  }

  show(summary: RoundSummary & Partial<RoundResult>, best: number, newBest: boolean, seed: number, consumeKey = 'Q'): void {
    setText(this.title, OUTCOME_TITLE[summary.outcome ?? 'time']);
    const timed = summary.goal === 'clear' || summary.goal === 'survive';
    this.time.hidden = !timed;
    if (timed) {
      const t = formatSeconds(summary.seconds ?? 0);
      const line = summary.goal === 'clear' ? (summary.outcome === 'cleared' ? `All caught in ${t}` : 'Not all caught') : `Survived ${t}`;
      const record = summary.newRecord ? ' · new best time!' : summary.record ? ` · best ${formatSeconds(summary.record)}` : '';
      setText(this.time, line + record);
    }
    // A clear round (Chase) is won on time: its result is the prey caught (and the time line above), not a score.
    const prey = summary.prey ?? null;
    setText(this.label, prey ? 'Caught' : 'Final score');
    setText(this.score, prey ? `${prey.caught} of ${prey.total}` : String(summary.score));
    this.best.hidden = prey !== null;
    this.best.classList.toggle('new-best', newBest);
    setText(this.best, newBest && summary.score > 0 ? `New best score!` : `Best: ${best}`);
    const a = summary.agar,
      r = summary.rigidCells;
    const items: HTMLElement[] = [];
    if (a.count > 0) items.push(h('li', {}, h('span', {}, `${a.count} agar pellet${a.count === 1 ? '' : 's'}`), h('span', { class: 'pts' }, `+${a.points}`)));
    if (r.count > 0) {
      const areas = r.areas.map((x) => formatArea(x)).join(', ');
      items.push(h('li', {}, h('span', {}, `${r.count} paramecium${r.count === 1 ? '' : 's'} (area ${areas})`), h('span', { class: 'pts' }, `+${r.points}`)));
    }
    if (items.length === 0 && !prey)
      items.push(h('li', { class: 'none' }, `Nothing digested this time. Swallow agar (the dark dots), then hold ${consumeKey} to digest it.`));
    const left = summary.leftInside,
      undigested = [
        left.agar > 0 ? `${left.agar} agar pellet${left.agar === 1 ? '' : 's'}` : '',
        left.rigidCells > 0 ? `${left.rigidCells} paramecium${left.rigidCells === 1 ? '' : 's'}` : '',
      ]
        .filter(Boolean)
        .join(' and ');
    if (undigested)
      items.push(
        h(
          'li',
          { class: 'left-inside', id: 'final-left-inside' },
          h('span', {}, `${undigested} still inside, not digested when time ran out`),
          h('span', { class: 'pts' }, '+0'),
        ),
      );
    setChildren(this.eaten, ...items);
    setText(this.dish, `Dish #${seed} · Play again keeps the same dish; New dish shuffles it.`);
  }
}
