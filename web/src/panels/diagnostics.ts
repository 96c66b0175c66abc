// The diagnostics folder: per subdivision level the optimisation steps (glide: the rotation
// phase and the constrained phase, as in the paper's Table 2), the solver's time to reach the
// level and the fairness energy; the largest contact gap and normal angle; and a plot along the
// motion (speed of the contact point, turning rate, or contact gap per pose) with uPlot, with
// axis titles and units and the key poses marked on its x axis: against s, or against time where
// the scene has key times (plot-series.ts). Columns and rows say what they mean (panels/help.ts).
import type GUI from 'lil-gui';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './diagnostics.css';
import type { ResultReads } from '../app/ports';
import { BASELINE_COLOR, PALETTE, cssColor } from '../render/palette';
import type { AvoidStatsJson, ResultJson, SceneJson } from '../scene/types';
import { COLUMN_HELP, STAT_HELP, describe } from './help';
import { type PlotAxis, SERIES_LABELS, type Series, axisAt, baselineSeries, plotAxis, plotTimes, seriesData, yTitle } from './plot-series';

/** The baseline's series in the plot: the ghost's colour. */
const BASELINE_CSS = cssColor(BASELINE_COLOR);

const fmtMs = (x: number) => (x < 10 ? x.toFixed(2) : x.toFixed(1));
const fmtE = (x: number | undefined) => (x === undefined ? '–' : x === 0 ? '0' : x.toExponential(2));

export class Diagnostics {
  private readonly table: HTMLTableElement;
  private readonly stats: HTMLElement;
  private readonly notes: HTMLElement;
  private readonly plotBox: HTMLElement;
  private readonly select: HTMLSelectElement;
  private plot: uPlot | null = null;
  private plotKind: Series | null = null;
  private plotGhost = false;
  private marker: HTMLElement | null = null;
  /** The key poses' marks on the plot's x axis. */
  private keyMarks: HTMLElement | null = null;
  /** The x axis drawn: s, or the scene's time (plot-series.ts). */
  private axis: PlotAxis | null = null;
  private plotUnit: PlotAxis['unit'] | null = null;
  /** The y axis' title, above the plot (a rotated axis label is cut off at the plot's height). */
  private readonly yTitle: HTMLElement;
  /** Under the contact-gap plot: what its values mean. */
  private readonly gapNote: HTMLElement;
  private queued = false;

  constructor(
    private readonly folder: GUI,
    private readonly app: ResultReads,
    private readonly scene: { readonly state: Pick<SceneJson, 'times'> },
  ) {
    const box = document.createElement('div');
    box.className = 'diagnostics';
    box.dataset.testid = 'diagnostics';
    this.table = document.createElement('table');
    this.table.className = 'levels';
    this.table.dataset.testid = 'diag-levels';
    this.stats = document.createElement('dl');
    this.stats.className = 'stats';
    this.stats.dataset.testid = 'diag-stats';
    this.notes = document.createElement('ul');
    this.notes.className = 'notes';
    this.select = document.createElement('select');
    this.select.dataset.testid = 'plot-series';
    this.select.setAttribute('aria-label', 'what to plot along the motion');
    this.select.addEventListener('change', () => this.draw());
    this.yTitle = document.createElement('div');
    this.yTitle.className = 'plot-y-title';
    this.yTitle.dataset.testid = 'plot-y-title';
    this.plotBox = document.createElement('div');
    this.plotBox.className = 'plot';
    this.plotBox.dataset.testid = 'diag-plot';
    this.gapNote = document.createElement('p');
    this.gapNote.className = 'plot-note';
    this.gapNote.dataset.testid = 'plot-note';
    this.gapNote.textContent = 'Values near 1e-16 (the rounding of double precision) mean the contact is exact.';
    this.gapNote.hidden = true;
    describe(
      this.select,
      'What the plot shows along the final level: against s ∈ [0, 1], or against time where the scene has key times; the marks on its x axis are the key poses',
    );
    box.append(this.table, this.stats, this.notes, this.select, this.yTitle, this.plotBox, this.gapNote);
    folder.$children.append(box);
    folder.onOpenClose(() => this.update());
    app.on('solved', () => this.update());
    app.on('solve-error', () => this.update());
  }

  /** Moves the plot's marker to the glider's place (its entry parameter `s` along the final level). */
  setPlayhead(s: number): void {
    if (!this.plot || !this.marker || !this.axis) return;
    this.marker.style.transform = `translateX(${this.plot.valToPos(axisAt(this.axis, s), 'x').toFixed(1)}px)`;
  }

  private get open(): boolean {
    return !this.folder._closed;
  }

  /** Redraws at most once a frame (a drag solves many times a frame). */
  update(): void {
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      this.redraw();
    });
  }

  private redraw(): void {
    if (!this.open) return;
    const r = this.app.lastResult;
    if (!r) return;
    this.renderTable(r);
    this.renderStats(r);
    this.draw();
  }

  private renderTable(r: ResultJson): void {
    const glide = r.mode === 'glide';
    const head = ['level', r.mode === 'curve' ? 'points' : 'poses', ...(glide ? ['rot.', 'constr.'] : ['steps']), 'ms', 'energy'];
    const rows = r.levels.map((l, i) => {
      const n = (l.poses ?? l.points ?? []).length;
      const it = glide ? [l.iterations[0], l.iterations[1]] : [l.iterations[0]];
      const t = i === 0 || l.time_ms === undefined ? '' : fmtMs(l.time_ms);
      return [String(i), String(n), ...it.map((k) => (k === undefined ? '–' : String(k))), t, fmtE(l.energy)].map((x, j) =>
        j === 0 && l.converged === false ? `${x} ⚠` : x,
      );
    });
    const thead = document.createElement('thead');
    const headRow = document.createElement('tr');
    for (const h of head) {
      const th = document.createElement('th');
      th.textContent = h;
      th.scope = 'col';
      if (COLUMN_HELP[h]) describe(th, COLUMN_HELP[h]);
      headRow.append(th);
    }
    thead.append(headRow);
    const tbody = document.createElement('tbody');
    for (const row of rows) {
      const tr = document.createElement('tr');
      for (const c of row) {
        const td = document.createElement('td');
        td.textContent = c;
        tr.append(td);
      }
      tbody.append(tr);
    }
    this.table.replaceChildren(thead, tbody);
    this.table.title = glide
      ? 'Optimisation steps per level: the rotation phase (eq. 36), then the constrained phase (eq. 46); the solver’s time to reach the end of the level (ms); the fairness energy F2.'
      : 'Optimisation steps per level; the solver’s time to reach the level (ms); the fairness energy F2.';
  }

  private renderStats(r: ResultJson): void {
    const s = r.stats;
    const t = this.app.lastTiming;
    const rows: [string, string, string][] = [
      ['solver time', `${fmtMs(s.time_ms)} ms`, 'stat-time'],
      ['worker round trip', t ? `${fmtMs(t.roundTripMs)} ms` : '–', 'stat-roundtrip'],
    ];
    if (s.max_contact_gap !== undefined) rows.push(['max contact gap', fmtE(s.max_contact_gap), 'stat-gap']);
    if (s.max_normal_angle !== undefined) rows.push(['max normal angle', `${fmtE(s.max_normal_angle)} rad`, 'stat-angle']);
    rows.push(['fairness energy', fmtE(s.energy), 'stat-energy']);
    rows.push(['converged', s.converged === false ? 'no (best result within M steps)' : 'yes', 'stat-converged']);
    if (s.budget_exceeded) rows.push(['time budget', 'exceeded: levels cut short', 'stat-budget']);
    if (s.avoid) rows.push(...avoidRows(s.avoid));
    this.stats.replaceChildren(
      ...rows.flatMap(([k, v, id]) => {
        const dt = document.createElement('dt');
        dt.textContent = k;
        const dd = document.createElement('dd');
        dd.textContent = v;
        dd.dataset.testid = id;
        if (STAT_HELP[id]) describe(dt, STAT_HELP[id]);
        return [dt, dd];
      }),
    );
    this.notes.replaceChildren(
      ...(s.notes ?? []).map((n) => {
        const li = document.createElement('li');
        li.textContent = n;
        return li;
      }),
    );
  }

  private draw(): void {
    const r = this.app.lastResult;
    if (!r || !this.open) return;
    const kinds: Series[] = r.mode === 'glide' ? ['speed', 'turning', 'gap'] : r.mode === 'motion' ? ['speed', 'turning'] : ['speed'];
    const current = kinds.includes(this.select.value as Series) ? (this.select.value as Series) : kinds[0];
    if (this.select.options.length !== kinds.length || [...this.select.options].some((o, i) => o.value !== kinds[i])) {
      this.select.replaceChildren(
        ...kinds.map((k) => {
          const o = document.createElement('option');
          o.value = k;
          o.textContent =
            r.mode === 'motion' && k === 'speed'
              ? 'speed of the body’s origin'
              : r.mode === 'curve' && k === 'speed'
                ? 'speed along the curve'
                : SERIES_LABELS[k];
          return o;
        }),
      );
    }
    this.select.value = current;
    const axis = plotAxis(r, plotTimes(r, this.scene.state));
    this.axis = axis;
    const data = seriesData(r, this.app.lastCurves, current, axis);
    const ghost = baselineSeries(r, this.app.lastCurves, current, axis);
    const columns: uPlot.AlignedData = ghost ? [data[0], data[1], ghost] : [data[0], data[1]];
    this.gapNote.hidden = current !== 'gap';
    this.yTitle.textContent = `↑ ${yTitle(current, axis)}`;
    if (this.plot && this.plotKind === current && this.plotGhost === (ghost !== null) && this.plotUnit === axis.unit) {
      this.plot.setData(columns);
      this.markKeys();
      return;
    }
    this.plot?.destroy();
    this.plotKind = current;
    this.plotGhost = ghost !== null;
    this.plotUnit = axis.unit;
    const width = Math.max(200, this.plotBox.clientWidth || 250);
    this.plot = new uPlot(
      {
        width,
        height: 130,
        legend: { show: false },
        // The key marks go where the x scale puts them once the plot has its size and data
        // (uPlot lays out after the constructor returns).
        hooks: { draw: [() => this.placeKeys()] },
        cursor: { y: false, points: { size: 6 } },
        scales: {
          x: { time: false, range: () => this.axis?.range ?? [0, 1] },
          y: current === 'gap' ? { distr: 3 } : { range: (_u, _a, b) => [0, b * 1.1 || 1] },
        },
        axes: [
          {
            stroke: '#8796ab',
            grid: { stroke: 'rgba(135,150,171,0.12)' },
            ticks: { show: false },
            size: 26,
            font: '10px system-ui',
            label: axis.title,
            labelSize: 14,
            labelFont: '10px system-ui',
          },
          {
            stroke: '#8796ab',
            grid: { stroke: 'rgba(135,150,171,0.12)' },
            ticks: { show: false },
            size: 44,
            font: '10px system-ui',
            values: current === 'gap' ? (_u, v) => v.map((x) => (x == null ? '' : Number(x).toExponential(0))) : undefined,
          },
        ],
        series: [
          {},
          {
            stroke: current === 'gap' ? '#ff9f7a' : '#7fc6ff',
            width: 1.5,
            fill: current === 'gap' ? undefined : 'rgba(127,198,255,0.12)',
            points: { show: false },
          },
          ...(ghost ? [{ stroke: BASELINE_CSS, width: 1.25, dash: [4, 3], points: { show: false } }] : []),
        ],
      },
      columns,
      this.plotBox,
    );
    this.marker = document.createElement('div');
    this.marker.className = 'plot-marker';
    this.plotBox.setAttribute('role', 'img');
    // The x axis' title as drawn on the canvas (for readers and tests).
    this.plotBox.dataset.xTitle = axis.title;
    this.plotBox.setAttribute(
      'aria-label',
      `${yTitle(current, axis)} against ${axis.unit === 'time' ? 'time' : 's along the motion (0 to 1)'}; ▲ marks the key poses`,
    );
    this.keyMarks = document.createElement('div');
    this.keyMarks.className = 'plot-keys';
    this.keyMarks.setAttribute('aria-hidden', 'true');
    this.plot.over.append(this.marker, this.keyMarks);
    this.markKeys();
  }

  /** A mark on the x axis at each key pose, numbered as in the key list. */
  private markKeys(): void {
    const box = this.keyMarks;
    const axis = this.axis;
    if (!box || !axis) return;
    const at = axis.keys;
    while (box.children.length > at.length) box.lastElementChild!.remove();
    while (box.children.length < at.length) {
      const mark = document.createElement('span');
      mark.className = 'plot-key';
      mark.dataset.testid = 'plot-key';
      mark.textContent = '▲';
      mark.style.color = cssColor(PALETTE.body);
      box.append(mark);
    }
    at.forEach((x, i) => {
      (box.children[i] as HTMLElement).title = `key ${i + 1} at ${axis.symbol} = ${x.toFixed(3)}`;
    });
    this.placeKeys();
  }

  /** The key marks at their s (or time) on the x scale as drawn. */
  private placeKeys(): void {
    const plot = this.plot;
    const box = this.keyMarks;
    if (!plot || !box || plot.scales.x.min == null) return;
    (this.axis?.keys ?? []).forEach((x, i) => {
      const mark = box.children[i] as HTMLElement | undefined;
      if (mark) mark.style.left = `${plot.valToPos(x, 'x').toFixed(1)}px`;
    });
  }
}

/** Collision-free gliding's rows (docs/avoid.md): the price of keeping clear and what it moved. */
function avoidRows(a: AvoidStatsJson): [string, string, string][] {
  return [
    ['energy ratio to the free motion', a.energy_ratio.toFixed(4), 'stat-energy-ratio'],
    [
      'least clearance',
      a.min_clearance === undefined ? 'nothing came near' : `${a.min_clearance.toPrecision(4)} (required ${a.clearance})`,
      'stat-clearance',
    ],
    ['poses moved by the avoidance', String(a.active_poses), 'stat-moved'],
  ];
}
