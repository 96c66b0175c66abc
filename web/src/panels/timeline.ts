// The timeline: a copy of the moving body glides along the solved motion; play/pause, speed
// and a scrubber. A scene with key times plays in real time (1x: one time unit a second, the
// final level's entries at their times, docs/timing.md); one without takes `PASS_SECONDS` a
// pass at 1x. An open motion starts over after a short rest at its end, a closed one goes round
// and round. The key-time markers over the scrubber are key-times.ts's.
import type { ResultReads, SceneReads } from '../app/ports';
import { Emitter } from '../events';
import { type PlaybackTimes, fractionAtParameter, parameterAtFraction, playbackTimes, span } from '../motion/playback-times';
import type { Viewport } from '../render/viewport';
import type { ResultJson, SceneJson } from '../scene/types';

/** The label's least width in characters: a time such as "t = 10.00". */
const LABEL_MIN_CHARS = 9;

export const PASS_SECONDS = 6;
const REST_SECONDS = 0.6;
const SPEEDS = [0.25, 0.5, 1, 2, 4];

export class Timeline {
  /** Where the glider is in the motion's time, as a fraction in [0, 1] of its duration. */
  s = 0;
  playing = false;
  speed = 1;
  /** The glider is shown once the timeline was played or scrubbed (at rest it would hide key pose 1). */
  private used = false;
  private rest = 0;
  private last: number | null = null;
  private raf = 0;
  private readonly play: HTMLButtonElement;
  readonly scrubber: HTMLInputElement;
  /** The scrubber with the key-time markers over it. */
  readonly track: HTMLElement;
  private readonly label: HTMLElement;
  private readonly events = new Emitter<{ change: number }>();
  private timed: { result: ResultJson | null; given: SceneJson['times']; times: PlaybackTimes | null } = {
    result: null,
    given: undefined,
    times: null,
  };

  constructor(
    readonly el: HTMLElement,
    private readonly scene: SceneReads,
    private readonly results: Pick<ResultReads, 'lastResult'>,
    private readonly view: Viewport,
  ) {
    el.dataset.testid = 'timeline';
    this.play = document.createElement('button');
    this.play.type = 'button';
    this.play.className = 'play';
    this.play.dataset.testid = 'play';
    this.play.addEventListener('click', () => this.toggle());
    this.scrubber = document.createElement('input');
    this.scrubber.type = 'range';
    this.scrubber.min = '0';
    this.scrubber.max = '1000';
    this.scrubber.step = '1';
    this.scrubber.value = '0';
    this.scrubber.dataset.testid = 'scrubber';
    this.scrubber.setAttribute('aria-label', 'position along the motion');
    this.scrubber.addEventListener('input', () => {
      this.pause();
      this.seek(Number(this.scrubber.value) / 1000);
    });
    const speed = document.createElement('select');
    speed.dataset.testid = 'speed';
    speed.setAttribute('aria-label', 'speed');
    for (const x of SPEEDS) {
      const o = document.createElement('option');
      o.value = String(x);
      o.textContent = `${x}×`;
      o.selected = x === 1;
      speed.append(o);
    }
    speed.addEventListener('change', () => (this.speed = Number(speed.value)));
    this.label = document.createElement('span');
    this.label.className = 'where';
    this.label.dataset.testid = 'timeline-label';
    this.track = document.createElement('div');
    this.track.className = 'track';
    this.track.append(this.scrubber);
    el.append(this.play, this.track, speed, this.label);
    scene.on('solved', () => this.show());
    this.render();
  }

  /** Runs `fn` with the glider's entry parameter along the final level (motion/poses.ts) on each move. */
  onChange(fn: (s: number) => void): () => void {
    return this.events.on('change', fn);
  }

  /** The final level's times, when the scene has key times (else null: evenly spaced). */
  get times(): PlaybackTimes | null {
    const r = this.results.lastResult;
    const given = this.scene.state.times;
    // Read every frame: worked out once per result and `times`.
    if (this.timed.result !== r || this.timed.given !== given)
      this.timed = { result: r, given, times: r ? playbackTimes(r, { times: given }) : null };
    return this.timed.times;
  }

  /** Seconds of one pass at 1x: the motion's duration in its own time, or {@link PASS_SECONDS}. */
  get passSeconds(): number {
    const t = this.times;
    const d = t ? span(t) : 0;
    return d > 0 ? d : PASS_SECONDS;
  }

  /** The entry parameter along the final level at the moment `s` of the motion's time. */
  parameterAt(s: number): number {
    const t = this.times;
    return t ? parameterAtFraction(t, s) : s;
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.start();
  }

  start(): void {
    if (this.playing) return;
    this.playing = true;
    this.used = true;
    if (this.s >= 1 && !this.scene.state.closed) this.s = 0;
    this.last = null;
    this.raf = requestAnimationFrame((t) => this.tick(t));
    this.render();
  }

  pause(): void {
    this.playing = false;
    cancelAnimationFrame(this.raf);
    this.render();
  }

  /** The glider to entry parameter `e` along the final level (a problem run's place). */
  seekEntry(e: number): void {
    const t = this.times;
    this.seek(t ? fractionAtParameter(t, e) : e);
  }

  seek(s: number): void {
    this.used = true;
    this.s = Math.min(1, Math.max(0, s));
    this.show();
  }

  private tick(t: number): void {
    if (!this.playing) return;
    const dt = this.last === null ? 0 : Math.min(0.1, (t - this.last) / 1000);
    this.last = t;
    if (this.rest > 0) {
      this.rest -= dt;
      if (this.rest <= 0) this.s = 0;
    } else {
      this.s += (dt * this.speed) / this.passSeconds;
      if (this.s >= 1) {
        if (this.scene.state.closed) this.s -= 1;
        else {
          this.s = 1;
          this.rest = REST_SECONDS;
        }
      }
    }
    this.show();
    this.raf = requestAnimationFrame((t2) => this.tick(t2));
  }

  private show(): void {
    const times = this.times;
    const at = times ? parameterAtFraction(times, this.s) : this.s;
    this.view.setPlayhead(this.results.lastResult && this.used ? at : null);
    // Touch the DOM only when what it shows changes (each change is a repaint of the bar).
    const value = String(Math.round(this.s * 1000));
    if (this.scrubber.value !== value && (!this.playing || this.view.frames % (this.view.software ? 3 : 1) === 0)) {
      this.scrubber.value = value;
    }
    const text = (s: number) => (times ? `t = ${(times.times[0] + s * span(times)).toFixed(2)}` : `${Math.round(s * 100)} %`);
    const label = text(this.s);
    if (this.label.textContent !== label) this.label.textContent = label;
    // As wide as the widest label of this timing and at least a time's "t = 10.00", so the track
    // keeps its length while the label changes (a drag that makes uniform times custom would
    // otherwise shorten the track and move the markers under the pointer).
    const width = `${Math.max(LABEL_MIN_CHARS, text(0).length, text(1).length)}ch`;
    if (this.label.style.minWidth !== width) this.label.style.minWidth = width;
    this.events.emit('change', at);
  }

  private render(): void {
    this.play.textContent = this.playing ? '❚❚' : '▶';
    this.play.setAttribute('aria-label', this.playing ? 'pause' : 'play');
    this.play.setAttribute('aria-pressed', String(this.playing));
    this.el.dataset.playing = String(this.playing);
  }
}
