import { describe, expect, it } from 'vitest';
import { takeNext, type Queued } from './queue';

const ids = (rs: Queued[]) => rs.map((r) => r.id);

describe('worker queue (latest wins per channel)', () => {
  it('runs requests without a channel in arrival order, none dropped', () => {
    const q: Queued[] = [{ id: 1 }, { id: 2 }, { id: 3 }];
    expect(ids([takeNext(q).next!, takeNext(q).next!, takeNext(q).next!])).toEqual([1, 2, 3]);
    expect(takeNext(q)).toEqual({ next: undefined, dropped: [] });
  });

  it('drops a request when a later one on the same channel waits', () => {
    const q: Queued[] = [
      { id: 1, channel: 'solve' },
      { id: 2, channel: 'keys' },
      { id: 3, channel: 'solve' },
      { id: 4, channel: 'solve' },
    ];
    const first = takeNext(q);
    expect(first.next?.id).toBe(2);
    expect(ids(first.dropped)).toEqual([1]);
    const second = takeNext(q);
    expect(second.next?.id).toBe(4);
    expect(ids(second.dropped)).toEqual([3]);
    expect(q).toEqual([]);
  });

  it('keeps the only request of a channel and requests of other channels', () => {
    const q: Queued[] = [{ id: 1, channel: 'a' }, { id: 2 }, { id: 3, channel: 'b' }];
    const order: number[] = [];
    for (let r = takeNext(q); r.next; r = takeNext(q)) {
      expect(r.dropped).toEqual([]);
      order.push(r.next.id);
    }
    expect(order).toEqual([1, 2, 3]);
  });
});
