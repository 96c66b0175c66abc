// A notice over the view: what went wrong (a crash of the solver, a link that did not open) and
// what the app did about it. Stays until dismissed or replaced; info notices fade by themselves.
export type NoticeKind = 'info' | 'warning' | 'error';

export class Notice {
  private timer = 0;

  constructor(readonly el: HTMLElement) {
    el.dataset.testid = 'notice';
    el.setAttribute('role', 'alert');
    el.hidden = true;
  }

  show(kind: NoticeKind, text: string, detail?: string, action?: { label: string; run: () => void }): void {
    clearTimeout(this.timer);
    this.el.hidden = false;
    this.el.dataset.kind = kind;
    const body = document.createElement('div');
    body.className = 'notice-text';
    body.dataset.testid = 'notice-text';
    body.textContent = text;
    const parts: HTMLElement[] = [body];
    if (detail) {
      const code = document.createElement('code');
      code.dataset.testid = 'notice-detail';
      code.textContent = detail;
      parts.push(code);
    }
    const buttons = document.createElement('div');
    buttons.className = 'notice-buttons';
    if (action) {
      const a = document.createElement('button');
      a.type = 'button';
      a.textContent = action.label;
      a.addEventListener('click', () => {
        action.run();
        this.hide();
      });
      buttons.append(a);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'close';
    close.textContent = '×';
    close.setAttribute('aria-label', 'dismiss');
    close.dataset.testid = 'notice-close';
    close.addEventListener('click', () => this.hide());
    buttons.append(close);
    parts.push(buttons);
    this.el.replaceChildren(...parts);
    if (kind === 'info') this.timer = window.setTimeout(() => this.hide(), 8000);
  }

  hide(): void {
    this.el.hidden = true;
    this.el.replaceChildren();
  }
}
