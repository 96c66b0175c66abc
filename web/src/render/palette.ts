// Colours of the scene (linear-light three.js colours are made from these sRGB hex values).
export const PALETTE = {
  background: 0x141922,
  fixed: 0x4675aa,
  fixedLines: 0xa9c8ea,
  body: 0xf0a23c,
  bodyFaint: 0xf3b562,
  contact: 0xffffff,
  curve: 0x7fe0c0,
  hemisphereSky: 0xdde8ff,
  hemisphereGround: 0x2b2f38,
} as const;

/** The background as CSS, for the page around the canvas. */
export const BACKGROUND_CSS = `#${PALETTE.background.toString(16).padStart(6, '0')}`;
