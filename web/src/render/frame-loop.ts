// Rendering on demand: a frame is drawn only when something asked for one (at most one per
// animation frame), counted, and reported to the listeners; `rendered()` resolves once a frame
// with everything set so far is on screen.
export class FrameLoop {
  /** Frames drawn so far. */
  frames = 0;
  private requested = false;
  private readonly waiters: (() => void)[] = [];
  private readonly listeners = new Set<(frame: number, time: number) => void>();

  /** `draw` draws one frame and says whether another is wanted at once (the camera still moving). */
  constructor(private readonly draw: () => boolean) {}

  request(): void {
    if (this.requested) return;
    this.requested = true;
    requestAnimationFrame(() => this.tick());
  }

  /** Resolves once a frame with everything set so far has been drawn. */
  rendered(): Promise<void> {
    return new Promise((resolve) => {
      this.waiters.push(resolve);
      this.request();
    });
  }

  /** Called after each drawn frame with its number and time. */
  onFrame(fn: (frame: number, time: number) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private tick(): void {
    this.requested = false;
    const again = this.draw();
    this.frames++;
    const now = performance.now();
    for (const fn of this.listeners) fn(this.frames, now);
    if (again) this.request();
    for (const w of this.waiters.splice(0)) w();
  }
}
