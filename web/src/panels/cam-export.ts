// The CAM exports of *share & export* (docs/cam.md and docs/machine.md, "In the app"): the
// tool path of a cutter scene as APT (.apt), as CL data (.csv) and as G-code (.nc) for the
// chosen machine (machine.ts), computed in the export worker from the current scene with a
// tolerance (the solver's default to start with) and, for APT and G-code, an optional feed.
// A scene or machine the solver cannot export shows its message, naming the field.
import type { MachineSetting } from '../app/machine';
import type { SceneReads } from '../app/ports';
import type { ExportWorker } from '../worker/exports';
import { baseName, download } from '../scene/export';
import { SOLVER } from '../scene/solver';
import { isCutterScene } from '../scene/tool';
import type { CamExport } from '../worker/protocol';
import { machineRows } from './machine';
import { fieldError } from './field-error';

type Format = 'apt' | 'cl' | 'gcode';

/** Each format's name in messages, file name ending and media type. */
const FORMATS: Record<Format, { name: string; ending: string; type: string }> = {
  apt: { name: 'APT', ending: 'apt', type: 'text/plain' },
  cl: { name: 'CL data', ending: 'cl.csv', type: 'text/csv' },
  gcode: { name: 'G-code', ending: 'nc', type: 'text/plain' },
};

function field(testid: string, label: string, value: string, placeholder = ''): HTMLInputElement {
  const input = document.createElement('input');
  input.type = 'number';
  input.step = 'any';
  input.value = value;
  input.placeholder = placeholder;
  input.className = 'code';
  input.dataset.testid = testid;
  input.setAttribute('aria-label', label);
  return input;
}

/** The rows of the CAM exports, for the share panel to append. */
export function camExportRows(
  scene: SceneReads,
  exports: Pick<ExportWorker, 'request'>,
  machine: Pick<MachineSetting, 'current' | 'onChange' | 'choose' | 'apply'>,
  row: (...items: HTMLElement[]) => HTMLElement,
): HTMLElement[] {
  const tolerance = field('export-tolerance', 'CAM export tolerance (scene units)', String(SOLVER.default_export_tolerance));
  const feed = field('export-feed', 'feed rate (scene units per minute), optional', '', 'feed (optional)');
  const error = fieldError('cam-export-error');
  const status = document.createElement('div');
  status.dataset.testid = 'cam-export-status';
  status.setAttribute('aria-live', 'polite');

  async function compute(format: Format): Promise<{ out: CamExport; more: string }> {
    const doc = scene.getScene();
    const tol = tolerance.valueAsNumber;
    const f = feed.value === '' ? null : feed.valueAsNumber;
    if (format === 'apt') return { out: await exports.request('exportApt', { scene: doc, tolerance: tol, feed: f }), more: '' };
    if (format === 'cl') return { out: await exports.request('exportCl', { scene: doc, tolerance: tol }), more: '' };
    const m = machine.current;
    if (!m) throw new Error('no machine chosen yet');
    const out = await exports.request('exportGcode', { scene: doc, machine: m.text, tolerance: tol, feed: f });
    return { out, more: `, ${out.lines} lines (${out.inserted} inserted for the linearisation error)` };
  }

  async function run(format: Format, b: HTMLButtonElement): Promise<void> {
    const { name, ending, type } = FORMATS[format];
    error.textContent = '';
    status.textContent = 'computing the tool path…';
    b.disabled = true;
    try {
      const { out, more } = await compute(format);
      download(`${baseName(scene.getScene())}.${ending}`, out.text, type);
      status.textContent = `${name}: ${out.steps} subdivision steps${more}`;
    } catch (e) {
      status.textContent = '';
      error.textContent = `${name} not exported: ${e instanceof Error ? e.message : String(e)}`;
    } finally {
      b.disabled = false;
    }
  }

  const button = (text: string, testid: string, format: Format) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.dataset.testid = testid;
    b.addEventListener('click', () => void run(format, b));
    return b;
  };
  const apt = button('APT (.apt)', 'export-apt', 'apt');
  const cl = button('CL data (.csv)', 'export-cl', 'cl');
  const gcode = button('G-code (.nc)', 'export-gcode', 'gcode');
  const label = document.createElement('div');
  label.className = 'share-label';
  label.textContent = 'tool path for CAM (cutter scenes): tolerance, feed';
  const rows = [label, row(tolerance, feed), row(apt, cl, gcode), status, error, ...machineRows(machine, row)];
  const show = () => {
    const on = isCutterScene(scene.getScene());
    for (const r of rows) r.hidden = !on;
  };
  scene.on('change', show);
  show();
  return rows;
}
