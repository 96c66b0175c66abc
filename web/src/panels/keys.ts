// The key poses folder: the key entries as a list (click or arrow keys select, Delete removes),
// buttons to add and delete, and the selected entry's values as sliders: its contact point on
// the fixed surface, its angle about the common normal and its contact point on the moving
// surface (glide), its position and orientation (motion), its parameters (curve).
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import * as THREE from 'three';
import type { KeyEdits, SceneReads, Selection, SurfaceLookup } from '../app/ports';
import { listKey } from '../interact/keymap';
import { keys as keysOf, minKeys } from '../scene/edits';
import { SOLVER } from '../scene/solver';
import type { SceneState } from '../scene/state';
import type { ContactPoseJson, DomainJson, ParamRangeJson, PoseJson, Vec2 } from '../scene/types';
import { presetName } from '../scene/user-surface';
import { KEY_WORDS } from '../scene/words';
import { testId } from './panel';
import { fieldError } from './field-error';

const DEG = 180 / Math.PI;

/** A slider's value on its step's grid from zero (lil-gui snaps from the slider's minimum). */
const onGrid = (x: number, step = 0.001) => Number((Math.round(x / step) * step).toFixed(9));

const HELP: Record<SceneState['mode'], string> = {
  glide:
    'Drag a contact point over the surface. Turn a key pose with its ring, shift-drag or the wheel over it. Double-click the surface to add one; Delete removes the selected one.',
  motion: 'Click a key pose, then move or turn it with the gizmo (T: move, R: turn). Double-click adds a pose after the selected one.',
  curve: 'Drag a point over the surface. Double-click the surface to add one; Delete removes the selected one.',
};

function fmt(x: number, digits = 2): string {
  const s = x.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s.replace('-', '−');
}

function describe(s: SceneState, i: number): string {
  if (s.mode === 'glide') {
    const c = s.contacts![i];
    return `(${fmt(c.fixed_uv[0])}, ${fmt(c.fixed_uv[1])}) · θ ${fmt(c.angle * DEG, 0)}°`;
  }
  if (s.mode === 'curve') {
    const p = s.points![i];
    return `(${fmt(p[0])}, ${fmt(p[1])})`;
  }
  const p = s.poses![i];
  return `at (${fmt(p.t[0], 1)}, ${fmt(p.t[1], 1)}, ${fmt(p.t[2], 1)})`;
}

function range(r: ParamRangeJson, centred = false): [number, number] {
  if (r.kind === 'periodic') return centred ? [-r.period / 2, r.period / 2] : [0, r.period];
  // Everything the solver accepts: up to its pole margin from an open end.
  const inset = r.open ? SOLVER.pole_margin : 0;
  return [r.min + inset, r.max - inset];
}

/**
 * A periodic parameter shown in [0, period), or centred in [-period/2, period/2) (a torus'
 * latitude: 0 on the outer equator, negative below).
 */
function shown(x: number, r: ParamRangeJson, centred = false): number {
  if (r.kind !== 'periodic') return x;
  const off = centred ? r.period / 2 : 0;
  return x + off - Math.floor((x + off) / r.period) * r.period - off;
}

export class KeysPanel {
  private readonly list: HTMLOListElement;
  private readonly error: HTMLElement;
  private readonly help: HTMLElement;
  private readonly addButton: HTMLButtonElement;
  private readonly deleteButton: HTMLButtonElement;
  private editor: GUI | null = null;
  private editorKey = '';
  private readonly values = { u: 0, v: 0, angle: 0, mu: 0, mv: 0, tx: 0, ty: 0, tz: 0, rx: 0, ry: 0, rz: 0 };
  private controllers: Controller[] = [];
  private fixedDomain: DomainJson | null = null;
  private movingDomain: DomainJson | null = null;
  private errorTimer = 0;

  constructor(
    private readonly folder: GUI,
    private readonly scene: SceneReads & Selection,
    private readonly keys: KeyEdits,
    private readonly surfaces: SurfaceLookup,
  ) {
    const box = document.createElement('div');
    box.className = 'keys';
    this.help = document.createElement('p');
    this.help.className = 'keys-help';
    this.list = document.createElement('ol');
    this.list.className = 'key-list';
    this.list.tabIndex = 0;
    this.list.setAttribute('role', 'listbox');
    this.list.setAttribute('aria-label', 'key poses');
    this.list.dataset.testid = 'key-list';
    this.list.addEventListener('keydown', (e) => this.onKey(e));
    const buttons = document.createElement('div');
    buttons.className = 'key-buttons';
    this.addButton = this.button('+ add after selected', 'add-key', () => void keys.addKeyAfter());
    this.deleteButton = this.button('delete selected', 'delete-key', () => keys.deleteKey());
    buttons.append(this.addButton, this.deleteButton);
    this.error = fieldError('key-error');
    box.append(this.help, this.list, buttons, this.error);
    folder.$children.append(box);

    scene.on('change', () => this.render());
    scene.on('select', () => this.render());
    scene.on('edit-error', (m) => this.showError(String(m)));
    this.render();
  }

  private button(text: string, id: string, fn: () => void): HTMLButtonElement {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.dataset.testid = id;
    b.addEventListener('click', fn);
    return b;
  }

  private showError(message: string): void {
    this.error.textContent = message;
    clearTimeout(this.errorTimer);
    this.errorTimer = window.setTimeout(() => (this.error.textContent = ''), 6000);
  }

  private onKey(e: KeyboardEvent): void {
    if (!listKey(e, keysOf(this.scene.state).length, this.scene, this.keys)) return;
    e.preventDefault();
    e.stopPropagation();
  }

  private render(): void {
    const s = this.scene.state;
    const list = keysOf(s);
    const sel = this.scene.selected;
    this.help.textContent = HELP[s.mode];
    // The same entries as before (a drag step): change only what they show.
    const items = [...this.list.children] as HTMLLIElement[];
    if (items.length === list.length) {
      items.forEach((li, i) => {
        const text = li.lastElementChild as HTMLElement;
        const d = describe(s, i);
        if (text.textContent !== d) text.textContent = d;
        const on = String(i === sel);
        if (li.getAttribute('aria-selected') !== on) li.setAttribute('aria-selected', on);
      });
    } else {
      this.list.replaceChildren(
        ...list.map((_, i) => {
          const li = document.createElement('li');
          li.setAttribute('role', 'option');
          li.id = `key-item-${i}`;
          li.dataset.testid = 'key-item';
          li.setAttribute('aria-selected', String(i === sel));
          const num = document.createElement('span');
          num.className = 'num';
          num.textContent = String(i + 1);
          const text = document.createElement('span');
          text.textContent = describe(s, i);
          li.append(num, text);
          li.addEventListener('click', () => {
            this.scene.select(i);
            this.list.focus();
          });
          return li;
        }),
      );
    }
    if (sel !== null) this.list.setAttribute('aria-activedescendant', `key-item-${sel}`);
    else this.list.removeAttribute('aria-activedescendant');
    this.deleteButton.disabled = sel === null || list.length <= minKeys(s);
    const words = KEY_WORDS[s.mode];
    this.addButton.textContent = sel === null ? '+ add at the end' : '+ add after selected';
    this.list.setAttribute('aria-label', words.many);
    this.folder.title(`${words.many} (${list.length})`);
    void this.renderEditor();
  }

  /** The selected entry's sliders; rebuilt when the selection, mode or surfaces change. */
  private async renderEditor(): Promise<void> {
    const s = this.scene.state;
    const i = this.scene.selected;
    const key = JSON.stringify([i, s.mode, s.fixed, s.mode === 'glide' ? s.moving : null]);
    if (key !== this.editorKey) {
      this.editorKey = key;
      this.editor?.destroy();
      this.editor = null;
      this.controllers = [];
      if (i === null) return;
      [this.fixedDomain, this.movingDomain] = await Promise.all([
        this.surfaces.surfaceInfo(s.fixed).then((x) => x.domain),
        s.mode === 'glide' && s.moving ? this.surfaces.surfaceInfo(s.moving).then((x) => x.domain) : Promise.resolve(null),
      ]);
      if (key !== this.editorKey) return;
      this.build(s, i);
    }
    this.fill();
  }

  private build(s: SceneState, i: number): void {
    const ed = this.folder.addFolder(`${KEY_WORDS[s.mode].one} ${i + 1}`);
    ed.domElement.dataset.testid = 'key-editor';
    this.editor = ed;
    const v = this.values;
    const live = { persist: false, group: 'gesture' } as const;
    const done = () => this.keys.dragEnd();
    const add = (c: Controller, id: string, fn: () => void, decimals = 3) => {
      testId(c, id).onChange(fn).onFinishChange(done);
      (c as Controller & { decimals(d: number): Controller }).decimals(decimals);
      this.controllers.push(c);
    };
    const fd = this.fixedDomain!;
    if (s.mode === 'glide' || s.mode === 'curve') {
      const move = () => this.keys.moveKey(this.scene.selected!, [onGrid(v.u), onGrid(v.v)], live);
      add(ed.add(v, 'u', ...range(fd.u), 0.001).name(s.mode === 'glide' ? 'contact u' : 'u'), 'key-u', move);
      add(ed.add(v, 'v', ...range(fd.v), 0.001).name(s.mode === 'glide' ? 'contact v' : 'v'), 'key-v', move);
    }
    if (s.mode === 'glide') {
      add(
        ed.add(v, 'angle', -360, 360, 0.5).name('angle θ (°)'),
        'key-angle',
        () => this.keys.turnKey(this.scene.selected!, v.angle / DEG, live),
        1,
      );
      const md = this.movingDomain!;
      const moving = () => this.keys.setMovingContact(this.scene.selected!, [onGrid(v.mu), onGrid(v.mv)] as Vec2, live);
      const cutter = presetName(s.moving) === 'cutter' || presetName(s.moving) === 'torus';
      add(ed.add(v, 'mu', ...range(md.u), 0.001).name(cutter ? 'tool: round the axis u′' : 'moving u′'), 'key-moving-u', moving);
      add(ed.add(v, 'mv', ...range(md.v, true), 0.001).name(cutter ? 'tool: contact latitude v′' : 'moving v′'), 'key-moving-v', moving);
    }
    if (s.mode === 'motion') {
      const pose = () => {
        const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(v.rx / DEG, v.ry / DEG, v.rz / DEG, 'XYZ'));
        const p: PoseJson = { q: [q.w, q.x, q.y, q.z], t: [v.tx, v.ty, v.tz] };
        this.keys.setKeyPose(this.scene.selected!, p, live);
      };
      for (const k of ['tx', 'ty', 'tz'] as const) add(ed.add(v, k, -10, 10, 0.01).name(`position ${k[1]}`), `key-${k}`, pose, 2);
      for (const k of ['rx', 'ry', 'rz'] as const) add(ed.add(v, k, -180, 180, 0.5).name(`turn about ${k[1]} (°)`), `key-${k}`, pose, 1);
    }
  }

  /** The selected entry's values into the sliders (without reporting changes). */
  private fill(): void {
    const s = this.scene.state;
    const i = this.scene.selected;
    if (i === null || !this.editor) return;
    const v = this.values;
    const fd = this.fixedDomain;
    if (s.mode === 'glide') {
      const c: ContactPoseJson | undefined = s.contacts?.[i];
      if (!c || !fd) return;
      v.u = shown(c.fixed_uv[0], fd.u);
      v.v = shown(c.fixed_uv[1], fd.v);
      v.angle = c.angle * DEG;
      const md = this.movingDomain;
      v.mu = md ? shown(c.moving_uv[0], md.u) : c.moving_uv[0];
      v.mv = md ? shown(c.moving_uv[1], md.v, true) : c.moving_uv[1];
    } else if (s.mode === 'curve') {
      const p = s.points?.[i];
      if (!p || !fd) return;
      v.u = shown(p[0], fd.u);
      v.v = shown(p[1], fd.v);
    } else {
      const p = s.poses?.[i];
      if (!p) return;
      [v.tx, v.ty, v.tz] = p.t;
      const e = new THREE.Euler().setFromQuaternion(new THREE.Quaternion(p.q[1], p.q[2], p.q[3], p.q[0]).normalize(), 'XYZ');
      v.rx = e.x * DEG;
      v.ry = e.y * DEG;
      v.rz = e.z * DEG;
    }
    this.editor.title(`${KEY_WORDS[s.mode].one} ${i + 1}`);
    for (const c of this.controllers) c.updateDisplay();
  }
}
