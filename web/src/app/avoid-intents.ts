// The edits of collision-free gliding (docs/avoid.md) that the tool panel, the obstacle list and
// the pointer make: avoid on or off with its clearance (checked by the solver first: a refused
// value rejects with its message, naming the field, and the scene stays as it was), obstacles
// added, dragged (one history step per drag), resized (checked by the solver first, as avoid is)
// and deleted.
import * as commands from '../scene/commands';
import { type KeyRule, type ObstacleKind, type ObstacleSize, type Region, obstacleIn, obstacleKind } from '../scene/avoid';
import { toScene } from '../scene/state';
import type { Vec3 } from '../scene/types';
import { SolverError } from '../worker/client';
import type { CommitOptions } from './events';
import type { IntentParts } from './key-intents';

export class AvoidIntents {
  constructor(private readonly p: Pick<IntentParts, 'store' | 'service' | 'work'>) {}

  /** Avoid collisions keeping `clearance` (with the key rule `keys`, where given), or not (`null`); rejects with the solver's message. */
  setAvoid(clearance: number | null, keys?: KeyRule): Promise<void> {
    return this.checked(() => commands.setAvoid(clearance, keys));
  }

  /** The key poses may tilt (`tilt`) or are kept (`keep`); rejects with the solver's message. */
  setAvoidKeys(keys: KeyRule): Promise<void> {
    return this.checked(() => commands.setAvoidKeys(keys));
  }

  /**
   * Obstacle `i` of `size` (`what` names the field typed): one history step; a size the solver
   * refuses rejects with its message, naming the field, and the scene stays as it was.
   */
  resizeObstacle(i: number, size: ObstacleSize, what: string): Promise<void> {
    return this.checked(() => {
      const o = this.p.store.state.obstacles?.[i];
      if (!o) throw new Error(`there is no obstacle ${i + 1}`);
      return commands.resizeObstacle(i, obstacleKind(o), size, what);
    });
  }

  /** Runs the command once the solver has checked the scene it makes; rejects with its refusal. */
  private checked(command: () => commands.Command): Promise<void> {
    const { store, service, work } = this.p;
    return work.track(
      (async () => {
        const c = command();
        const { error } = await service.request('validate', { scene: toScene(c.apply(store.state)) });
        if (error) throw new SolverError(error);
        store.edit(c);
      })(),
    );
  }

  /** A new obstacle of `kind` in the middle of `region` (where the key poses are). */
  addObstacle(kind: ObstacleKind, region: Region): void {
    const { store } = this.p;
    store.edit(commands.addObstacle(obstacleIn(kind, region), store.state.obstacles?.length ?? 0));
  }

  /** Obstacle `i` to `center`: a drag's steps (`group: 'gesture'`) are one history step until `dragEnd`. */
  moveObstacle(i: number, center: Vec3, opts: CommitOptions = {}): void {
    const { store } = this.p;
    const o = store.state.obstacles?.[i];
    if (!o) return;
    store.edit(commands.moveObstacle(i, obstacleKind(o), center), opts);
  }

  /** The end of an obstacle's drag: the next is another step; the scene saved at once. */
  dragEnd(): void {
    const { store } = this.p;
    store.endGesture();
    store.persist(store.getScene(), true);
  }

  removeObstacle(i: number): void {
    const { store } = this.p;
    const o = store.state.obstacles?.[i];
    if (o) store.edit(commands.removeObstacle(i, obstacleKind(o)));
  }
}
