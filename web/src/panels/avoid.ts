// Collision-free gliding in the panel (docs/avoid.md): *avoid collisions* with its clearance in
// the tool folder, and the obstacles folder (glide and motion) that adds a sphere or a box
// where the key poses are, edits one's size (obstacle-size.ts) and deletes one. Each change is one named command; a value the solver
// refuses is said in its words (naming the field) and not kept: the controls go back to the
// scene's values and the motion drawn stays the last good one.
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import type { AvoidIntents } from '../app/avoid-intents';
import type { SceneReads } from '../app/ports';
import { type ObstacleKind, type Region, obstacleKind } from '../scene/avoid';
import { obstacleName } from '../scene/commands';
import { SOLVER } from '../scene/solver';
import type { SceneJson } from '../scene/types';
import { describe } from './help';
import { ObstacleSizeEditor } from './obstacle-size';
import { testId } from './panel';
import './avoid.css';
import { fieldError, followScene } from './field-error';

/** The tool folder's *avoid collisions* and clearance, with the line that says why a value was refused. */
export class AvoidControls {
  readonly error: HTMLElement;
  private readonly params = { avoid: false, clearance: SOLVER.default_clearance, tilt: false };
  private readonly controllers: Controller[];

  constructor(
    folder: GUI,
    private readonly reads: SceneReads,
    private readonly edits: Pick<AvoidIntents, 'setAvoid' | 'setAvoidKeys'>,
  ) {
    const toggle = testId(folder.add(this.params, 'avoid').name('avoid collisions'), 'avoid');
    // A key rule ticked while avoid is off is taken with the tick.
    toggle.onFinishChange(
      (on: boolean) =>
        void this.apply(() => this.edits.setAvoid(on ? this.params.clearance : null, on && this.params.tilt ? 'tilt' : undefined)),
    );
    const clearance = testId(folder.add(this.params, 'clearance').name('clearance'), 'clearance');
    // A clearance typed while avoid is off waits for the toggle.
    clearance.onFinishChange((c: number) => {
      if (this.params.avoid) void this.apply(() => this.edits.setAvoid(c));
    });
    // The key rule (docs/avoid.md, `avoid.keys`): shown beside the clearance, taken while avoid is on.
    const tilt = testId(folder.add(this.params, 'tilt').name('key poses may tilt'), 'avoid-keys');
    tilt.onFinishChange((on: boolean) => {
      if (this.params.avoid) void this.apply(() => this.edits.setAvoidKeys(on ? 'tilt' : 'keep'));
    });
    this.controllers = [toggle, clearance, tilt];
    this.error = fieldError('avoid-error');
    folder.$children.append(this.error);
    followScene(reads, this.error, (scene) => this.sync(scene));
  }

  /** The scene's values (a clearance typed while avoid is off stays). */
  private sync(scene: SceneJson): void {
    this.params.avoid = scene.avoid !== undefined;
    if (scene.avoid) {
      this.params.clearance = scene.avoid.clearance ?? SOLVER.default_clearance;
      this.params.tilt = scene.avoid.keys === 'tilt';
    }
    for (const c of this.controllers) c.updateDisplay();
  }

  private async apply(edit: () => Promise<void>): Promise<void> {
    try {
      await edit();
    } catch (e) {
      this.sync(this.reads.getScene());
      this.error.textContent = `${e instanceof Error ? e.message : String(e)}; the value was not taken`;
    }
  }
}

/** The obstacles folder: add a sphere or a box, edit one's size, delete one (shown in glide and motion mode). */
export class ObstaclesPanel {
  private readonly list: HTMLElement;
  private shown = '';

  constructor(
    private readonly folder: GUI,
    reads: SceneReads,
    private readonly edits: Pick<AvoidIntents, 'addObstacle' | 'removeObstacle' | 'resizeObstacle'>,
    region: () => Region,
  ) {
    folder.domElement.dataset.testid = 'obstacles-panel';
    for (const kind of ['sphere', 'box'] as ObstacleKind[]) {
      testId(folder.add({ add: () => edits.addObstacle(kind, region()) }, 'add').name(`add a ${kind}`), `obstacle-add-${kind}`);
    }
    this.list = document.createElement('div');
    this.list.className = 'obstacle-list';
    folder.$children.append(this.list);
    new ObstacleSizeEditor(folder, reads, edits);
    reads.on('change', (scene) => this.sync(scene));
    this.sync(reads.getScene());
  }

  private sync(scene: SceneJson): void {
    this.folder.show(scene.mode === 'glide' || scene.mode === 'motion');
    const kinds = (scene.obstacles ?? []).map(obstacleKind);
    const key = kinds.join();
    if (key === this.shown) return;
    this.shown = key;
    this.list.replaceChildren(
      ...kinds.map((kind, i) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'obstacle-delete';
        b.textContent = `delete ${obstacleName(i, kind)}`;
        b.dataset.testid = `obstacle-delete-${i}`;
        describe(b, 'Remove this obstacle from the scene (drag an obstacle in the view to move it)');
        b.addEventListener('click', () => this.edits.removeObstacle(i));
        return b;
      }),
    );
  }
}
