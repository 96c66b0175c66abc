// The worker's queue: requests run in arrival order, except that a request on a channel is
// dropped when a later request on the same channel is already waiting (latest wins).

export interface Queued {
  id: number;
  channel?: string;
}

/**
 * Takes the next request to run off `pending` (mutated) and returns it with the requests it
 * made obsolete along the way; `next` is undefined when nothing is left.
 */
export function takeNext<T extends Queued>(pending: T[]): { next: T | undefined; dropped: T[] } {
  const dropped: T[] = [];
  while (pending.length > 0) {
    const head = pending.shift()!;
    const overtaken = head.channel !== undefined && pending.some((r) => r.channel === head.channel);
    if (overtaken) dropped.push(head);
    else return { next: head, dropped };
  }
  return { next: undefined, dropped };
}
