// The machine picker and editor of *share & export* (docs/machine.md, "In the app"): one of
// the example machines of public/machines/, or a machine file edited or pasted here (its
// kinematics, pivot, pivot length, limits, TCP and units). A file the solver refuses is shown
// with its message naming the field, and the last good machine stays.
import type { MachineSetting } from '../app/machine';
import { CUSTOM_MACHINE, MACHINE_FILES } from '../scene/machine';
import { fieldError } from './field-error';

type Machine = Pick<MachineSetting, 'current' | 'onChange' | 'choose' | 'apply'>;

/** The rows of the machine picker and editor, for the share panel to append. */
export function machineRows(machine: Machine, row: (...items: HTMLElement[]) => HTMLElement): HTMLElement[] {
  const label = document.createElement('div');
  label.className = 'share-label';
  label.textContent = 'machine for G-code (a file of public/machines/, or edit it)';
  const pick = document.createElement('select');
  pick.dataset.testid = 'machine-pick';
  pick.setAttribute('aria-label', 'machine');
  for (const name of [...MACHINE_FILES, CUSTOM_MACHINE]) {
    const o = document.createElement('option');
    o.value = name;
    o.textContent = name === CUSTOM_MACHINE ? 'custom (edited)' : name.replace(/\.json$/, '');
    o.disabled = name === CUSTOM_MACHINE;
    pick.append(o);
  }
  const editor = document.createElement('textarea');
  editor.rows = 7;
  editor.className = 'code';
  editor.dataset.testid = 'machine-editor';
  editor.spellcheck = false;
  editor.setAttribute('aria-label', 'machine file (JSON)');
  const apply = document.createElement('button');
  apply.type = 'button';
  apply.textContent = 'use this machine';
  apply.dataset.testid = 'machine-apply';
  const error = fieldError('machine-error');

  const refused = (r: { message: string } | null) => {
    error.textContent = r ? `machine not used: ${r.message}` : '';
  };
  const show = () => {
    const m = machine.current;
    if (!m) return;
    pick.value = m.name;
    editor.value = m.text;
  };
  pick.addEventListener('change', () => {
    void machine.choose(pick.value).then(refused, (e: Error) => refused(e));
  });
  apply.addEventListener('click', () => {
    apply.disabled = true;
    void machine
      .apply(editor.value)
      .then(refused, (e: Error) => refused(e))
      .finally(() => (apply.disabled = false));
  });
  machine.onChange(show);
  show();
  return [label, row(pick), editor, row(apply), error];
}
