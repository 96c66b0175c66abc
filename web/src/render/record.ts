// Videos of the motion: the gliding copy runs once through the motion while a MediaRecorder
// records the canvas' stream (WebM, VP8 or VP9); the duration, which MediaRecorder leaves out
// of the file, is written in afterwards so that players can seek in it.
import fixWebmDuration from 'fix-webm-duration';

/** Longest recording, in seconds. */
export const MAX_RECORD_SECONDS = 120;
/** Highest frame rate asked of the canvas stream. */
export const MAX_RECORD_FPS = 60;
export const DEFAULT_RECORD = { seconds: 6, fps: 30 } as const;

export interface RecordOptions {
  seconds: number;
  fps: number;
}

/** The options asked for (defaults filled in), or an error naming the field and the reason. */
export function checkRecordOptions(o: unknown): RecordOptions {
  if (o !== undefined && (typeof o !== 'object' || o === null)) throw new Error('record: expects {seconds, fps}');
  const given = (o ?? {}) as Record<string, unknown>;
  const seconds = given.seconds ?? DEFAULT_RECORD.seconds;
  const fps = given.fps ?? DEFAULT_RECORD.fps;
  if (typeof seconds !== 'number' || !(seconds > 0) || seconds > MAX_RECORD_SECONDS) {
    throw new Error(`record: seconds must be a number above 0 and at most ${MAX_RECORD_SECONDS}, got ${JSON.stringify(seconds)}`);
  }
  if (typeof fps !== 'number' || !Number.isInteger(fps) || fps < 1 || fps > MAX_RECORD_FPS) {
    throw new Error(`record: fps must be a whole number from 1 to ${MAX_RECORD_FPS}, got ${JSON.stringify(fps)}`);
  }
  return { seconds, fps };
}

// VP8 first: it encodes in real time at several times VP9's speed on a CPU.
const TYPES = ['video/webm;codecs=vp8', 'video/webm;codecs=vp9', 'video/webm'];

/**
 * Records `canvas` for `seconds` while `show(s)` puts the motion at s = 0 ... 1 (one pass,
 * against the clock) and draws it; `progress` hears the fraction done.
 */
export async function recordCanvas(
  canvas: HTMLCanvasElement,
  opts: RecordOptions,
  show: (s: number) => Promise<void>,
  progress: (done: number) => void = () => {},
): Promise<Blob> {
  const type = TYPES.find((t) => typeof MediaRecorder !== 'undefined' && MediaRecorder.isTypeSupported(t));
  if (!type) throw new Error('record: this browser cannot record WebM video');
  const stream = canvas.captureStream(opts.fps);
  const recorder = new MediaRecorder(stream, { mimeType: type });
  const chunks: Blob[] = [];
  recorder.addEventListener('dataavailable', (e) => {
    if (e.data.size > 0) chunks.push(e.data);
  });
  const stopped = new Promise<void>((resolve, reject) => {
    recorder.addEventListener('stop', () => resolve());
    recorder.addEventListener('error', () => reject(new Error('record: the recorder failed')));
  });
  let elapsed = 0;
  try {
    await show(0);
    // The clock starts when the recorder does; the motion's end is drawn once the time is up,
    // so the video lasts `seconds` and one frame however fast the view draws.
    const started = new Promise<number>((resolve) => recorder.addEventListener('start', () => resolve(performance.now())));
    recorder.start();
    const start = await started;
    const ms = opts.seconds * 1000;
    for (;;) {
      elapsed = performance.now() - start;
      if (elapsed >= ms) break;
      progress(elapsed / ms);
      await show(elapsed / ms);
    }
    await show(1);
    progress(1);
  } finally {
    if (recorder.state !== 'inactive') recorder.stop();
    for (const t of stream.getTracks()) t.stop();
  }
  await stopped;
  const raw = new Blob(chunks, { type: 'video/webm' });
  return fixWebmDuration(raw, elapsed, { logger: false });
}
