// Why the iframe protocol refused a message that is otherwise a version-1 command with a usable id
// (docs/embedding.md): the frame answers it ok: false with this fault instead of leaving the sender
// waiting. Loaded by iframe_protocol.ts only when a message is refused.
import { COMMANDS, PROTOCOL_VERSION, parseCommand, type Command } from './iframe_protocol';
import { OPTION_NAMES } from './options';

/** The options a frame's restart takes from outside (assetsUrl: the frame fetches only its own
 * files; muted: sound has its own command). */
const FRAME_OPTIONS = OPTION_NAMES.filter((k) => k !== 'assetsUrl' && k !== 'muted');

/** The fault (a misspelt option, a value of the wrong type, a field on the wrong command), or null
 * when parseCommand takes the message or it is not a version-1 command with a usable id. */
export function commandFault(data: unknown): { id: string | number | null; command: Command; error: string } | null {
  if (typeof data !== 'object' || data === null || Array.isArray(data) || parseCommand(data)) return null;
  const m = data as Record<string, unknown>;
  if (m.phago !== PROTOCOL_VERSION || typeof m.command !== 'string' || !(COMMANDS as readonly string[]).includes(m.command)) return null;
  const id = m.id ?? null;
  if (id !== null && !(typeof id === 'string' && id.length <= 200) && !(typeof id === 'number' && Number.isFinite(id))) return null;
  const command = m.command as Command;
  const fault = (error: string) => ({ id, command, error });
  if (m.options !== undefined) {
    if (command !== 'restart') return fault(`"${command}" takes no options (only "restart" does)`);
    if (typeof m.options !== 'object' || m.options === null || Array.isArray(m.options))
      return fault('the options of "restart" must be an object, e.g. { seed: 2 }');
    for (const [k, v] of Object.entries(m.options as Record<string, unknown>)) {
      if (k === 'muted') return fault('"muted" is not an option of "restart" here: send { command: "mute", muted: true | false }');
      if (k === 'assetsUrl') return fault('"assetsUrl" is not accepted from outside the frame: it fetches only its own files');
      if (!(FRAME_OPTIONS as readonly string[]).includes(k)) {
        const meant = FRAME_OPTIONS.find((n) => n.toLowerCase() === k.toLowerCase());
        const short = k.length > 24 ? `${k.slice(0, 24)}…` : k;
        return fault(`unknown Phago option "${short}"${meant ? ` (did you mean "${meant}"?)` : ''}: the options are ${FRAME_OPTIONS.join(', ')}`);
      }
      if (typeof v !== 'string' && typeof v !== 'number') return fault(`invalid Phago option ${k}: expected a string or a number`);
    }
  }
  if (m.muted !== undefined) return fault(command === 'mute' ? '"muted" must be true or false' : `"muted" goes with the "mute" command, not "${command}"`);
  if (command === 'optics') return fault('the "optics" command needs optics: "brightfield", "phase", "darkfield" or "dic"');
  if (m.optics !== undefined) return fault(`"optics" goes with the "optics" command, not "${command}"`);
  return null;
}
