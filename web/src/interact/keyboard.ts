// The keyboard on the focused view (the canvas): the arrow keys move the selected key pose or
// point by about 1 % of the domain (Shift: ten times, Alt: a tenth; scene/nudge.ts), one
// history step for a run of presses; with no key pose selected, or with Ctrl (Cmd) held, they
// orbit the camera instead; Page Up / Page Down (or = and -) zoom. A read-only page orbits
// and zooms only.
import type { App } from '../app';
import type { Viewport } from '../render/viewport';
import { nudgeScale } from '../scene/nudge';
import type { Vec2 } from '../scene/types';

/** Each arrow key's direction: along u (x) and v (y) for a key pose, azimuth and elevation for the camera. */
const ARROWS: Record<string, Vec2> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/** One orbit press turns the camera 5° (with Shift three times as much). */
const ORBIT_STEP = Math.PI / 36;
/** One zoom press moves the camera this factor nearer. */
const ZOOM_STEP = 1.15;
const ZOOM: Record<string, number> = { PageUp: ZOOM_STEP, '=': ZOOM_STEP, PageDown: 1 / ZOOM_STEP, '-': 1 / ZOOM_STEP };

export function installViewKeys(app: App, view: Viewport, canvas: HTMLElement, opts: { editable: boolean }): void {
  canvas.addEventListener('keydown', (e) => {
    const arrow = ARROWS[e.key];
    const modifier = e.ctrlKey || e.metaKey;
    if (arrow) {
      const i = app.selected;
      if (opts.editable && i !== null && !modifier) void app.nudgeKey(i, arrow, nudgeScale(e));
      else view.orbitBy(-arrow[0] * ORBIT_STEP * (e.shiftKey ? 3 : 1), arrow[1] * ORBIT_STEP * (e.shiftKey ? 3 : 1));
    } else if (ZOOM[e.key] && !modifier) {
      view.zoomBy(ZOOM[e.key]);
    } else {
      return;
    }
    e.preventDefault();
    e.stopPropagation();
  });
  // The focus ring is for keyboard users: a tap or a click that focuses the view (Chromium counts
  // a touch as focus-visible) draws none until the next key press.
  canvas.addEventListener('pointerdown', () => canvas.classList.add('pointer-focus'));
  canvas.addEventListener('keydown', () => canvas.classList.remove('pointer-focus'), { capture: true });
}
