// The page's first script (scripts/start_screen_html.ts puts it in index.html's head: classic,
// deferred and render-blocking, so it runs once the start screen's markup is parsed and before the
// first paint). It makes the start screen index.html holds what the app will show: hidden where the
// URL names a mode, or has a bad parameter the app will stop on (so its error is the first thing
// shown, not the start screen), in touch words on a touch screen, with the round's length of
// ?timeLimit=, the scenes opened and the best times kept in localStorage, and links that keep the
// page's parameters. The app's first chunk then takes the same elements over (ui.ts), so nothing moves.
import { sceneProgress } from '../app/challenge';
import { browserStore } from '../app/settings';
import { launchError, parseTimeLimit, startsOnMenu } from '../app/url_params';
import { toDom } from './markup';
import { briefItems, gameText, showEntries, touchFirst } from './start_screen_view';

const start = document.getElementById('start');
const overlay = start?.parentElement;
if (start && overlay) {
  if (!startsOnMenu(location.search) || launchError(location.search) !== null) {
    start.hidden = overlay.hidden = true;
    overlay.parentElement?.classList.remove('modal-open');
  } else {
    showEntries(start, sceneProgress(browserStore()), location.search);
    if (touchFirst()) start.querySelector('.brief')?.replaceChildren(...briefItems(true).map(toDom));
    const gameLine = start.querySelector('#start-game .mode-text');
    if (gameLine) gameLine.textContent = gameText(parseTimeLimit(new URLSearchParams(location.search).get('timeLimit')));
  }
}
