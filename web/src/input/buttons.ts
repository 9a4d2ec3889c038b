// The input bit set sent to the core each frame (PHAGO_BUTTON_* in phago.h).
import { Buttons } from '../core/phago_core';

export interface HeldControls {
  /** Left mouse, touch or pen held down. */
  move: boolean;
  /** Q held. */
  consume: boolean;
  /** Space or the SPLIT button: the core divides the player's cells on the step this turns on. */
  split: boolean;
}

export function buttonBits(held: HeldControls): number {
  return (held.move ? Buttons.MOVE : 0) | (held.consume ? Buttons.CONSUME : 0) | (held.split ? Buttons.SPLIT : 0);
}
