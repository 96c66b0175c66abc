// A typed event emitter: each event name has one detail type, so a listener gets what the
// emitter sends (no `unknown` to cast). A listener that throws is reported and the others run.
export class Emitter<Events extends object> {
  private readonly listeners = new Map<keyof Events, Set<(detail: never) => void>>();

  /** Subscribes to `event`; returns the unsubscribe function. */
  on<K extends keyof Events>(event: K, fn: (detail: Events[K]) => void): () => void {
    let set = this.listeners.get(event);
    if (!set) {
      set = new Set();
      this.listeners.set(event, set);
    }
    set.add(fn);
    return () => set.delete(fn);
  }

  emit<K extends keyof Events>(event: K, detail: Events[K]): void {
    for (const fn of this.listeners.get(event) ?? []) {
      try {
        (fn as (d: Events[K]) => void)(detail);
      } catch (e) {
        console.warn(`a '${String(event)}' listener failed`, e);
      }
    }
  }
}
