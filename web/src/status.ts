// The status line: the worker's state, and what the last solve said.
import type { ServiceState } from './worker/service';

export type SolveState = 'idle' | 'running' | 'ok' | 'error';

export class StatusLine {
  private worker: ServiceState = 'starting';
  private workerText = 'starting the solver…';
  private solve: SolveState = 'idle';
  private solveText = '';

  constructor(readonly el: HTMLElement) {
    this.render();
  }

  setWorker(state: ServiceState, text: string): void {
    this.worker = state;
    this.workerText = text;
    this.render();
  }

  setSolve(state: SolveState, text: string): void {
    this.solve = state;
    this.solveText = text;
    this.render();
  }

  get snapshot() {
    return { worker: this.worker, workerText: this.workerText, solve: this.solve, solveText: this.solveText };
  }

  private render(): void {
    this.el.dataset.worker = this.worker;
    this.el.dataset.solve = this.solve;
    this.el.replaceChildren();
    const dot = document.createElement('span');
    dot.className = `dot ${this.worker}`;
    const w = document.createElement('span');
    w.className = 'worker';
    w.textContent = this.workerText;
    this.el.append(dot, w);
    if (this.solveText) {
      const s = document.createElement('span');
      s.className = `solve ${this.solve}`;
      s.dataset.testid = 'solve-message';
      s.textContent = this.solveText;
      this.el.append(s);
    }
  }
}
