// Two <phago-game> elements and a log of their events (docs/embedding.md).
import '../web/src/embed/index';
import type { PhagoGameElement } from '../web/src/embed/element';

const log = document.getElementById('log')!;
for (const id of ['left', 'right']) {
  const el = document.getElementById(id) as PhagoGameElement;
  for (const name of ['ready', 'score', 'consume', 'gameover', 'error']) {
    el.addEventListener(`phago-${name}`, (e) => {
      const li = document.createElement('li');
      li.textContent = `${id} ${name} ${JSON.stringify((e as CustomEvent).detail)}`;
      log.prepend(li);
    });
  }
}
for (const b of document.querySelectorAll<HTMLButtonElement>('button[data-for]')) {
  b.addEventListener('click', () => {
    const el = document.getElementById(b.dataset.for!) as PhagoGameElement;
    if (b.dataset.do === 'pause') el.pause();
    else if (b.dataset.do === 'resume') el.resume();
    else void el.restart();
  });
}
