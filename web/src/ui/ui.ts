// All of the page's UI over the canvas: HUD, start screen, pause, game over, settings, help, the
// FPS overlay, the touch consume button, loading, notices and fatal errors. It only displays and
// forwards clicks; the session (app/session.ts) decides what they do. Settings, help and the lab's
// tools are chunks of their own, built when first opened (lazy_panel.ts). The box, the view and
// the start screen come from start_screen_view.ts's markup: on the page index.html holds them
// (scripts/start_screen_html.ts) and they are taken over as they are, so the start screen painted
// before any script stays put; in an embed they are built from the same markup.
import type { QualityDoc } from '../app/quality';
import type { Settings } from '../app/settings';
import type { Mode } from '../app/url_params';
import { Dialogs } from './dialogs';
import { h, setText } from './dom';
import { toDom } from './markup';
import { FpsOverlay } from './fps_overlay';
import { GameOverPanel } from './game_over';
import type { HelpPanel } from './help_panel';
import type { LabActions, LabPanel } from './lab_panel';
import { Hud } from './hud';
import { LazyPanel } from './lazy_panel';
import { LoadingView } from './loading';
import { PauseMenu } from './pause_menu';
import { ScaleBarView } from './scale_bar';
import type { SettingsPanel } from './settings_panel';
import { StartScreen } from './start_screen';
import { boxMarkup, touchFirst } from './start_screen_view';
import { TouchControls } from './touch_controls';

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
  readonly help: LazyPanel<HelpPanel>;
  readonly settings: LazyPanel<SettingsPanel>;
  readonly hud: Hud;
  readonly fps: FpsOverlay;
  readonly touch: TouchControls;
  readonly loading: LoadingView;
  /** The lab's toolbar, card and guide (hidden until the lab's tools show it). */
  readonly lab: LazyPanel<LabPanel>;
  readonly scaleBar: ScaleBarView;
  /** What the settings panel shows (kept for when it is first built). */
  private settingsShown: Parameters<SettingsPanel['update']> | null = null;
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

  /** Builds the instance's DOM inside `container` (nothing outside it is touched), or takes over
   * the box index.html put there. The ids are kept for the standalone page and its tests; the
   * styles select classes only. */
  constructor(actions: UiActions, container: HTMLElement) {
    // (Its stylesheet: the page links it, main.ts; an embed adopts it, embed/mount.ts.)
    const written = container.querySelector<HTMLElement>(':scope > .phago-box');
    this.box = written ?? container.appendChild(toDom(boxMarkup({ links: false, timeLimit: 90, touch: touchFirst() }, false)));
    this.view = this.box.querySelector<HTMLElement>(':scope > .phago-view')!;
    this.root = this.box.querySelector<HTMLElement>(':scope > .phago-ui')!;
    const overlay = this.root.querySelector<HTMLElement>(':scope > .overlay')!;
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
    this.root.after(this.simHelp, loadingEl, this.fatal);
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
    this.scaleBar = new ScaleBarView();
    overlay.before(this.scaleBar.el, this.hud.el, this.fps.el, this.touch.el, this.notice);
    this.lab = new LazyPanel(async () => {
      const { LabPanel } = await import('./lab_panel');
      const panel = new LabPanel(actions.lab);
      panel.visible = false;
      // The drawing layer under everything, the tools just above the scale bar.
      this.root.prepend(panel.svg);
      this.scaleBar.el.after(panel.el);
      return panel;
    });

    this.dialogs = new Dialogs(overlay);
    const closeSub = () => {
      if (this.dialogs.top?.sub) this.dialogs.pop();
    };
    this.help = new LazyPanel(async () => new (await import('./help_panel')).HelpPanel(closeSub));
    this.settings = new LazyPanel(async () => {
      const panel = new (await import('./settings_panel')).SettingsPanel((patch) => actions.changeSettings(patch), closeSub);
      if (this.settingsShown) panel.update(...this.settingsShown);
      return panel;
    });
    this.start = new StartScreen(overlay.querySelector<HTMLElement>(':scope > #start')!, {
      choose: (mode) => actions.choose(mode),
      play: (scene) => actions.play(scene),
      settings: () => this.openSettings(),
      help: () => this.openHelp(),
    });
    this.pause = new PauseMenu({
      resume: () => actions.resume(),
      restart: () => actions.restart(),
      settings: () => this.openSettings(),
      help: () => this.openHelp(),
      menu: () => actions.menu(),
    });
    this.over = new GameOverPanel({
      again: () => actions.restart(),
      newDish: () => actions.newDish(),
      menu: () => actions.menu(),
    });
  }

  /** Opens the settings over the current panel (once loaded, if that panel is still on top). */
  openSettings(): void {
    this.openOver(this.settings);
  }

  openHelp(): void {
    this.openOver(this.help);
  }

  /** Whether the help panel is the top one. */
  get helpShown(): boolean {
    const help = this.help.current;
    return help !== null && this.dialogs.top === help;
  }

  /** Fills the settings panel (now if it is built, else when it is). */
  showSettings(settings: Settings, doc: QualityDoc | null, choice: string, active: string): void {
    this.settingsShown = [settings, doc, choice, active];
    this.settings.current?.update(settings, doc, choice, active);
  }

  private openOver(panel: LazyPanel<SettingsPanel | HelpPanel>): void {
    const below = this.dialogs.top;
    panel.get().then(
      (p) => {
        if (this.dialogs.top === below) this.dialogs.push(p);
      },
      (e: unknown) => this.showNotice(`This panel could not be loaded (${e instanceof Error ? e.message : String(e)}). Check the connection and try again.`),
    );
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
    this.root.classList.toggle('help-line-shown', v); // the tip line (a split hint) moves up, off it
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
    if (this.lab.current) this.lab.current.visible = false;
    this.scaleBar.visible = false;
  }
}
