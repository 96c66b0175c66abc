// The key times folder (docs/timing.md, "In the app"): the timing rule of the key times (uniform,
// chord, centripetal, custom), the selected key's time typed (and a closed motion's period end),
// the approximation's stiffness on
// a logarithmic slider whose right end interpolates, and a pin per key while approximating.
// Each control has its help line (panels/help.ts); every edit is a scene command.
import type GUI from 'lil-gui';
import type { Controller, NumberController } from 'lil-gui';
import type { ResultReads, SceneReads, Selection } from '../app/ports';
import * as commands from '../scene/commands';
import { MAX_STIFFNESS, MIN_STIFFNESS, TIMINGS, type Timing, isPinned, keyTimes, stiffnessOf, timingOf } from '../scene/timing';
import { KEY_WORDS } from '../scene/words';
import type { TimeEdits } from './key-times';
import { describeControl } from './help';
import { testId } from './panel';
import './timing.css';

/** The slider's exponents of ten: from the smallest stiffness to the largest, then one step more for "interpolate". */
const LOG_MIN = Math.log10(MIN_STIFFNESS);
const LOG_MAX = Math.log10(MAX_STIFFNESS);
const LOG_STEP = 0.25;
const INTERPOLATE = LOG_MAX + LOG_STEP;

/** The stiffness at slider value `x`, or null (interpolate) at its end. */
export function stiffnessAt(x: number): number | null {
  return x >= INTERPOLATE ? null : Number((10 ** x).toPrecision(3));
}

/** The slider value of `stiffness` (null: interpolate). */
export function sliderOf(stiffness: number | null): number {
  return stiffness === null ? INTERPOLATE : Math.min(LOG_MAX, Math.max(LOG_MIN, Math.log10(stiffness)));
}

export class TimingPanel {
  private readonly params = { timing: 'uniform' as Timing, time: 0, end: 0 };
  private readonly timingController: Controller;
  private readonly timeController: NumberController;
  private readonly endController: NumberController;
  private readonly slider = document.createElement('input');
  private readonly sliderText = document.createElement('span');
  private readonly pins = document.createElement('div');
  private readonly error = document.createElement('div');

  constructor(
    folder: GUI,
    private readonly scene: SceneReads & Selection,
    private readonly results: Pick<ResultReads, 'lastResult'>,
    private readonly edits: TimeEdits,
  ) {
    this.timingController = testId(
      folder.add(this.params, 'timing', Object.fromEntries(TIMINGS.map((t) => [t, t]))).name('timing'),
      'timing',
    ).onChange((t: Timing) => this.run(() => commands.setTiming(t, this.times())));
    this.timeController = testId(folder.add(this.params, 'time').name('key time t'), 'key-time-value') as NumberController;
    this.timeController.onFinishChange((t: number) => {
      const i = this.scene.selected;
      const times = this.times();
      if (i !== null && times && Number.isFinite(t) && t !== times[i])
        this.run(() => commands.typeKeyTime(this.scene.state.mode, i, t, times));
    });
    this.endController = testId(folder.add(this.params, 'end').name('period end t'), 'period-end-value') as NumberController;
    this.endController.onFinishChange((t: number) => {
      const times = this.times();
      if (this.scene.state.closed && times && Number.isFinite(t) && t !== times[times.length - 1])
        this.run(() => commands.typePeriodEnd(t, times));
    });

    const row = document.createElement('label');
    row.className = 'approximate-row';
    row.dataset.testid = 'approximate-row';
    const name = document.createElement('span');
    name.className = 'approximate-name';
    name.textContent = 'approximate';
    this.slider.type = 'range';
    this.slider.min = String(LOG_MIN);
    this.slider.max = String(INTERPOLATE);
    this.slider.step = String(LOG_STEP);
    this.slider.dataset.testid = 'approximate';
    this.slider.setAttribute('aria-label', 'approximation stiffness');
    describeControl(this.slider, 'approximate');
    this.slider.addEventListener('input', () => {
      const k = stiffnessAt(Number(this.slider.value));
      this.showStiffness(k);
      this.run(() => commands.setStiffness(k), true);
    });
    this.slider.addEventListener('change', () => this.edits.endGesture());
    this.sliderText.className = 'approximate-value';
    this.sliderText.dataset.testid = 'approximate-value';
    row.append(name, this.slider, this.sliderText);
    this.pins.className = 'pins';
    this.pins.dataset.testid = 'pins';
    this.error.className = 'timing-error';
    this.error.setAttribute('role', 'alert');
    folder.$children.append(row, this.pins, this.error);

    scene.on('change', () => this.sync());
    scene.on('solved', () => this.sync());
    scene.on('select', () => this.sync());
    this.sync();
  }

  private times(): number[] | null {
    return keyTimes(this.scene.state, this.results.lastResult);
  }

  /** Runs an edit; one the scene refuses (a pin on the last free key) says why and changes nothing. */
  private run(command: () => commands.Command, gesture = false): void {
    try {
      this.error.textContent = '';
      this.edits.edit(command(), gesture ? { group: 'gesture' } : {});
    } catch (e) {
      this.error.textContent = e instanceof Error ? e.message : String(e);
      this.sync();
    }
  }

  private showStiffness(k: number | null): void {
    this.sliderText.textContent = k === null ? 'interpolate' : `λ = ${k.toPrecision(2)}`;
  }

  /** Shows the scene's values without reporting them as changes. */
  private sync(): void {
    const s = this.scene.state;
    this.params.timing = timingOf(s);
    this.timingController.updateDisplay();
    const i = this.scene.selected;
    const times = this.times();
    const has = i !== null && times !== null;
    this.timeController.show(has);
    if (has) {
      this.params.time = Number(times[i].toFixed(4));
      this.timeController.name(`time t of ${KEY_WORDS[s.mode].one} ${i + 1}`);
      this.timeController.updateDisplay();
    }
    // Closed: the times end with the period's end (scene/timing.ts, keyTimes).
    const closed = s.closed && times !== null;
    this.endController.show(closed);
    if (closed) {
      this.params.end = Number(times[times.length - 1].toFixed(4));
      this.endController.updateDisplay();
    }
    const k = stiffnessOf(s);
    if (document.activeElement !== this.slider) this.slider.value = String(sliderOf(k));
    this.showStiffness(k);
    this.showPins(k !== null);
  }

  private showPins(approximating: boolean): void {
    const s = this.scene.state;
    const n = s.mode === 'glide' ? (s.contacts?.length ?? 0) : s.mode === 'curve' ? (s.points?.length ?? 0) : (s.poses?.length ?? 0);
    this.pins.hidden = !approximating;
    if (!approximating) return;
    if (this.pins.children.length !== n + 1) {
      const title = document.createElement('span');
      title.className = 'pins-name';
      title.textContent = 'pin';
      this.pins.replaceChildren(title, ...Array.from({ length: n }, (_, k) => this.pin(k)));
    }
    for (let k = 0; k < n; k++) {
      const b = this.pins.children[k + 1] as HTMLButtonElement;
      const on = isPinned(s, k);
      b.setAttribute('aria-pressed', String(on));
      b.classList.toggle('on', on);
    }
  }

  private pin(i: number): HTMLButtonElement {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'pin';
    b.dataset.testid = 'pin';
    b.dataset.index = String(i);
    b.textContent = String(i + 1);
    b.setAttribute('aria-label', `pin key ${i + 1}`);
    describeControl(b, 'pin');
    b.addEventListener('click', () => this.run(() => commands.setPin(this.scene.state.mode, i, !isPinned(this.scene.state, i))));
    return b;
  }
}
