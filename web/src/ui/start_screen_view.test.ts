import { describe, expect, it } from 'vitest';
import { CHALLENGES } from '../app/challenge';
import { startsOnMenu } from '../app/url_params';
import { m, toHtml, type Markup } from './markup';
import { FIRST_LOOK, boxMarkup, entryQuery, levelNote, startScreenMarkup } from './start_screen_view';

const all = (node: Markup): Markup[] => [node, ...node.children.flatMap((c) => (typeof c === 'string' ? [] : all(c)))];
const byId = (node: Markup, id: string) => all(node).find((n) => n.attrs.id === id);

describe('the start screen markup', () => {
  it('lists Game, Simulation, Lab and every scene of the progression but the score round, each an entry with its mode', () => {
    const entries = all(startScreenMarkup(FIRST_LOOK, false)).filter((n) => n.attrs['data-mode'] !== undefined);
    expect(entries.map((e) => e.attrs.id)).toEqual([
      'start-game',
      'start-simulation',
      'start-lab',
      ...CHALLENGES.filter((c) => c.goal !== 'score').map((c) => `start-${c.scene}`),
    ]);
  });

  it('on the page the entries are links, a locked scene has no href; in an embed they are buttons, a locked one disabled', () => {
    const page = startScreenMarkup(FIRST_LOOK, false);
    expect(byId(page, 'start-game')).toMatchObject({ tag: 'a', attrs: { href: '?mode=game', autofocus: true } });
    expect(byId(page, 'start-chase')?.attrs).toMatchObject({ 'aria-disabled': 'true', role: 'link' });
    expect(byId(page, 'start-chase')?.attrs.href).toBeUndefined();
    const embed = startScreenMarkup({ ...FIRST_LOOK, links: false }, true);
    expect(byId(embed, 'start-game')?.tag).toBe('button');
    expect(byId(embed, 'start-game')?.attrs.autofocus, 'an embed does not take the host page’s focus').toBeUndefined();
    expect(byId(embed, 'start-chase')?.attrs.disabled).toBe(true);
    expect(embed.attrs.hidden).toBe(true);
  });

  it("a link keeps the page's parameters and sets its mode and scene", () => {
    expect(entryQuery('?seed=3&timeLimit=30', 'game', 'chase')).toBe('seed=3&timeLimit=30&mode=game&scene=chase');
    expect(entryQuery('?mode=lab&scene=demo', 'game', undefined)).toBe('mode=game&scene=demo');
  });

  it('says what opens a locked scene, else its best time', () => {
    expect(levelNote({ scene: 'survival', unlocked: false, record: null })).toBe('Locked: succeed once in Chase first');
    expect(levelNote({ scene: 'chase', unlocked: true, record: null })).toBe('No best time yet');
    expect(levelNote({ scene: 'chase', unlocked: true, record: 83.4 })).toBe('Best: 1:23.4');
  });

  it('the box index.html holds: the start screen open in the modal layer, shown without a fade-in', () => {
    const html = toHtml(boxMarkup(FIRST_LOOK, true));
    expect(html).toMatch(
      /^<div class="phago-box" tabindex="0"><div class="phago-view"><\/div><div class="phago-ui modal-open" id="ui"><div class="overlay"><section id="start" class="panel panel-start panel-at-load"/,
    );
    expect(html).not.toContain('hidden');
  });
});

describe('markup to HTML', () => {
  it('escapes text and attribute values and writes boolean attributes bare', () => {
    expect(toHtml(m('a', { title: 'say "hi" & <go>', hidden: true, gone: false }, 'x < y & z'))).toBe(
      '<a title="say &quot;hi&quot; &amp; &lt;go&gt;" hidden>x &lt; y &amp; z</a>',
    );
  });
});

describe('which pages open on the start screen', () => {
  it('those without a mode; ?experiment= names the lab', () => {
    expect(startsOnMenu('')).toBe(true);
    expect(startsOnMenu('?seed=4&scene=chase')).toBe(true);
    expect(startsOnMenu('?mode=game')).toBe(false);
    expect(startsOnMenu('?mode=bogus')).toBe(false);
    expect(startsOnMenu('?experiment=phagocytosis')).toBe(false);
  });
});
