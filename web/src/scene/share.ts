// The scene in the URL and in local storage: a link reopens the scene exactly, a reload or a
// visit later restores it. The hash holds `scene=` and the scene document as base64url of its
// JSON text (or, for hand-written links, the JSON itself, URI-encoded); `example=NAME` opens
// one of the solver's example scenes.
import type { SceneJson } from './types';

export const HASH_KEY = 'scene';
export const EXAMPLE_KEY = 'example';
export const STORAGE_KEY = 'gliding-motion-designer:scene';

function toBase64Url(bytes: Uint8Array): string {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/');
  const bin = atob(b64 + '='.repeat((4 - (b64.length % 4)) % 4));
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

/** The scene as the hash's value (base64url of its JSON: JSON numbers round-trip exactly). */
export function encodeScene(scene: SceneJson): string {
  return toBase64Url(new TextEncoder().encode(JSON.stringify(scene)));
}

/** What a location hash asks for. */
export type HashRequest =
  | { kind: 'none' }
  | { kind: 'scene'; text: string }
  | { kind: 'example'; name: string }
  | { kind: 'bad'; error: string };

/** `key=value&...` with percent-decoding only: unlike URLSearchParams, `+` stays `+` (as in `1e+5`). */
function hashParams(body: string): Map<string, string> {
  const out = new Map<string, string>();
  for (const part of body.split('&')) {
    const eq = part.indexOf('=');
    const key = eq < 0 ? part : part.slice(0, eq);
    const raw = eq < 0 ? '' : part.slice(eq + 1);
    let value = raw;
    try {
      value = decodeURIComponent(raw);
    } catch {
      // Not percent-encoded text: the readers below say why it is unusable.
    }
    if (!out.has(key)) out.set(key, value);
  }
  return out;
}

/** Reads a location hash (`#scene=...` or `#example=NAME`); the scene text is not validated here. */
export function parseHash(hash: string): HashRequest {
  const body = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!body) return { kind: 'none' };
  const params = hashParams(body);
  const example = params.get(EXAMPLE_KEY);
  if (example) return { kind: 'example', name: example };
  const value = params.get(HASH_KEY);
  if (value === undefined) return { kind: 'none' };
  const trimmed = value.trim();
  if (trimmed.startsWith('{')) return { kind: 'scene', text: trimmed };
  try {
    return { kind: 'scene', text: new TextDecoder('utf-8', { fatal: true }).decode(fromBase64Url(trimmed)) };
  } catch {
    return { kind: 'bad', error: 'the link’s scene is not readable (it was cut short or changed)' };
  }
}

/** The hash for a scene. */
export function sceneHash(scene: SceneJson): string {
  return `#${HASH_KEY}=${encodeScene(scene)}`;
}

/** The app's address without query and hash (where the link and the embed point). */
export function appBase(loc: Pick<Location, 'origin' | 'pathname'>): string {
  return `${loc.origin}${loc.pathname}`;
}

/** A link that opens the app on this scene. */
export function shareLink(base: string, scene: SceneJson): string {
  return `${base}${sceneHash(scene)}`;
}

/** An iframe for a course page showing this scene with minimal controls. */
export function embedSnippet(base: string, scene: SceneJson, size = { width: 800, height: 500 }): string {
  const src = `${base}?embed=1${sceneHash(scene)}`;
  return (
    `<iframe src="${src}" width="${size.width}" height="${size.height}" ` +
    `style="border:0;max-width:100%" loading="lazy" allow="clipboard-write" ` +
    `title="Gliding Motion Designer"></iframe>`
  );
}

/** Local storage that may be missing or refuse (private windows, sandboxed frames). */
export interface SceneStore {
  load(): string | null;
  save(text: string): void;
}

export function localStore(storage: () => Storage | null = () => globalThis.localStorage ?? null): SceneStore {
  return {
    load: () => {
      try {
        return storage()?.getItem(STORAGE_KEY) ?? null;
      } catch {
        return null;
      }
    },
    save: (text) => {
      try {
        storage()?.setItem(STORAGE_KEY, text);
      } catch {
        // Full or refused: the URL still holds the scene.
      }
    },
  };
}
