import { describe, expect, it } from 'vitest';
import { embedSnippet, encodeScene, localStore, parseHash, sceneHash, shareLink } from './share';
import { defaultScene, toScene } from './state';

describe('the scene in the URL', () => {
  it('round-trips exactly, numbers and all', () => {
    const s = toScene(defaultScene());
    s.contacts![0].angle = 0.1 + 0.2; // 0.30000000000000004
    s.name = 'Fräsbahn «wave»';
    const req = parseHash(sceneHash(s));
    expect(req.kind).toBe('scene');
    expect(JSON.parse((req as { text: string }).text)).toEqual(s);
    expect(encodeScene(s)).toMatch(/^[A-Za-z0-9_-]+$/);
  });

  it('reads hand-written JSON links and example links; refuses garbage with a reason', () => {
    expect(parseHash(`#scene=${encodeURIComponent('{"mode":"curve"}')}`)).toEqual({ kind: 'scene', text: '{"mode":"curve"}' });
    expect(parseHash('#example=cutter-hypar')).toEqual({ kind: 'example', name: 'cutter-hypar' });
    expect(parseHash('')).toEqual({ kind: 'none' });
    expect(parseHash('#other=1')).toEqual({ kind: 'none' });
    expect(parseHash('#scene=%%%')).toMatchObject({ kind: 'bad' });
    // Regression: URLSearchParams turned the `+` of `1e+5` into a space.
    expect(parseHash('#scene={"tolerance":1e+5}')).toEqual({ kind: 'scene', text: '{"tolerance":1e+5}' });
    expect(parseHash(`#scene=${encodeURIComponent('{"tolerance":1e+5}')}`)).toEqual({ kind: 'scene', text: '{"tolerance":1e+5}' });
    expect(parseHash('#scene=/w')).toMatchObject({ kind: 'bad' }); // not UTF-8
  });

  it('builds the link and an iframe for embedding', () => {
    const s = toScene(defaultScene());
    const link = shareLink('https://example.org/glide/', s);
    expect(link.startsWith('https://example.org/glide/#scene=')).toBe(true);
    const snippet = embedSnippet('https://example.org/glide/', s);
    expect(snippet).toContain('src="https://example.org/glide/?embed=1#scene=');
    expect(snippet).toMatch(/^<iframe .*><\/iframe>$/);
  });

  it('local storage that refuses or is missing loses nothing and throws nothing', () => {
    const refusing = localStore(
      () =>
        ({
          getItem: () => {
            throw new Error('denied');
          },
          setItem: () => {
            throw new Error('full');
          },
        }) as unknown as Storage,
    );
    expect(refusing.load()).toBeNull();
    expect(() => refusing.save('x')).not.toThrow();
    expect(localStore(() => null).load()).toBeNull();
    const map = new Map<string, string>();
    const store = localStore(
      () => ({ getItem: (k: string) => map.get(k) ?? null, setItem: (k: string, v: string) => map.set(k, v) }) as unknown as Storage,
    );
    store.save('{"a":1}');
    expect(store.load()).toBe('{"a":1}');
  });
});
