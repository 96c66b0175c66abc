// The line under a panel's fields that says why the solver refused a value, and keeping the
// fields on the scene with it.
import type { SceneReads } from '../app/ports';
import type { SceneJson } from '../scene/types';

/** An empty refusal line (`data-testid` `testid`), an alert so that a screen reader reads a new message. */
export function fieldError(testid: string): HTMLDivElement {
  const e = document.createElement('div');
  e.className = 'field-error';
  e.dataset.testid = testid;
  e.setAttribute('role', 'alert');
  return e;
}

/**
 * Shows the scene in a panel's fields: `sync(scene)` now and on every change of the scene, the
 * refusal line `error` cleared first (a new scene leaves no refused value standing).
 */
export function followScene(reads: SceneReads, error: HTMLElement, sync: (scene: SceneJson) => void): void {
  reads.on('change', (scene) => {
    error.textContent = '';
    sync(scene);
  });
  sync(reads.getScene());
}
