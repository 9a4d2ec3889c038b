// window.phago as the standalone page defines it (web/src/main.ts), for code the specs run in the page.
import type { PhagoPage } from '../../web/src/main';

declare global {
  interface Window {
    phago?: PhagoPage;
  }
}
