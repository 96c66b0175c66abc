import { describe, expect, it, vi } from 'vitest';
import { Emitter } from './events';

describe('Emitter', () => {
  it('hands each listener its event’s detail, until unsubscribed; a failing listener does not stop the others', () => {
    const e = new Emitter<{ a: number; b: string }>();
    const got: unknown[] = [];
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    e.on('a', () => {
      throw new Error('boom');
    });
    const off = e.on('a', (n) => got.push(n));
    e.on('b', (s) => got.push(s));
    e.emit('a', 1);
    e.emit('b', 'x');
    off();
    e.emit('a', 2);
    expect(got).toEqual([1, 'x']);
    expect(warn).toHaveBeenCalledTimes(2);
    warn.mockRestore();
  });
});
