// The view folder: which subdivision level's computed poses are drawn faint (the paper's
// Fig. 10 a-d), and which of the drawings are shown.
import type GUI from 'lil-gui';
import type { App } from '../app';
import type { Viewport } from '../render/viewport';
import { testId } from './panel';

export class ViewPanel {
  private readonly values = { level: 0, faint: true, contactCurve: true, trajectories: true, inset: true };
  private readonly levelController;

  constructor(folder: GUI, app: App, view: Viewport, opts: { inset: boolean }) {
    const v = this.values;
    v.inset = opts.inset;
    view.setOptions({ inset: v.inset });
    this.levelController = testId(folder.add(v, 'level', 0, app.state.steps, 1).name('level shown'), 'level');
    this.levelController.onChange((l: number) => app.setViewLevel(l));
    testId(folder.add(v, 'faint').name('computed poses'), 'show-faint').onChange((on: boolean) => view.setOptions({ faint: on }));
    testId(folder.add(v, 'contactCurve').name('contact curve'), 'show-curve').onChange((on: boolean) =>
      view.setOptions({ contactCurve: on }),
    );
    testId(folder.add(v, 'trajectories').name('paths (tool centre, features)'), 'show-paths').onChange((on: boolean) =>
      view.setOptions({ trajectories: on }),
    );
    testId(folder.add(v, 'inset').name('moving-surface inset'), 'show-inset').onChange((on: boolean) => {
      view.setOptions({ inset: on });
      document.body.classList.toggle('inset-off', !on);
    });
    testId(folder.add({ frame: () => view.frameAll() }, 'frame').name('frame the scene'), 'frame-all');
    document.body.classList.toggle('inset-off', !v.inset);
    const sync = () => {
      this.levelController.max(app.state.steps);
      v.level = app.shownLevel;
      this.levelController.updateDisplay();
    };
    app.on('change', sync);
    app.on('level', sync);
    app.on('solved', sync);
    sync();
  }
}
