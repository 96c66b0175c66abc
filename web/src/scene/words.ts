// What the app calls a mode's key entries: key poses of a motion, points of a curve.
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
