// The status line: the worker's state, and what the last solve said.
import type { ServiceState } from './worker/service';

export type SolveState = 'idle' | 'running' | 'ok' | 'error';

export class StatusLine {
  private worker: ServiceState = 'starting';
  private workerText = 'starting the solver…';
  private solve: SolveState = 'idle';
  private solveText = '';
  private dot: HTMLElement | null = null;
  private workerEl: HTMLElement | null = null;
  private solveEl: HTMLElement | null = null;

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
    // Built once, then only the texts and classes change (a drag solves many times a second).
    if (!this.dot) {
      this.dot = document.createElement('span');
      this.workerEl = document.createElement('span');
      this.workerEl.className = 'worker';
      this.solveEl = document.createElement('span');
      this.solveEl.dataset.testid = 'solve-message';
      this.el.replaceChildren(this.dot, this.workerEl);
    }
    this.dot.className = `dot ${this.worker}`;
    if (this.workerEl!.textContent !== this.workerText) this.workerEl!.textContent = this.workerText;
    const solve = this.solveEl!;
    if (this.solveText) {
      solve.className = `solve ${this.solve}`;
      if (solve.textContent !== this.solveText) solve.textContent = this.solveText;
      if (!solve.isConnected) this.el.append(solve);
    } else if (solve.isConnected) {
      solve.remove();
    }
  }
}
