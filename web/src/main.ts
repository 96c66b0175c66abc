// Entry point: wires the solver worker, the view, the panel and the status line together.
import './style.css';
import { installApi } from './api';
import { App } from './app';
import { Panel } from './panels/panel';
import { Viewport } from './render/viewport';
import { defaultScene } from './scene/state';
import { StatusLine } from './status';
import { SolverClient } from './worker/client';

const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
const status = new StatusLine(document.querySelector<HTMLElement>('#status')!);

const client = new SolverClient(
  () => new Worker(new URL('./worker/solver.worker.ts', import.meta.url), { type: 'module', name: 'glide-solver' }),
);
performance.mark('glide:viewport-start');
const view = new Viewport(canvas);
performance.measure('glide:viewport', 'glide:viewport-start');
const app = new App(client, view, status);
const initial = defaultScene();
app.panel = new Panel(
  document.querySelector<HTMLElement>('#panel')!,
  {
    mode: (m) => void app.setMode(m),
    fixed: (p) => void app.setFixedPreset(p),
    moving: (p) => app.setMovingPreset(p),
    steps: (s) => app.setSteps(s),
    closed: (c) => app.setClosed(c),
  },
  initial,
);
installApi(app);
void app.start(initial);
