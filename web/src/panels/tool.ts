// The tool panel (glide mode, moving surface the cutter or the torus): the bull-nose end mill
// as a machinist gives it -- units, diameter D, corner radius r, stickout, shank and holder --
// shown from the solver's resolved tool (its defaults included), and the part's size in those
// units; each change is written back as one named command (the cutter's R = D / 2 - r and r,
// the scene's `tool` block and `units`, the fixed surface's `scale`). A change of units asks
// whether to convert the scene or keep the numbers (panels/units-choice.ts) and says which
// happened. A value the solver refuses is said in the tool's words (scene/tool.ts,
// toolRefusal) and not kept: the field goes back to the scene's value.
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import type { SceneReads, SurfaceLookup } from '../app/ports';
import type { SceneIntents } from '../app/scene-intents';
import type { SolverService } from '../worker/service';
import { PART_SIZES, type ToolSettings, inUnits, isCutterScene, toolRefusal } from '../scene/tool';
import type { SceneJson, SurfaceJson, Units } from '../scene/types';
import { SolverError, Superseded } from '../worker/client';
import type { CamTool, MeshData } from '../worker/protocol';
import { testId } from './panel';
import { UnitsChoice, unitsNote } from './units-choice';
import './tool.css';
import { fieldError } from './field-error';

/** The panel's fields: the settings' key, its label and test id. */
const FIELDS: { key: Exclude<keyof ToolSettings, 'units' | 'partScale'>; label: string; id: string }[] = [
  { key: 'diameter', label: 'diameter D', id: 'tool-diameter' },
  { key: 'cornerRadius', label: 'corner radius r', id: 'tool-corner-radius' },
  { key: 'stickout', label: 'stickout', id: 'tool-stickout' },
  { key: 'shankDiameter', label: 'shank diameter', id: 'tool-shank-diameter' },
  { key: 'holderDiameter', label: 'holder diameter (0: none)', id: 'tool-holder-diameter' },
  { key: 'holderLength', label: 'holder length (0: none)', id: 'tool-holder-length' },
];

/** The panel's settings for the solver's resolved tool and the scene's fixed surface. */
export function settingsOf(t: CamTool, fixed?: SurfaceJson): ToolSettings {
  return {
    partScale: fixed?.scale ?? 1,
    units: t.units === 'inch' ? 'inch' : 'mm',
    diameter: t.diameter,
    cornerRadius: t.r,
    stickout: t.stickout,
    shankDiameter: t.shank_diameter,
    holderDiameter: t.holder_diameter ?? 0,
    holderLength: t.holder_length ?? 0,
  };
}

/** The largest side of a mesh's bounding box (a part's size). */
export function largestSide(mesh: MeshData): number {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  const p = mesh.positions;
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], p[i + k]);
      hi[k] = Math.max(hi[k], p[i + k]);
    }
  }
  return Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/** `x` to six significant digits where it is that within the rounding of single precision (a mesh's coordinates). */
function snapped(x: number): number {
  const nice = Number(x.toPrecision(6));
  return Math.abs(nice - x) <= 1e-6 * x ? nice : x;
}

const UNIT_WORDS: Record<Units, string> = { mm: 'mm', inch: 'in' };
/** A size as the part size menu writes it ("100 mm", "0.236 in"). */
const sizeText = (x: number, units: Units) => `${Number(x.toPrecision(3))} ${UNIT_WORDS[units]}`;

export class ToolPanel {
  readonly error: HTMLElement;
  private readonly params: ToolSettings = {
    partScale: 1,
    units: 'mm',
    diameter: 0,
    cornerRadius: 0,
    stickout: 0,
    shankDiameter: 0,
    holderDiameter: 0,
    holderLength: 0,
  };
  private readonly controllers: Controller[] = [];
  /** The tool's part of the scene last shown. */
  private synced: string | null = null;
  /** The solver's settings last shown: a refused value gives way to them. */
  private shown: ToolSettings = { ...this.params };
  /** The part size menu's value, and the fixed surface's largest side unscaled (its scale 1). */
  private readonly size = { value: 0 };
  private natural = 0;
  private readonly sizeController: Controller;
  private readonly units = new UnitsChoice();
  /** The scene's units and part when the units note was written (another change clears it). */
  private noted: string | null = null;

  constructor(
    private readonly folder: GUI,
    private readonly reads: SceneReads,
    private readonly edits: Pick<SceneIntents, 'setTool'>,
    private readonly service: Pick<SolverService, 'request'>,
    private readonly surfaces: SurfaceLookup,
  ) {
    folder.domElement.dataset.testid = 'tool-panel';
    const units = testId(folder.add(this.params, 'units', { millimetres: 'mm', inches: 'inch' }).name('units'), 'tool-units');
    units.onFinishChange((to: Units) => void this.switchUnits(to));
    this.controllers.push(units);
    folder.$children.append(this.units.el, this.units.note);
    this.sizeController = testId(folder.add(this.size, 'value', {}).name('part size'), 'tool-part-size');
    this.sizeController.onFinishChange((v: number) => void this.resize(v));
    for (const f of FIELDS) {
      const c = testId(folder.add(this.params, f.key).name(f.label), f.id);
      c.onFinishChange((v: number) => this.apply(`${f.label} = ${v}`, f.key));
      this.controllers.push(c);
    }
    this.error = fieldError('tool-error');
    folder.$children.append(this.error);
    // Another edit (undo included) replaces a refused value's message with the scene's tool.
    reads.on('change', (scene) => {
      if (this.error.textContent) this.synced = null;
      this.error.textContent = '';
      if (this.noted !== null && this.noted !== unitsKey(scene)) {
        this.noted = null;
        this.units.note.textContent = '';
      }
      void this.sync(scene);
    });
    void this.sync(reads.getScene());
  }

  /** Shown for a cutter scene, with the solver's resolved tool (unless a refusal is shown). */
  private async sync(scene: SceneJson): Promise<void> {
    const cutter = isCutterScene(scene);
    this.folder.show(cutter);
    // Only what the tool depends on (not the many edits of a drag) asks the worker again.
    const key = cutter ? JSON.stringify([scene.moving, scene.tool, scene.units, scene.fixed]) : null;
    if (!cutter || key === this.synced) return;
    this.synced = key;
    try {
      const [{ tool }, fixed] = await Promise.all([
        this.service.request('tool', { scene }, { channel: 'tool' }),
        this.surfaces.surfaceInfo(scene.fixed!),
      ]);
      if (!tool || this.error.textContent) return;
      // The scene's values, except where a value typed but not in the scene yet (one of a
      // holder's two) stays while the scene leaves that field as it was.
      const before = this.shown;
      this.shown = settingsOf(tool, scene.fixed);
      for (const key of Object.keys(this.shown) as (keyof ToolSettings)[]) {
        if (this.params[key] === before[key] || this.shown[key] !== before[key]) Object.assign(this.params, { [key]: this.shown[key] });
      }
      for (const c of this.controllers) c.updateDisplay();
      this.natural = snapped(largestSide(fixed.mesh) / this.shown.partScale);
      this.showSizes(this.natural * this.shown.partScale, this.shown.units);
    } catch (e) {
      // Overtaken by a newer scene's request; a stopped worker is the status line's to report.
      if (!(e instanceof Superseded) && !(e instanceof SolverError)) throw e;
    }
  }

  /** The part size menu: the part's size now, then the sizes offered in `units`. */
  private showSizes(now: number, units: Units): void {
    this.size.value = now;
    const offered = PART_SIZES[units].filter((x) => Math.abs(x - now) > 1e-9 * x);
    this.sizeController.options({
      [`${sizeText(now, units)} (now)`]: now,
      ...Object.fromEntries(offered.map((x) => [sizeText(x, units), x])),
    });
  }

  /** The part scaled so that its largest side is `size`. */
  private async resize(size: number): Promise<void> {
    const now = this.natural * this.shown.partScale;
    if (!(this.natural > 0) || size === now) return;
    const partScale = size / this.natural;
    if (!(await this.apply(`part size ${sizeText(size, this.shown.units)}`, 'partScale', { ...this.params, partScale }))) {
      this.size.value = now;
      this.sizeController.updateDisplay();
    }
  }

  /** Another unit chosen: asks whether to convert the scene or keep the numbers, then says which happened. */
  private async switchUnits(to: Units): Promise<void> {
    const from = this.shown.units;
    // The menu shows the scene's units until the question is answered.
    this.params.units = from;
    for (const c of this.controllers) c.updateDisplay();
    if (to === from) return;
    const answer = await this.units.ask(from, to);
    if (!answer) return;
    const settings = answer === 'convert' ? inUnits({ ...this.params }, to) : { ...this.params, units: to };
    if (await this.apply(`${answer === 'convert' ? 'convert to' : 'units'} ${to}`, 'units', settings)) {
      this.units.note.textContent = unitsNote(answer, from, to);
      this.noted = unitsKey(this.reads.getScene());
    }
  }

  /** The field back to the solver's setting last shown. */
  private restore(field: keyof ToolSettings): void {
    Object.assign(this.params, { [field]: this.shown[field] });
    for (const c of this.controllers) c.updateDisplay();
  }

  /**
   * Writes `tried` (the edit of `field`); a refusal says why in the tool's words and restores
   * the field. Whether it was taken.
   */
  private async apply(label: string, field: keyof ToolSettings, tried: ToolSettings = { ...this.params }): Promise<boolean> {
    try {
      await this.edits.setTool(tried, label);
      return true;
    } catch (e) {
      const message = toolRefusal(field, tried, e instanceof Error ? e.message : String(e));
      this.restore(field);
      this.error.textContent = `${message}; the value was not taken`;
      return false;
    }
  }
}

/** What the units note speaks of: the scene's units, its part's scale and its tool. */
function unitsKey(scene: SceneJson): string {
  return JSON.stringify([scene.units, scene.fixed?.scale, scene.moving, scene.tool]);
}
