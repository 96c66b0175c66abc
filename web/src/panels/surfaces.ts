// The surface editors beneath the panel's surface menus (docs/surfaces.md, "In the app"; the
// presets' sliders: docs/guide.md, "Surface sizes"). A preset: a slider per parameter, names,
// defaults and ranges from the solver. A formula: its three expressions, its parameters (sliders),
// its u and v ranges and periodic flags, checked by the solver as one types, its message under the
// field it names while the last good surface stays. A B-spline / NURBS patch: its size, and the
// import of another as JSON (a file or pasted text), checked by the solver. Every change is a
// history step.
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import type { CommitOptions } from '../app/events';
import type { KeyEdits, SceneReads, SurfaceEdits } from '../app/ports';

/** What the surface editors read and edit: the scene, its surfaces, the end of a slider's gesture. */
export interface SurfaceEditorParts {
  scene: SceneReads;
  edits: SurfaceEdits;
  gestures: Pick<KeyEdits, 'dragEnd'>;
}
import { SOLVER } from '../scene/solver';
import { sameState, type SceneState } from '../scene/state';
import type { BSplineSurfaceJson, FormulaSurfaceJson, PresetSurfaceJson, SurfaceJson } from '../scene/types';
import { fieldBelow, paramRange, patchSurface } from '../scene/surface-input';
import type { Refusal } from '../worker/protocol';
import { isBSpline, isFormula } from '../scene/user-surface';
import { type Panel, testId } from './panel';
import { fieldError } from './field-error';

type Which = 'fixed' | 'moving';

/** A slider drag is one step; typing runs of one field within the history's run window are one step. */
const GESTURE: CommitOptions = { persist: false, group: 'gesture' };
const TYPING: CommitOptions = { group: 'run' };
/** How long typing pauses before the text goes to the solver. */
const TYPING_PAUSE_MS = 150;
const COORDINATES = ['x', 'y', 'z'] as const;

class SurfaceEditor {
  private folder: GUI | null = null;
  private shape = '';
  /** The surface on display (its JSON). */
  private shown: string | null = null;
  /** The surfaces this editor sent to the scene and not seen there yet (their JSON, in order): no news to it. */
  private issued: string[] = [];
  private serial = 0;
  private pending: Promise<void> = Promise.resolve();
  private typing: ReturnType<typeof setTimeout> | null = null;
  /** Error boxes by the field they stand under (`x`, `y`, `z`); `''`: the editor's own. */
  private readonly errors = new Map<string, HTMLElement>();

  constructor(
    private readonly parent: GUI,
    private readonly anchor: HTMLElement,
    private readonly app: SurfaceEditorParts,
    private readonly which: Which,
  ) {
    app.scene.on('change', () => this.sync(app.scene.state));
    this.sync(app.scene.state);
  }

  private surfaceOf(s: SceneState): SurfaceJson | undefined {
    if (this.which === 'fixed') return s.mode === 'motion' ? undefined : s.fixed;
    return s.mode === 'glide' ? s.moving : undefined;
  }

  /** What the editor's controls depend on: the kind, the preset, the formula's parameter names, the patch's size. */
  private shapeOf(x: SurfaceJson | undefined): string {
    if (!x) return '';
    if (isFormula(x)) return `formula:${Object.keys(x.params ?? {}).join(',')}`;
    if (isBSpline(x)) {
      const b = x.bspline;
      return `bspline:${b.degree}:${b.control.length}x${b.control[0]?.length}:${b.weights !== undefined}`;
    }
    return `preset:${x.preset}`;
  }

  private sync(s: SceneState): void {
    const x = this.surfaceOf(s);
    const key = x ? JSON.stringify(x) : '';
    if (key === this.shown) return;
    // This editor's own edit: what is being typed stays as it is.
    const own = this.issued.indexOf(key);
    if (x && this.shapeOf(x) === this.shape && own >= 0) {
      this.issued = this.issued.slice(own + 1);
      this.shown = key;
      return;
    }
    this.rebuild(x);
    this.shown = key;
  }

  private rebuild(x: SurfaceJson | undefined): void {
    this.folder?.destroy();
    this.folder = null;
    this.errors.clear();
    this.issued = [];
    this.shape = this.shapeOf(x);
    if (!x) return;
    const title = isFormula(x) ? 'formula' : isBSpline(x) ? 'B-spline patch' : 'size';
    const f = this.parent.addFolder(`${this.which} surface: ${title}`);
    f.domElement.dataset.testid = `${this.which}-surface-editor`;
    this.anchor.after(f.domElement);
    this.folder = f;
    if (isFormula(x)) this.buildFormula(f, structuredClone(x));
    else if (isBSpline(x)) this.buildPatch(f, x);
    else this.buildPreset(f, x);
    const general = fieldError(`${this.which}-surface-error`);
    f.$children.append(general);
    this.errors.set('', general);
    if (f.controllers.length === 0 && !isBSpline(x)) f.domElement.hidden = true;
  }

  private id(name: string): string {
    return `${this.which}-${name}`;
  }

  private buildPreset(f: GUI, x: PresetSurfaceJson): void {
    const facts = SOLVER.presets.find((p) => p.name === x.preset);
    const values: Record<string, number> = {};
    for (const p of facts?.params ?? []) {
      values[p.name] = x.params?.[p.name] ?? p.default;
      const c = testId(f.add(values, p.name, p.min, p.max).name(p.name), this.id(`param-${p.name}`));
      c.onChange(() => this.commit({ ...x, params: { ...values } }, `${x.preset} ${p.name}`, GESTURE));
      c.onFinishChange(() => this.finish());
    }
  }

  private buildFormula(f: GUI, d: FormulaSurfaceJson): void {
    d.params ??= {};
    d.periodic ??= [false, false];
    const { params, periodic } = d;
    const draft = () => structuredClone(d);
    for (const k of COORDINATES) {
      const c = testId(f.add(d.formula, k).name(`${k}(u, v)`), this.id(`formula-${k}`));
      c.onChange(() => this.later(() => this.commit(draft(), `formula ${k}`, TYPING)));
      this.errorUnder(c, k);
    }
    for (const name of Object.keys(params)) {
      const c = testId(f.add(params, name, ...paramRange(params[name])).name(`parameter ${name}`), this.id(`formula-param-${name}`));
      c.onChange(() => this.commit(draft(), `formula parameter ${name}`, GESTURE));
      c.onFinishChange(() => this.finish());
    }
    const added = { name: '' };
    testId(f.add(added, 'name').name('add parameter'), this.id('formula-add-param')).onFinishChange((name: string) => {
      const n = name.trim();
      if (!n || n in params) return;
      params[n] = 1;
      this.commit(draft(), `formula parameter ${n}`, {});
    });
    if (Object.keys(params).length > 0) {
      // A clone without the parameter goes to the solver: refused while an expression uses it.
      const removal = { name: '' };
      const c = testId(f.add(removal, 'name', ['', ...Object.keys(params)]).name('remove parameter'), this.id('formula-remove-param'));
      c.onChange((name: string) => {
        if (!name) return;
        removal.name = '';
        c.updateDisplay();
        const next = draft();
        delete next.params![name];
        this.commit(next, `remove formula parameter ${name}`, {});
      });
    }
    const ranges = { u0: d.u[0], u1: d.u[1], v0: d.v[0], v1: d.v[1] };
    for (const [key, label] of [
      ['u0', 'u from'],
      ['u1', 'u to'],
      ['v0', 'v from'],
      ['v1', 'v to'],
    ] as const) {
      testId(f.add(ranges, key).name(label), this.id(`formula-${key}`)).onFinishChange(() => {
        d.u = [ranges.u0, ranges.u1];
        d.v = [ranges.v0, ranges.v1];
        this.commit(draft(), `formula ${key[0]} range`, {});
      });
    }
    const flags = { u: periodic[0], v: periodic[1] };
    for (const k of ['u', 'v'] as const) {
      testId(f.add(flags, k).name(`periodic in ${k}`), this.id(`formula-periodic-${k}`)).onChange(() => {
        d.periodic = [flags.u, flags.v];
        this.commit(draft(), `formula periodic in ${k}`, {});
      });
    }
  }

  private buildPatch(f: GUI, x: BSplineSurfaceJson): void {
    const b = x.bspline;
    const box = document.createElement('div');
    box.className = 'share surface-import';
    const info = document.createElement('div');
    info.dataset.testid = this.id('bspline-info');
    const rows = b.control.length;
    const cols = b.control[0]?.length ?? 0;
    info.textContent = `degree ${b.degree[0]} × ${b.degree[1]}, ${rows} × ${cols} control points${b.weights ? ', weighted (NURBS)' : ''}`;
    const file = document.createElement('input');
    file.type = 'file';
    file.accept = '.json,application/json';
    file.className = 'hidden-file';
    file.dataset.testid = this.id('bspline-file');
    file.addEventListener('change', async () => {
      const picked = file.files?.[0];
      file.value = '';
      if (picked) this.importPatch(await picked.text(), picked.name);
    });
    const pasted = document.createElement('textarea');
    pasted.rows = 3;
    pasted.className = 'code';
    pasted.placeholder = 'or paste a patch here: {"bspline": {"degree": [3, 3], "knots_u": [...], ...}}';
    pasted.dataset.testid = this.id('bspline-text');
    pasted.setAttribute('aria-label', `B-spline patch (JSON) for the ${this.which} surface`);
    const row = document.createElement('div');
    row.className = 'share-row';
    const button = (text: string, testid: string, fn: () => void) => {
      const el = document.createElement('button');
      el.type = 'button';
      el.textContent = text;
      el.dataset.testid = this.id(testid);
      el.addEventListener('click', fn);
      return el;
    };
    row.append(
      button('import patch file…', 'bspline-import-file', () => file.click()),
      button('use pasted patch', 'bspline-apply', () => this.importPatch(pasted.value, 'the pasted patch')),
      file,
    );
    box.append(info, row, pasted);
    f.$children.append(box);
  }

  private importPatch(text: string, source: string): void {
    let surface: SurfaceJson;
    try {
      surface = patchSurface(text);
    } catch (e) {
      this.showError(`${source} is not JSON: ${(e as Error).message}`);
      return;
    }
    this.commit(surface, 'import a B-spline patch', {});
  }

  private errorUnder(c: Controller, field: string): void {
    const e = fieldError(this.id(`formula-${field}-error`));
    c.domElement.after(e);
    this.errors.set(field, e);
  }

  /** The solver's message under the field it names (or the editor's own box), the others cleared. */
  /** The solver's refusal under the field it names (a formula's coordinate), else under the editor; a text of the editor's own under the editor. */
  private showError(why: Refusal | string | null): void {
    for (const e of this.errors.values()) e.textContent = '';
    if (!why) return;
    const field = typeof why === 'string' ? null : fieldBelow(why.path, this.which);
    const coordinate = field?.startsWith('formula.') ? field.slice('formula.'.length) : '';
    (this.errors.get(coordinate) ?? this.errors.get(''))!.textContent = typeof why === 'string' ? why : why.message;
  }

  private later(fn: () => void): void {
    if (this.typing) clearTimeout(this.typing);
    this.typing = setTimeout(() => {
      this.typing = null;
      fn();
    }, TYPING_PAUSE_MS);
  }

  /** Checks `surface` with the solver; a good one goes into the scene, a bad one's message is shown. */
  private commit(surface: SurfaceJson, what: string, opts: CommitOptions): void {
    const n = ++this.serial;
    const run = async () => {
      const error = await this.app.edits.checkSurface(surface, this.which);
      if (n !== this.serial) return;
      this.showError(error);
      if (error || sameState(surface, this.surfaceOf(this.app.scene.state))) return;
      this.issued.push(JSON.stringify(surface));
      await (this.which === 'fixed'
        ? this.app.edits.setFixedSurface(surface, what, opts)
        : this.app.edits.setMovingSurface(surface, what, opts));
    };
    this.pending = run().catch((e: unknown) => this.showError(e instanceof Error ? e.message : String(e)));
  }

  /** The end of a slider drag: one history step, once its last edit is in. */
  private finish(): void {
    void this.pending.then(() => this.app.gestures.dragEnd());
  }
}

/** The fixed and the moving surface's editors, each beneath its menu in the panel. */
export class SurfaceEditors {
  constructor(panel: Panel, app: SurfaceEditorParts) {
    const scene = panel.fixedController.parent;
    new SurfaceEditor(scene, panel.fixedController.domElement, app, 'fixed');
    new SurfaceEditor(scene, panel.movingController.domElement, app, 'moving');
  }
}
