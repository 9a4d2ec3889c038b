// Settings, remembered in localStorage: quality (the levels of public/quality.json and auto),
// effects on/off, reduced motion, the FPS and chemistry overlays, the imaging mode, the sound
// (volume, effects, ambience, mute) and vibration.
import { AUTO, type QualityDoc } from '../app/quality';
import { isOptics, OPTICS_LABELS, OPTICS_MODES } from '../render/optics';
import type { Settings } from '../app/settings';
import type { Panel } from './dialogs';
import { h, setText } from './dom';

export class SettingsPanel implements Panel {
  readonly el: HTMLElement;
  readonly sub = true;
  private readonly quality: HTMLSelectElement;
  private readonly qualityNote: HTMLElement;
  private readonly optics: HTMLSelectElement;
  private readonly effects: HTMLInputElement;
  private readonly reducedMotion: HTMLInputElement;
  private readonly showFps: HTMLInputElement;
  private readonly volume: HTMLInputElement;
  private readonly volumeValue: HTMLElement;
  private readonly sounds: HTMLInputElement;
  private readonly ambience: HTMLInputElement;
  private readonly muted: HTMLInputElement;
  private readonly chemistry: HTMLInputElement;
  private readonly vibrate: HTMLInputElement;
  private doc: QualityDoc | null = null;
  private active = '';

  constructor(
    private readonly change: (patch: Partial<Settings>) => void,
    close: () => void,
  ) {
    this.quality = h('select', { id: 'setting-quality', 'aria-describedby': 'setting-quality-note' });
    this.quality.addEventListener('change', () => this.change({ quality: this.quality.value }));
    this.qualityNote = h('p', { class: 'setting-note', id: 'setting-quality-note' });
    this.optics = h(
      'select',
      { id: 'setting-optics', 'aria-describedby': 'setting-optics-note' },
      ...OPTICS_MODES.map((m) => h('option', { value: m }, OPTICS_LABELS[m])),
    );
    this.optics.addEventListener('change', () => {
      if (isOptics(this.optics.value)) this.change({ optics: this.optics.value });
    });
    const check = (id: string, key: 'effects' | 'reducedMotion' | 'showFps' | 'sounds' | 'ambience' | 'muted' | 'chemistry' | 'vibrate') => {
      const input = h('input', { type: 'checkbox', id });
      input.addEventListener('change', () => this.change({ [key]: input.checked }));
      return input;
    };
    this.effects = check('setting-effects', 'effects');
    this.reducedMotion = check('setting-reduced-motion', 'reducedMotion');
    this.showFps = check('setting-fps', 'showFps');
    this.sounds = check('setting-sounds', 'sounds');
    this.ambience = check('setting-ambience', 'ambience');
    this.muted = check('setting-muted', 'muted');
    this.chemistry = check('setting-chemistry', 'chemistry');
    this.vibrate = check('setting-vibrate', 'vibrate');
    this.volume = h('input', { type: 'range', id: 'setting-volume', min: 0, max: 100, step: 5 });
    this.volumeValue = h('output', { for: 'setting-volume', class: 'setting-note' });
    this.volume.addEventListener('input', () => this.change({ volume: Number(this.volume.value) / 100 }));
    const toggle = (input: HTMLInputElement, label: string, note: string) =>
      h('label', { class: 'toggle', for: input.id }, input, h('span', {}, h('b', {}, label), h('small', {}, note)));
    this.el = h(
      'section',
      { id: 'settings', class: 'panel panel-settings', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'settings-title', hidden: true },
      h('h2', { id: 'settings-title', class: 'panel-title' }, 'Settings'),
      h('div', { class: 'setting' }, h('label', { for: 'setting-quality' }, h('b', {}, 'Quality')), this.quality, this.qualityNote),
      h(
        'div',
        { class: 'setting' },
        h('label', { for: 'setting-optics' }, h('b', {}, 'Imaging')),
        this.optics,
        h('p', { class: 'setting-note', id: 'setting-optics-note' }, 'How the microscope shows the slide (also O)'),
      ),
      toggle(this.effects, 'Effects', 'Blur, the out-of-focus background layer and film grain'),
      toggle(this.effects, 'Effects', 'Blur, background layer, film grain; score pulse and vignette in a round'),
      toggle(this.reducedMotion, 'Reduced motion', 'Still background, no flicker, no animated menus'),
      toggle(this.showFps, 'Show FPS', 'Frame rate and physics time overlay (also F)'),
      toggle(this.chemistry, 'Chemistry overlay', 'A faint colour map of the attractant bacteria release, where a scene has one (also C)'),
      h('div', { class: 'setting' }, h('label', { for: 'setting-volume' }, h('b', {}, 'Volume')), this.volume, this.volumeValue),
      toggle(this.sounds, 'Sound effects', 'Swallowing, digesting, points, the last seconds, clicks'),
      toggle(this.ambience, 'Ambience', 'A quiet bed of water and the lamp’s hum'),
      toggle(this.muted, 'Mute', 'All sound off (also M and the speaker button)'),
      toggle(this.vibrate, 'Vibration', 'A short tap when your cell swallows something (touch devices)'),
      h('div', { class: 'row' }, h('button', { class: 'btn btn-primary', id: 'settings-close', onclick: () => close() }, 'Done')),
    );
  }

  /** Fills the panel from the current settings; `active` is the level running now. */
  update(settings: Settings, doc: QualityDoc | null, choice: string, active: string): void {
    if (doc && doc !== this.doc) {
      this.doc = doc;
      this.quality.replaceChildren(
        h('option', { value: AUTO }, 'Auto (fit this machine)'),
        ...doc.levels.map((l) => h('option', { value: l.name }, l.label + (l.name === doc.default ? ' (default)' : ''))),
      );
    }
    this.active = active;
    this.quality.value = choice;
    this.optics.value = settings.optics;
    this.effects.checked = settings.effects;
    this.reducedMotion.checked = settings.reducedMotion;
    this.showFps.checked = settings.showFps;
    this.chemistry.checked = settings.chemistry;
    this.volume.value = String(Math.round(settings.volume * 100));
    setText(this.volumeValue, `${Math.round(settings.volume * 100)} %`);
    this.sounds.checked = settings.sounds;
    this.ambience.checked = settings.ambience;
    this.muted.checked = settings.muted;
    this.vibrate.checked = settings.vibrate;
    this.describe(choice);
  }

  private describe(choice: string): void {
    const doc = this.doc;
    if (!doc) return;
    const level = doc.levels.find((l) => l.name === (choice === AUTO ? this.active : choice));
    const text =
      choice === AUTO
        ? `Picks the most accurate level whose physics fits half of each frame on this machine, and steps down if it stops fitting. Now: ${level?.label ?? this.active}.`
        : (level?.description ?? '');
    setText(this.qualityNote, text);
  }
}
