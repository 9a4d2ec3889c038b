// The library entry (dist/lib/phago.js): `import { mount, defineElement } from './phago.js'`.
// Importing it also defines <phago-game>.
import { defineElement } from './element';

export { mount, type PhagoHandle, type MountExtras } from './mount';
export { PhagoGameElement, defineElement } from './element';
export { EmbedOptionError, type PhagoOptions } from './options';
export { EVENT_NAMES, type PhagoEventMap, type PhagoEventName, type PhagoListener } from './events';
export { PROTOCOL_VERSION, COMMANDS, parseCommand, type CommandMessage } from './iframe_protocol';
export type { Snapshot } from '../app/snapshot';

if (typeof customElements !== 'undefined') defineElement();
