// The words the app uses for a mode and for its key entries (key poses of a motion, points of
// a curve): one source for the panel, the history's step names and the messages.
import type { Mode } from '../scene/types';

export interface KeyWords {
  /** One entry ("key pose 2", "point 2"). */
  one: string;
  /** Several ("key poses (4)"). */
  many: string;
}

export const KEY_WORDS: Record<Mode, KeyWords> = {
  glide: { one: 'key pose', many: 'key poses' },
  motion: { one: 'key pose', many: 'key poses' },
  curve: { one: 'point', many: 'points' },
};

/** The modes' names, as the panel's mode menu and the history's steps say them. */
export const MODE_NAMES: Record<Mode, string> = {
  glide: 'gliding motion',
  motion: 'rigid-body motion',
  curve: 'curve on surface',
};
