// The pause panel: resume, restart the round, settings, controls, back to the start screen.
import type { Mode } from '../app/url_params';
import type { Panel } from './dialogs';
import { h, kbd, setText } from './dom';

export type PauseReason = 'user' | 'hidden' | 'blur';

export interface PauseActions {
  resume(): void;
  restart(): void;
  settings(): void;
  help(): void;
  menu(): void;
}

export class PauseMenu implements Panel {
  readonly el: HTMLElement;
  readonly sub = false;
  private readonly reason: HTMLElement;
  private readonly restart: HTMLButtonElement;

  constructor(actions: PauseActions) {
    this.reason = h('p', { class: 'panel-note', id: 'pause-reason' });
    this.restart = h('button', { class: 'btn', id: 'pause-restart', onclick: () => actions.restart() }, 'Restart round');
    this.el = h(
      'section',
      { id: 'pause', class: 'panel panel-pause', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'pause-title', hidden: true },
      h('h2', { id: 'pause-title', class: 'panel-title' }, 'Paused'),
      this.reason,
      h(
        'div',
        { class: 'stack' },
        h('button', { class: 'btn btn-primary', id: 'pause-resume', 'data-autofocus': true, onclick: () => actions.resume() }, 'Resume'),
        this.restart,
        h('button', { class: 'btn', id: 'pause-settings', onclick: () => actions.settings() }, 'Settings'),
        h('button', { class: 'btn', id: 'pause-help', onclick: () => actions.help() }, 'Controls and rules'),
        h('button', { class: 'btn', id: 'pause-menu', onclick: () => actions.menu() }, 'Main menu'),
      ),
      h(
        'p',
        { class: 'keys-brief' },
        kbd('Esc'),
        ' / ',
        kbd('P'),
        ' resume · hold mouse or touch, or arrows / ',
        kbd('WASD'),
        ': crawl · ',
        kbd('Q'),
        ' digest · ',
        kbd('Space'),
        ' split · ',
        kbd('-'),
        ' ',
        kbd('+'),
        ' zoom · ',
        kbd('F'),
        ' FPS',
      ),
    );
  }

  configure(mode: Mode, reason: PauseReason): void {
    this.restart.hidden = mode !== 'game';
    setText(
      this.reason,
      reason === 'hidden'
        ? 'The game paused itself while the tab was hidden. The clock is stopped.'
        : reason === 'blur'
          ? 'The game paused itself when the window lost focus. The clock is stopped.'
          : mode === 'game'
            ? 'The clock is stopped.'
            : 'The simulation is stopped.',
    );
  }
}
