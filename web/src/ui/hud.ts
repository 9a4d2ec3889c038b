// The head-up display (thesis 3.3.2): score and time left over the microscope view, a line of
// advice for newcomers (game mode), a pause button (touch users have no Esc key) and a speaker
// button that mutes the sound (also M). With the feedback effects on (juice.ts) the score pulses
// when points arrive and a vignette tightens over the last ten seconds of a round.
import { formatSeconds } from '../app/challenge';
import { formatTimeLeft } from '../app/game_rules';
import type { Mode } from '../app/url_params';
import { ScoreAnnouncer } from './announcer';
import { h, setText } from './dom';
import { juiceOn, lastSecondsBeat, VIGNETTE_MAX, vignetteAmount, type JuiceSettings } from './juice';

export class Hud {
  readonly el: HTMLElement;
  private readonly game: HTMLElement;
  private readonly score: HTMLElement;
  private readonly gain: HTMLElement;
  private readonly time: HTMLElement;
  private readonly timeBox: HTMLElement;
  private readonly timeLabel: HTMLElement;
  private readonly scoreLabel: HTMLElement;
  private readonly best: HTMLElement;
  private readonly tip: HTMLElement;
  private readonly simLabel: HTMLElement;
  /** A polite live region: the score, at most every few seconds (announcer.ts). */
  private readonly announce: HTMLElement;
  private readonly announcer = new ScoreAnnouncer();
  private readonly muteButton: HTMLButtonElement;
  private readonly cells: HTMLElement;
  /** Darkens the view's edges in the last seconds (no pointer events: it only shades). */
  private readonly vignette: HTMLElement;
  private readonly scoreBox: HTMLElement;
  private juice: JuiceSettings = { effects: true, reducedMotion: false, vibrate: false };
  private lastScore = -1;
  private lastCells = 1;
  private gainTimer = 0;
  private mode: Mode = 'game';
  /** The round's tip, kept while a hint stands in for it. */
  private tipText = '';
  private hintTimer = 0;

  constructor(pause: () => void, toggleMute: () => void) {
    this.score = h('span', { class: 'hud-value', id: 'hud-score', 'aria-live': 'off' }, '0');
    this.gain = h('span', { class: 'hud-gain', id: 'hud-gain', 'aria-hidden': 'true' });
    this.time = h('span', { class: 'hud-value', id: 'hud-time' }, '1:30');
    this.best = h('span', { class: 'hud-best', id: 'hud-best' });
    this.timeLabel = h('span', { class: 'hud-label' }, 'Time left');
    this.timeBox = h('div', { class: 'hud-box hud-timebox' }, this.timeLabel, this.time);
    this.scoreLabel = h('span', { class: 'hud-label', id: 'hud-score-label' }, 'Score');
    this.scoreBox = h('div', { class: 'hud-box hud-scorebox' }, this.scoreLabel, this.score, this.gain, this.best);
    this.game = h('div', { class: 'hud-game', id: 'hud-game' }, this.scoreBox, this.timeBox);
    this.vignette = h('div', { class: 'hud-vignette', id: 'hud-vignette', 'aria-hidden': 'true', hidden: true });
    this.tip = h('div', { class: 'hud-tip', id: 'hud-tip', role: 'status' });
    this.simLabel = h('div', { class: 'hud-sim', id: 'hud-sim' }, 'Simulation');
    this.cells = h('div', { class: 'hud-sim hud-cells', id: 'hud-cells', hidden: true });
    this.announce = h('div', { class: 'sr-only', id: 'hud-announce', role: 'status', 'aria-live': 'polite' });
    const pauseButton = h(
      'button',
      { class: 'hud-pause', id: 'hud-pause', title: 'Pause (Esc)', 'aria-label': 'Pause (Esc or P)', onclick: () => pause() },
      h('span', { class: 'pause-icon', 'aria-hidden': 'true' }),
    );
    this.muteButton = h(
      'button',
      { class: 'hud-mute', id: 'hud-mute', title: 'Mute (M)', 'aria-label': 'Mute sound (M)', 'aria-pressed': 'false', onclick: () => toggleMute() },
      h('span', { class: 'speaker-icon', 'aria-hidden': 'true' }),
    );
    this.el = h(
      'div',
      { class: 'hud', id: 'hud', hidden: true },
      this.vignette,
      this.game,
      this.simLabel,
      this.cells,
      this.tip,
      this.muteButton,
      pauseButton,
      this.announce,
    );
  }

  /** How many cells the player has (after a division); shown from two on. */
  setCells(n: number): void {
    if (n === this.lastCells) return;
    this.lastCells = n;
    this.cells.hidden = n < 2;
    setText(this.cells, `${n} cells`);
  }

  set visible(v: boolean) {
    this.el.hidden = !v;
  }

  setMode(mode: Mode): void {
    this.mode = mode;
    this.endHint();
    this.game.hidden = mode !== 'game';
    this.tip.hidden = mode !== 'game';
    this.simLabel.hidden = mode !== 'simulation';
    this.lastScore = -1;
    this.setVignette(0);
    delete this.scoreBox.dataset.pulses;
    setText(this.gain, '');
    this.announcer.reset();
    setText(this.announce, '');
  }

  /** `timeLeft` counts down; with `elapsed` it is the time so far (Chase, Survival) and never low. */
  update(score: number, timeLeft: number, best: number, elapsed = false): void {
    setText(this.scoreLabel, 'Score');
    if (score !== this.lastScore) {
      setText(this.score, String(score));
      this.lastScore = score;
    }
    const said = this.announcer.next(score, performance.now() / 1000);
    if (said) setText(this.announce, said);
    setText(this.time, formatTimeLeft(timeLeft));
    this.timeBox.classList.toggle('low', !elapsed && timeLeft < 10);
    setText(this.timeLabel, elapsed ? 'Time' : 'Time left');
    setText(this.best, best > 0 ? `best ${best}` : '');
    // A clock that counts up (Chase, Survival) has no last seconds.
    this.setVignette(elapsed ? 0 : vignetteAmount(timeLeft, this.juice), elapsed ? 0 : lastSecondsBeat(timeLeft, this.juice));
  }

  /** A clear round (Chase, won on time): the score box counts the prey caught ("2/6") over the
   * scene's best time, and the clock counts up. */
  updateCaught(caught: number, total: number, seconds: number, record: number | null): void {
    setText(this.scoreLabel, 'Caught');
    setText(this.score, `${caught}/${total}`);
    this.lastScore = -1;
    setText(this.time, formatTimeLeft(seconds));
    this.timeBox.classList.remove('low');
    setText(this.timeLabel, 'Time');
    setText(this.best, record !== null ? `best ${formatSeconds(record)}` : '');
    this.setVignette(0, 0);
  }

  /** The settings the feedback effects follow (effects, reduced motion). */
  setJuice(juice: JuiceSettings): void {
    this.juice = { ...juice };
    if (!juiceOn(juice)) this.setVignette(0);
  }

  private setVignette(amount: number, beat = 0): void {
    this.vignette.hidden = amount <= 0;
    this.vignette.dataset.amount = amount.toFixed(3);
    this.vignette.dataset.beat = beat.toFixed(3);
    // The clear middle shrinks from 80 % to 42 % of the half-view (to the nearest edge), the edges
    // darken to VIGNETTE_MAX; a beat closes it a little more and darkens it for a moment.
    const tight = Math.min(1, amount + 0.12 * beat);
    this.vignette.style.setProperty('--vignette-clear', `${(80 - 38 * tight).toFixed(1)}%`);
    this.vignette.style.setProperty('--vignette-alpha', (VIGNETTE_MAX * tight).toFixed(3));
    this.timeBox.style.setProperty('--beat', beat.toFixed(3));
  }

  /** Shows whether the sound is muted on the speaker button. */
  setMuted(muted: boolean): void {
    this.muteButton.setAttribute('aria-pressed', String(muted));
    this.muteButton.classList.toggle('muted', muted);
    this.muteButton.title = muted ? 'Unmute (M)' : 'Mute (M)';
  }

  setTip(text: string): void {
    this.tipText = text;
    if (this.hintTimer === 0) this.showTipLine(text);
  }

  /** A short hint on the tip line for a few seconds, in every mode (why a split did nothing). */
  showHint(text: string, ms = 3500): void {
    clearTimeout(this.hintTimer);
    this.hintTimer = window.setTimeout(() => this.endHint(), ms);
    this.tip.hidden = false;
    this.showTipLine(text);
  }

  private endHint(): void {
    clearTimeout(this.hintTimer);
    this.hintTimer = 0;
    this.tip.hidden = this.mode !== 'game';
    this.showTipLine(this.tipText);
  }

  private showTipLine(text: string): void {
    setText(this.tip, text);
    this.tip.classList.toggle('empty', text === '');
  }

  /** "+N" next to the score, restarting its animation. */
  flashGain(points: number): void {
    this.gain.textContent = `+${points}`;
    this.gain.classList.remove('show');
    void this.gain.offsetWidth; // restart the CSS animation
    this.gain.classList.add('show');
    this.scoreBox.classList.remove('pulse');
    if (juiceOn(this.juice)) {
      void this.scoreBox.offsetWidth;
      this.scoreBox.classList.add('pulse');
      // How many pulses this round, for tests and the inspection of a recorded page.
      this.scoreBox.dataset.pulses = String(Number(this.scoreBox.dataset.pulses ?? 0) + 1);
    }
    clearTimeout(this.gainTimer);
    this.gainTimer = window.setTimeout(() => {
      this.gain.classList.remove('show');
      this.scoreBox.classList.remove('pulse');
      this.gain.textContent = '';
    }, 1500);
  }
}
