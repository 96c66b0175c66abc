// The control panel (lil-gui): mode, fixed and moving presets, subdivision settings.
// It only reports what the user chose; the app decides what that does to the scene.
import GUI, { type Controller } from 'lil-gui';
import { PRESETS } from '../scene/presets';
import type { SceneState } from '../scene/state';
import { MODES, PRESET_NAMES, type Mode, type PresetName } from '../scene/types';

export interface PanelHandlers {
  mode(mode: Mode): void;
  fixed(preset: PresetName): void;
  moving(preset: PresetName): void;
  steps(steps: number): void;
  closed(closed: boolean): void;
}

const MODE_LABELS: Record<Mode, string> = {
  glide: 'gliding motion',
  motion: 'rigid-body motion',
  curve: 'curve on surface',
};

function options<T extends string>(names: readonly T[], label: (n: T) => string): Record<string, T> {
  return Object.fromEntries(names.map((n) => [label(n), n]));
}

function testId(c: Controller, id: string): Controller {
  c.domElement.dataset.testid = id;
  return c;
}

export class Panel {
  readonly gui: GUI;
  private readonly params: { mode: Mode; fixed: PresetName; moving: PresetName; steps: number; closed: boolean };
  private readonly movingController: Controller;

  constructor(container: HTMLElement, handlers: PanelHandlers, initial: SceneState) {
    this.gui = new GUI({ container, title: 'scene' });
    this.gui.domElement.dataset.testid = 'panel';
    this.params = {
      mode: initial.mode,
      fixed: initial.fixed.preset,
      moving: initial.moving?.preset ?? 'cutter',
      steps: initial.steps,
      closed: initial.closed,
    };
    testId(this.gui.add(this.params, 'mode', options(MODES, (m) => MODE_LABELS[m])).name('mode'), 'mode')
      .onChange((m: Mode) => handlers.mode(m));
    testId(
      this.gui.add(this.params, 'fixed', options(PRESET_NAMES, (n) => PRESETS[n].label)).name('fixed surface'),
      'fixed-preset',
    ).onChange((p: PresetName) => handlers.fixed(p));
    this.movingController = testId(
      this.gui.add(this.params, 'moving', options(PRESET_NAMES, (n) => PRESETS[n].label)).name('moving surface'),
      'moving-preset',
    ).onChange((p: PresetName) => handlers.moving(p));
    const solver = this.gui.addFolder('subdivision');
    testId(solver.add(this.params, 'steps', 0, 8, 1).name('steps S'), 'steps').onFinishChange((s: number) =>
      handlers.steps(s),
    );
    testId(solver.add(this.params, 'closed').name('closed'), 'closed').onChange((c: boolean) => handlers.closed(c));
    this.sync(initial);
  }

  /** Shows the state's values without reporting them as changes. */
  sync(s: SceneState): void {
    this.params.mode = s.mode;
    this.params.fixed = s.fixed.preset;
    if (s.moving) this.params.moving = s.moving.preset;
    this.params.steps = s.steps;
    this.params.closed = s.closed;
    this.movingController.show(s.mode === 'glide');
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
  }
}
