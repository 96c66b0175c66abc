// The line under a panel's fields that says why the solver refused a value.

/** An empty refusal line (`data-testid` `testid`), an alert so that a screen reader reads a new message. */
export function fieldError(testid: string): HTMLDivElement {
  const e = document.createElement('div');
  e.className = 'field-error';
  e.dataset.testid = testid;
  e.setAttribute('role', 'alert');
  return e;
}
