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
import { LabPanel, type LabActions } from './lab_panel';
import { Hud } from './hud';
import { LoadingView } from './loading';
import { PauseMenu } from './pause_menu';
import { ScaleBarView } from './scale_bar';
import { SettingsPanel } from './settings_panel';
import { StartScreen } from './start_screen';
import { TouchControls } from './touch_controls';
import { adoptStyles } from './styles';

export interface UiActions {
  choose(mode: Mode): void;
  /** A game round in `scene` (the start screen's Chase, Survival). */
  play(scene: string): void;
  resume(): void;
  restart(): void;
  newDish(): void;
  menu(): void;
  pause(): void;
  changeSettings(patch: Partial<Settings>): void;
  consumeButton(held: boolean): void;
  splitButton(held: boolean): void;
  toggleMute(): void;
  /** The lab's toolbar and card (lab mode only). */
  lab: LabActions;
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
  readonly lab: LabPanel;
  readonly scaleBar: ScaleBarView;
  private readonly notice: HTMLElement;
  private readonly noticeText: HTMLElement;
  private readonly errorBox: HTMLElement;
  private readonly fatal: HTMLElement;
  private readonly simHelp: HTMLElement;
  private noticeTimer = 0;

  /** The box everything of one instance lives in (canvas host, UI, loading, errors). */
  readonly box: HTMLElement;
  /** Where the renderer puts its canvas. */
  readonly view: HTMLElement;

  /** Builds the instance's DOM inside `container` (nothing outside it is touched). The ids are
   * kept for the standalone page and its tests; the styles select classes only. */
  constructor(actions: UiActions, container: HTMLElement) {
    adoptStyles();
    this.view = h('div', { class: 'phago-view' });
    this.root = h('div', { class: 'phago-ui', id: 'ui' });
    this.errorBox = h('div', { class: 'phago-error', id: 'error', role: 'alert', hidden: true });
    this.fatal = h(
      'div',
      { class: 'phago-fatal', id: 'fatal', hidden: true },
      h(
        'div',
        { class: 'fatal-card' },
        h('h2', {}, 'Phago cannot start'),
        this.errorBox,
        h('p', {}, 'Reload the page after fixing the problem. Nothing is sent anywhere: Phago runs entirely in this browser.'),
      ),
    );
    this.simHelp = h(
      'div',
      { class: 'phago-help-line', id: 'help-line', hidden: true },
      'hold mouse or arrows / WASD: crawl · Q: consume · Space: split · O: optics · - + or wheel: zoom · Esc: pause · M: mute · H: help',
    );
    const loadingEl = h(
      'div',
      {
        class: 'phago-loading',
        id: 'loading',
        role: 'progressbar',
        'aria-label': 'Loading Phago',
        'aria-valuemin': 0,
        'aria-valuemax': 100,
        'aria-valuenow': 0,
      },
      h(
        'div',
        { class: 'loading-card' },
        h('div', { class: 'loading-title' }, 'Phago'),
        h('div', { class: 'loading-bar' }, h('span', {})),
        h('div', { class: 'loading-row' }, h('span', { class: 'loading-label' }, 'Loading the microscope…'), h('span', { class: 'loading-percent' }, '0%')),
      ),
    );
    this.box = h('div', { class: 'phago-box', tabindex: 0 }, this.view, this.root, this.simHelp, loadingEl, this.fatal);
    container.appendChild(this.box);
    this.loading = new LoadingView(loadingEl);

    this.hud = new Hud(
      () => actions.pause(),
      () => actions.toggleMute(),
    );
    this.fps = new FpsOverlay();
    this.touch = new TouchControls(
      (held) => actions.consumeButton(held),
      (held) => actions.splitButton(held),
    );
    this.noticeText = h('span', {});
    this.notice = h(
      'div',
      { class: 'notice', id: 'notice', role: 'status', hidden: true },
      this.noticeText,
      h('button', { class: 'notice-close', 'aria-label': 'Dismiss', onclick: () => this.hideNotice() }, '×'),
    );
    this.lab = new LabPanel(actions.lab);
    this.lab.visible = false;
    this.scaleBar = new ScaleBarView();
    this.root.append(this.lab.svg, this.scaleBar.el, this.lab.el, this.hud.el, this.fps.el, this.touch.el, this.notice);

    this.dialogs = new Dialogs(this.root);
    const closeSub = () => {
      if (this.dialogs.top?.sub) this.dialogs.pop();
    };
    this.help = new HelpPanel(closeSub);
    this.settings = new SettingsPanel((patch) => actions.changeSettings(patch), closeSub);
    this.start = new StartScreen({
      choose: (mode) => actions.choose(mode),
      play: (scene) => actions.play(scene),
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

  /** Removes the instance's DOM. */
  remove(): void {
    clearTimeout(this.noticeTimer);
    this.dialogs.replace(null);
    this.box.remove();
  }

  /** The bottom line of keys in simulation mode (the game has its HUD tips instead). */
  set simulationHelp(v: boolean) {
    this.simHelp.hidden = !v;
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

  /** Takes the fatal error away (a relaunch that succeeded after one that failed). */
  hideFatal(): void {
    this.errorBox.textContent = '';
    this.errorBox.hidden = true;
    this.fatal.hidden = true;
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
    this.lab.visible = false;
    this.scaleBar.visible = false;
  }
}
