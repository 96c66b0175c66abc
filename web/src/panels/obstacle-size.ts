// An obstacle's size in the obstacles folder (docs/avoid.md, "In the app"): choose one of the
// scene's obstacles, then type a sphere's radius or a box's corners. Each typed value is one
// named command, checked by the solver first: one it refuses (a radius <= 0, min > max) is said
// in its words under the fields, naming the field, and the fields go back to the scene's values.
import type GUI from 'lil-gui';
import type { NumberController } from 'lil-gui';
import type { AvoidIntents } from '../app/avoid-intents';
import type { SceneReads } from '../app/ports';
import { type ObstacleSize, obstacleKind, obstacleSize } from '../scene/avoid';
import { obstacleName } from '../scene/commands';
import type { SceneJson, Vec3 } from '../scene/types';
import { describeControl } from './help';
import { testId } from './panel';
import { fieldError, followScene } from './field-error';

const AXES = ['x', 'y', 'z'] as const;
const CORNERS = ['min', 'max'] as const;

type Field = 'radius' | `${(typeof CORNERS)[number]}-${(typeof AXES)[number]}`;

export class ObstacleSizeEditor {
  /** The obstacle edited, by its index in the scene's list. */
  private index = 0;
  private count = 0;
  private readonly params: Record<Field, number> = {
    radius: 0,
    'min-x': 0,
    'min-y': 0,
    'min-z': 0,
    'max-x': 0,
    'max-y': 0,
    'max-z': 0,
  };
  private readonly row = document.createElement('label');
  private readonly choice = document.createElement('select');
  private readonly fields = new Map<Field, NumberController>();
  readonly error = fieldError('obstacle-error');

  constructor(
    folder: GUI,
    private readonly reads: SceneReads,
    private readonly edits: Pick<AvoidIntents, 'resizeObstacle'>,
  ) {
    this.row.className = 'obstacle-edit';
    const name = document.createElement('span');
    name.textContent = 'size of';
    this.choice.dataset.testid = 'obstacle-edit';
    this.choice.setAttribute('aria-label', 'the obstacle whose size is edited');
    describeControl(this.choice, 'obstacle-edit');
    this.choice.addEventListener('change', () => {
      this.index = Number(this.choice.value);
      this.error.textContent = '';
      this.sync(this.reads.getScene());
    });
    this.row.append(name, this.choice);
    folder.$children.append(this.row);
    const add = (field: Field, label: string) => {
      const c = testId(folder.add(this.params, field).name(label), `obstacle-${field}`) as NumberController;
      c.onFinishChange(() => void this.apply(field));
      this.fields.set(field, c);
    };
    add('radius', 'radius');
    for (const corner of CORNERS) for (const axis of AXES) add(`${corner}-${axis}`, `${corner} ${axis}`);
    folder.$children.append(this.error);
    followScene(reads, this.error, (scene) => this.sync(scene));
  }

  /** The scene's values of the obstacle edited (a new obstacle is the one edited). */
  private sync(scene: SceneJson): void {
    const obstacles = scene.obstacles ?? [];
    if (obstacles.length > this.count) this.index = obstacles.length - 1;
    this.count = obstacles.length;
    this.index = Math.min(this.index, Math.max(0, obstacles.length - 1));
    const names = obstacles.map((o, i) => obstacleName(i, obstacleKind(o)));
    if ([...this.choice.options].map((o) => o.textContent).join('\n') !== names.join('\n')) {
      this.choice.replaceChildren(
        ...names.map((n, i) => {
          const o = document.createElement('option');
          o.value = String(i);
          o.textContent = n;
          return o;
        }),
      );
    }
    this.choice.value = String(this.index);
    const o = obstacles[this.index];
    this.row.hidden = !o;
    const size = o ? obstacleSize(o) : null;
    for (const [field, c] of this.fields) {
      const shown = size !== null && (field === 'radius') === 'radius' in size;
      c.show(shown);
      if (!size || !shown) continue;
      if ('radius' in size) this.params.radius = size.radius;
      else {
        const [corner, axis] = field.split('-') as [(typeof CORNERS)[number], (typeof AXES)[number]];
        this.params[field] = size[corner][AXES.indexOf(axis)];
      }
      c.updateDisplay();
    }
  }

  /** The size with `field` as typed, the rest as the scene has it. */
  private typed(field: Field): ObstacleSize | null {
    const o = this.reads.state.obstacles?.[this.index];
    if (!o) return null;
    const size = obstacleSize(o);
    if ('radius' in size) return { radius: this.params.radius };
    const corner = (c: (typeof CORNERS)[number]) => AXES.map((a) => this.params[`${c}-${a}`]) as Vec3;
    return field === 'radius' ? size : { min: corner('min'), max: corner('max') };
  }

  private async apply(field: Field): Promise<void> {
    const size = this.typed(field);
    if (!size) return;
    this.error.textContent = '';
    try {
      await this.edits.resizeObstacle(this.index, size, field.replace('-', ' '));
    } catch (e) {
      this.sync(this.reads.getScene());
      this.error.textContent = `${e instanceof Error ? e.message : String(e)}; the value was not taken`;
    }
  }
}
