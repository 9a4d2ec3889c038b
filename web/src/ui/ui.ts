// All of the page's UI over the canvas: HUD, start screen, pause, game over, settings, help, the
// FPS overlay, the touch consume button, loading, notices and fatal errors. It only displays and
// forwards clicks; the session (app/session.ts) decides what they do.
import type { Settings } from '../app/settings';
import type { Mode } from '../app/url_params';
import { Dialogs } from './dialogs';
import { h, setText } from './dom';
import { FpsOverlay } from './fps_overlay';
import { GameOverPanel } from './game_over';
import { HelpPanel } from './help_panel';
import { Hud } from './hud';
import { LoadingView } from './loading';
import { PauseMenu } from './pause_menu';
import { SettingsPanel } from './settings_panel';
import { StartScreen } from './start_screen';
import { TouchControls } from './touch_controls';
import './ui.css';

export interface UiActions {
  choose(mode: Mode): void;
  resume(): void;
  restart(): void;
  newDish(): void;
  menu(): void;
  pause(): void;
  changeSettings(patch: Partial<Settings>): void;
  consumeButton(held: boolean): void;
}

export class Ui {
  readonly root: HTMLElement;
  readonly dialogs: Dialogs;
  readonly start: StartScreen;
  readonly pause: PauseMenu;
  readonly over: GameOverPanel;
  readonly help: HelpPanel;
  readonly settings: SettingsPanel;
  readonly hud: Hud;
  readonly fps: FpsOverlay;
  readonly touch: TouchControls;
  readonly loading: LoadingView;
  private readonly notice: HTMLElement;
  private readonly noticeText: HTMLElement;
  private readonly errorBox: HTMLElement;
  private readonly fatal: HTMLElement;
  private readonly simHelp: HTMLElement | null;
  private noticeTimer = 0;

  constructor(actions: UiActions) {
    const byId = (id: string) => {
      const el = document.getElementById(id);
      if (!el) throw new Error(`index.html lacks #${id}`);
      return el;
    };
    this.root = byId('ui');
    this.errorBox = byId('error');
    this.fatal = byId('fatal');
    this.simHelp = document.getElementById('help-line');
    this.loading = new LoadingView(byId('loading'));

    this.hud = new Hud(() => actions.pause());
    this.fps = new FpsOverlay();
    this.touch = new TouchControls((held) => actions.consumeButton(held));
    this.noticeText = h('span', {});
    this.notice = h(
      'div',
      { class: 'notice', id: 'notice', role: 'status', hidden: true },
      this.noticeText,
      h('button', { class: 'notice-close', 'aria-label': 'Dismiss', onclick: () => this.hideNotice() }, '×'),
    );
    this.root.append(this.hud.el, this.fps.el, this.touch.el, this.notice);

    this.dialogs = new Dialogs(this.root);
    const closeSub = () => {
      if (this.dialogs.top?.sub) this.dialogs.pop();
    };
    this.help = new HelpPanel(closeSub);
    this.settings = new SettingsPanel((patch) => actions.changeSettings(patch), closeSub);
    this.start = new StartScreen({
      choose: (mode) => actions.choose(mode),
      settings: () => this.dialogs.push(this.settings),
      help: () => this.dialogs.push(this.help),
    });
    this.pause = new PauseMenu({
      resume: () => actions.resume(),
      restart: () => actions.restart(),
      settings: () => this.dialogs.push(this.settings),
      help: () => this.dialogs.push(this.help),
      menu: () => actions.menu(),
    });
    this.over = new GameOverPanel({
      again: () => actions.restart(),
      newDish: () => actions.newDish(),
      menu: () => actions.menu(),
    });
  }

  /** The bottom line of keys in simulation mode (the game has its HUD tips instead). */
  set simulationHelp(v: boolean) {
    if (this.simHelp) this.simHelp.hidden = !v;
  }

  /** A problem that does not stop the page (e.g. an unknown ?quality=). */
  showNotice(text: string, ms = 20000): void {
    setText(this.noticeText, text);
    this.notice.hidden = false;
    clearTimeout(this.noticeTimer);
    this.noticeTimer = window.setTimeout(() => this.hideNotice(), ms);
  }

  hideNotice(): void {
    this.notice.hidden = true;
  }

  /** A problem that stops the page: shown in #error (the snapshot reports the same text). */
  showFatal(message: string): void {
    this.errorBox.textContent = message;
    this.errorBox.hidden = false;
    this.fatal.hidden = false;
    this.loading.hide();
    this.dialogs.replace(null);
    this.hud.visible = false;
    this.touch.visible = false;
    this.simulationHelp = false;
  }
}
