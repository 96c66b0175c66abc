// Rendering on demand: a frame is drawn only when something asked for one (at most one per
// animation frame), and counted; `rendered()` resolves once a frame with everything set so far
// is on screen, `still()` once no frame is wanted any more (the camera's damping has ended).
//
// A frame may also be held for a step in flight (`hold`): where the drawing itself is slow
// (software WebGL, docs/benchmarks/web.md "Where a drag step's latency goes"), a frame begun just
// before a drag step's answer keeps the GPU busy for a whole frame interval, and the answer waits
// for the next one. Held, the animation frames in between draw nothing, so the answer's frame
// starts as soon as it is set: one frame interval less latency, at a few frames a second.

/** The longest a frame waits for a held step (milliseconds): a slow answer is drawn later, not the scene stopped. */
export const HOLD_MAX_MS = 40;

export class FrameLoop {
  /** Frames drawn so far. */
  frames = 0;
  private requested = false;
  private readonly waiters: (() => void)[] = [];
  private readonly stillWaiters: (() => void)[] = [];
  /** The step the next frame waits for, and until when. */
  private held: { pending: boolean; until: number } | null = null;

  /** `draw` draws one frame and says whether another is wanted at once (the camera still moving). */
  constructor(
    private readonly draw: () => boolean,
    private readonly now: () => number = () => performance.now(),
    private readonly nextFrame: (tick: () => void) => void = (tick) => requestAnimationFrame(tick),
  ) {}

  request(): void {
    if (this.requested) return;
    this.requested = true;
    this.nextFrame(() => this.tick());
  }

  /**
   * The next frame waits for `step` (a result that will ask for a frame of its own), at most
   * HOLD_MAX_MS from the first hold since the last frame: a newer step replaces the one held but
   * not its deadline, so that steps sent one after another never keep the scene from being drawn.
   */
  hold(step: Promise<unknown>): void {
    const held = { pending: true, until: this.held?.until ?? this.now() + HOLD_MAX_MS };
    this.held = held;
    const done = () => {
      held.pending = false;
    };
    step.then(done, done);
  }

  /** Resolves once a frame with everything set so far has been drawn. */
  rendered(): Promise<void> {
    return new Promise((resolve) => {
      this.waiters.push(resolve);
      this.request();
    });
  }

  /** Whether no frame is wanted. */
  get isStill(): boolean {
    return !this.requested;
  }

  /** Resolves once no frame is wanted (at once if none is). */
  still(): Promise<void> {
    return this.requested ? new Promise((resolve) => this.stillWaiters.push(resolve)) : Promise.resolve();
  }

  private tick(): void {
    const held = this.held;
    if (held?.pending && this.now() < held.until) {
      // Still wanted: asked for again at the next animation frame, nothing drawn in this one.
      this.nextFrame(() => this.tick());
      return;
    }
    this.held = null;
    this.requested = false;
    const again = this.draw();
    this.frames++;
    if (again) this.request();
    for (const w of this.waiters.splice(0)) w();
    if (!this.requested) for (const w of this.stillWaiters.splice(0)) w();
  }
}
