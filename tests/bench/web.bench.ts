// Browser benchmark of the app (production build, headless Chromium, software WebGL):
// - the worker's solve time of the default scene in WebAssembly, against the native CLI;
// - the time from a pointer move to its motion on screen during a scripted drag (and in frames);
// - frames per second during the drag, with the viewport size;
// - the main thread's long tasks and long animation frames (> 50 ms, with what ran in them) during the drag;
// - the main thread's tasks during a second, traced drag (Chromium trace, wall times; see trace.ts).
// Writes docs/benchmarks/web.md (and the traces to node_modules/.cache/glide-bench/). Run with
// `npm run bench:web`; not part of `npm test`.
import { execFileSync } from 'node:child_process';
import { cpus, loadavg } from 'node:os';
import { mkdirSync, writeFileSync } from 'node:fs';
import { test, type Page } from '@playwright/test';
import { GESTURE_COPIES, gestureCopies } from '../../web/src/render/draw-quality';
import { SOFTWARE_INTERACTION_SCALE } from '../../web/src/render/gestures';
import { analyseDrag, parseTrace, TRACE_CATEGORIES, type DragTrace } from './trace';

const ROOT = new URL('../../', import.meta.url).pathname;
const SOLVES = 40;
const NATIVE_RUNS = 15;
const DRAG_MOVES = 150;
const MOVE_INTERVAL_MS = 16;

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
};
const quantile = (xs: number[], q: number) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN;
};
const f = (x: number, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : '–');
const TRACE_DIR = `${ROOT}node_modules/.cache/glide-bench`;
const DRAG_START_MARK = 'glide-bench-drag-start';
const DRAG_END_MARK = 'glide-bench-drag-end';

/** The longest of a drag's long animation frames, with its blocking time and what ran in it. */
function longFrame(frames: LongFrame[]): string {
  if (frames.length === 0) return 'none';
  // The one that blocked the page longest, or else the longest.
  const x = frames.reduce((a, b) => (b.blocking > a.blocking || (b.blocking === a.blocking && b.duration > a.duration) ? b : a));
  const scripts = [...x.scripts]
    .sort((a, b) => b.ms - a.ms)
    .slice(0, 3)
    .map((s) => `${s.invoker} ${f(s.ms, 0)} ms`);
  const parts = [...scripts, ...(x.render >= 1 ? [`style, layout, paint ${f(x.render, 0)} ms`] : [])].join(', ');
  return `${frames.length}: ${f(x.duration, 0)} ms (${f(x.blocking, 0)} ms blocking)${parts ? `; ${parts}` : ''}`;
}

/** A long animation frame (> 50 ms) and what ran in it. */
interface LongFrame {
  start: number;
  duration: number;
  /** Of that, time the page could not answer input (the frame's tasks beyond 50 ms each). */
  blocking: number;
  /** Style, layout and paint at the frame's end. */
  render: number;
  /** Scripts that ran in it: where they were called from, and for how long. */
  scripts: { invoker: string; ms: number }[];
}

declare global {
  interface Window {
    __bench: { longTasks: { start: number; duration: number }[]; longFrames: LongFrame[] };
  }
}

/**
 * Long tasks (Long Tasks API) and long animation frames with their scripts (Long Animation
 * Frames API): passive observers, so that they cost the page nothing while it is measured.
 */
async function instrument(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const longTasks: { start: number; duration: number }[] = [];
    const longFrames: LongFrame[] = [];
    window.__bench = { longTasks, longFrames };
    try {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) longTasks.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: 'longtask', buffered: true });
    } catch {
      // no Long Tasks API
    }
    try {
      new PerformanceObserver((list) => {
        for (const entry of list.getEntries()) {
          const e = entry as PerformanceEntry & {
            blockingDuration: number;
            renderStart: number;
            scripts: { invoker: string; sourceFunctionName: string; duration: number }[];
          };
          longFrames.push({
            start: e.startTime,
            duration: e.duration,
            blocking: e.blockingDuration,
            render: e.renderStart > 0 ? e.startTime + e.duration - e.renderStart : 0,
            scripts: e.scripts.map((x) => ({
              invoker: x.sourceFunctionName ? `${x.invoker} (${x.sourceFunctionName})` : x.invoker,
              ms: x.duration,
            })),
          });
        }
      }).observe({ type: 'long-animation-frame', buffered: true });
    } catch {
      // no Long Animation Frames API
    }
  });
}

function nativeSolves(scene: unknown): number[] {
  const text = JSON.stringify(scene);
  // Built once (not timed), then one process per solve.
  execFileSync('cargo', ['build', '--quiet', '--release', '--manifest-path', 'wasm/Cargo.toml', '--bin', 'glide'], {
    cwd: ROOT,
    stdio: 'inherit',
  });
  const out: number[] = [];
  for (let i = 0; i < NATIVE_RUNS; i++) {
    const r = execFileSync(
      'cargo',
      ['run', '--quiet', '--release', '--manifest-path', 'wasm/Cargo.toml', '--bin', 'glide', '--', 'solve', '-'],
      {
        cwd: ROOT,
        input: text,
        encoding: 'utf8',
        maxBuffer: 64 << 20,
      },
    );
    out.push(JSON.parse(r).stats.time_ms);
  }
  return out;
}

/** Native solves repeated in one process (warm, like the worker's), glide-wasm's example. */
function nativeWarmSolves(scene: unknown): number[] {
  const r = execFileSync(
    'cargo',
    [
      'run',
      '--quiet',
      '--release',
      '--manifest-path',
      'wasm/Cargo.toml',
      '-p',
      'glide-wasm',
      '--example',
      'native_timing',
      '--',
      String(SOLVES),
    ],
    { cwd: ROOT, input: JSON.stringify(scene), encoding: 'utf8' },
  );
  return r.trim().split('\n').map(Number);
}

async function openApp(page: Page): Promise<void> {
  await page.goto('./');
  await page.waitForFunction(() => window.glide !== undefined);
  await page.evaluate(() => window.glide.ready());
  await page.evaluate(() => window.glide.pause());
  await page.evaluate(() => window.glide.idle());
}

async function solveTimes(page: Page): Promise<{ solver: number[]; roundTrip: number[] }> {
  return page.evaluate(async (n) => {
    const base = window.glide.getScene();
    const solver: number[] = [];
    const roundTrip: number[] = [];
    for (let i = 0; i < n; i++) {
      // The same scene each time, but a fresh document: nothing is cached anywhere.
      const s = structuredClone(base);
      s.contacts![0].angle = i % 2 === 0 ? 0 : 1e-12;
      const t0 = performance.now();
      await window.glide.setScene(s);
      const r = await window.glide.solved();
      roundTrip.push(performance.now() - t0);
      solver.push(r.stats.time_ms);
    }
    return { solver, roundTrip };
  }, SOLVES);
}

interface DragStats {
  latencies: { ms: number; frames: number }[];
  fps: number;
  frames: number;
  seconds: number;
  longTasks: number[];
  longFrames: LongFrame[];
  moves: number;
}

/** Moves key pose 2's contact point round a small circle, one pointer move every 16 ms. */
async function scriptedDrag(page: Page): Promise<DragStats> {
  const box = (await page.locator('#view').boundingBox())!;
  const k = (await page.evaluate(() => window.glide.debug.keyScreenPoints()))[1];
  const cx = box.x + k.x;
  const cy = box.y + k.y;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.evaluate(() => window.glide.idle());
  const t0 = await page.evaluate((mark) => {
    performance.mark(mark); // for the trace, when one is recorded
    window.__bench.longTasks.length = 0;
    window.__bench.longFrames.length = 0;
    return { frames: window.glide.debug.frames(), time: performance.now(), lat: window.glide.debug.latencies().length };
  }, DRAG_START_MARK);
  for (let i = 1; i <= DRAG_MOVES; i++) {
    const a = (i / DRAG_MOVES) * 2 * Math.PI;
    await page.mouse.move(cx + 70 * Math.sin(a), cy + 35 * (1 - Math.cos(a)));
    await page.waitForTimeout(MOVE_INTERVAL_MS);
  }
  await page.mouse.up();
  await page.evaluate(() => window.glide.idle());
  const stopped = await page.evaluate((mark) => {
    performance.mark(mark);
    return { frames: window.glide.debug.frames(), time: performance.now() };
  }, DRAG_END_MARK);
  await page.waitForTimeout(200); // long-task and long-frame entries arrive asynchronously
  const end = await page.evaluate(
    (since) => ({
      frames: window.glide.debug.frames(),
      time: performance.now(),
      latencies: window.glide.debug.latencies(),
      // Only those of the drag (an entry may arrive late, from before it).
      longTasks: window.__bench.longTasks.filter((t) => t.start >= since).map((t) => t.duration),
      longFrames: window.__bench.longFrames.filter((t) => t.start >= since),
    }),
    t0.time,
  );
  const seconds = (stopped.time - t0.time) / 1000;
  return {
    latencies: end.latencies.slice(t0.lat),
    frames: stopped.frames - t0.frames,
    seconds,
    fps: (stopped.frames - t0.frames) / seconds,
    longTasks: end.longTasks,
    longFrames: end.longFrames,
    moves: DRAG_MOVES,
  };
}

/** The same drag again, with Chromium tracing on; the trace is saved to `tracePath` and analysed. */
async function tracedDrag(page: Page, tracePath: string): Promise<{ drag: DragStats; trace: DragTrace }> {
  const browser = page.context().browser()!;
  await browser.startTracing(page, { categories: TRACE_CATEGORIES });
  let drag: DragStats;
  let buffer: Buffer;
  try {
    drag = await scriptedDrag(page);
  } finally {
    buffer = await browser.stopTracing();
  }
  mkdirSync(TRACE_DIR, { recursive: true });
  writeFileSync(tracePath, buffer);
  return { drag, trace: analyseDrag(parseTrace(buffer), DRAG_START_MARK, DRAG_END_MARK) };
}

test('web benchmark', async ({ browser }) => {
  const loadBefore = loadavg()[0];
  const sizes = [
    { width: 800, height: 500 },
    { width: 1280, height: 720 },
  ];
  const runs: { size: { width: number; height: number }; drag: DragStats; traced: DragStats; trace: DragTrace }[] = [];
  let solves: { solver: number[]; roundTrip: number[] } | null = null;
  let scene: unknown = null;
  let renderer = '';
  let initMs = 0;
  for (const size of sizes) {
    const context = await browser.newContext({ viewport: size, reducedMotion: 'reduce' });
    const page = await context.newPage();
    await instrument(page);
    await openApp(page);
    if (!solves) {
      scene = await page.evaluate(() => window.glide.getScene());
      renderer = await page.evaluate(() => {
        const gl = document.createElement('canvas').getContext('webgl2')!;
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      });
      initMs = (await page.evaluate(() => window.glide.status().initMs)) ?? 0;
      solves = await solveTimes(page);
    }
    // The view compiles the shader programs of later frames in the background after its first
    // one (Viewport.warmUp); the drag measures the app after that, as a person would meet it.
    await page.waitForTimeout(1500);
    const drag = await scriptedDrag(page);
    // Kept next to the build, not in test-results/ (the e2e suite empties that when it starts).
    const tracePath = `${TRACE_DIR}/trace-${size.width}x${size.height}.json`;
    const { drag: traced, trace } = await tracedDrag(page, tracePath);
    console.log(`traced drag at ${size.width} x ${size.height} (${tracePath}): tasks per thread`, trace.threads.slice(0, 8));
    runs.push({ size, drag, traced, trace });
    await context.close();
  }
  const native = nativeSolves(scene);
  const nativeWarm = nativeWarmSolves(scene).slice(5);
  const warm = solves!.solver.slice(5);
  const wasmMedian = median(warm);
  const nativeMedian = median(native);
  const lines: string[] = [];
  lines.push('# Browser benchmark of the app');
  lines.push('');
  lines.push('`npm run bench:web` (tests/bench/web.bench.ts): the production build in headless Chromium, software');
  lines.push(
    `WebGL. Measured ${new Date().toISOString().slice(0, 10)} on ${cpus().length} cores of ${cpus()[0]?.model ?? 'an unknown CPU'}`,
  );
  lines.push(`(a VM shared with other work: upper bounds; load average ${f(loadBefore, 1)} before, ${f(loadavg()[0], 1)} after).`);
  lines.push(`Renderer: ${renderer}. The wasm loaded in ${f(initMs, 0)} ms.`);
  lines.push('');
  lines.push('## Solve of the default scene (cutter on the wave, 4 key poses, S = 4, 49 poses)');
  lines.push('');
  lines.push('| | median | 90 % | min |');
  lines.push('|---|---|---|---|');
  lines.push(
    `| WebAssembly in the worker (solver time, \`stats.time_ms\`, ${warm.length} solves after 5 warm-ups) | ${f(wasmMedian)} ms | ${f(quantile(warm, 0.9))} ms | ${f(Math.min(...warm))} ms |`,
  );
  lines.push(
    `| the same, first 5 solves (the engine still compiling) | ${f(median(solves!.solver.slice(0, 5)))} ms | | ${f(Math.min(...solves!.solver.slice(0, 5)))} ms |`,
  );
  lines.push(
    `| \`setScene\` to \`solved()\`: validation, solve, drawing, in the page | ${f(median(solves!.roundTrip.slice(5)))} ms | ${f(quantile(solves!.roundTrip.slice(5), 0.9))} ms | ${f(Math.min(...solves!.roundTrip.slice(5)))} ms |`,
  );
  lines.push(
    `| native, \`glide solve\` (one process per solve, ${native.length} runs) | ${f(nativeMedian)} ms | ${f(quantile(native, 0.9))} ms | ${f(Math.min(...native))} ms |`,
  );
  lines.push(
    `| native, repeated in one process (\`glide-wasm --example native_timing\`, ${nativeWarm.length} solves after 5) | ${f(median(nativeWarm))} ms | ${f(quantile(nativeWarm, 0.9))} ms | ${f(Math.min(...nativeWarm))} ms |`,
  );
  lines.push('');
  lines.push(
    `WebAssembly / native (medians): ${f(wasmMedian / nativeMedian)} against \`glide solve\`, ${f(wasmMedian / median(nativeWarm))} against the`,
  );
  lines.push("warm native solves. Goal: under 5 ms in WebAssembly, within 1.5x native. (The worker's clock");
  lines.push('has 0.1 ms resolution: the page is not cross-origin isolated.)');
  lines.push('');
  lines.push(
    `## A scripted drag (${DRAG_MOVES} pointer moves, one every ${MOVE_INTERVAL_MS} ms, key pose 2's contact point round a circle)`,
  );
  lines.push('');
  lines.push('Latency: from the pointer event to the end of the frame that shows the solved motion of that move (or of a');
  lines.push('later one that overtook it); frames: how many frames the view drew in between (1 = the next frame).');
  lines.push('');
  lines.push(
    '| viewport | frames per second | latency median / 90 % / max | frames median / max | moves shown | long tasks (> 50 ms) | long animation frames (> 50 ms): the longest |',
  );
  lines.push('|---|---|---|---|---|---|---|');
  for (const { size, drag } of runs) {
    const ms = drag.latencies.map((l) => l.ms);
    const fr = drag.latencies.map((l) => l.frames);
    lines.push(
      `| ${size.width} x ${size.height} | ${f(drag.fps, 1)} | ${f(median(ms), 0)} / ${f(quantile(ms, 0.9), 0)} / ${f(Math.max(...ms), 0)} ms | ${median(fr)} / ${Math.max(...fr)} | ${drag.latencies.length} of ${drag.moves} | ${drag.longTasks.length}${drag.longTasks.length ? ` (max ${f(Math.max(...drag.longTasks), 0)} ms)` : ''} | ${longFrame(drag.longFrames)} |`,
    );
  }
  lines.push('');
  lines.push('Goals: a pointer move shows its motion within two frames, no main-thread task over 16 ms.');
  lines.push('A long animation frame is a frame that took over 50 ms from its first task to its paint; its');
  lines.push('blocking time is how far its tasks went beyond 50 ms each (0: no task was long, the frame waited,');
  lines.push('mostly for the GPU process). Both APIs report only what exceeds 50 ms; the trace below sees every');
  lines.push("task. The drag starts 1.5 s after the page's first frame, when the view has compiled and first used");
  lines.push("its shader programs (a program's first use mid-drag waited up to 120 ms for the GPU process). Software rendering");
  lines.push('(SwiftShader on the same two cores as the worker, the page and the browser) makes frames slow; on a');
  lines.push(`GPU a frame takes a few milliseconds. While a drag runs, software rendering draws at ${SOFTWARE_INTERACTION_SCALE} of the`);
  lines.push(
    `resolution and at most ${GESTURE_COPIES} faint copies of the body (every stride-th computed pose: ${gestureCopies(49)} of the`,
  );
  lines.push("default scene's 49), and the fixed surface and the key bodies from their coarser meshes; all of them, sharp, once it ends");
  lines.push('(web/src/render/gestures.ts, draw-quality.ts, drag-detail.ts).');
  lines.push('Each drag step is one worker round trip (projection, key poses and solve together), drawn in the');
  lines.push("next frame; the panels (plot, lists, timeline) hear of a step's result after that frame.");
  lines.push('');
  lines.push('## Main-thread tasks during the drag, from a Chromium trace');
  lines.push('');
  lines.push('The same drag once more at each size, with Chromium tracing on, between two `performance.mark`s at');
  lines.push("its start and end. A task is one `ThreadControllerImpl::RunTask` event on the page's renderer main");
  lines.push("thread (`CrRendererMain`); all times are wall-clock, from the task's start to its end. Tracing costs");
  lines.push('time itself: the frame rate and latency above come from the untraced drag. The last column');
  lines.push("is the longest task of the page's worker (`DedicatedWorker thread`: a drag step's projection, key");
  lines.push('poses and solve, with its messages).');
  lines.push('');
  lines.push(
    "| viewport | traced drag: seconds, frames per second | main-thread tasks | wall median / 99 % / max | > 16 ms | > 50 ms | main thread busy | longest task: its biggest parts | worker's longest task |",
  );
  lines.push('|---|---|---|---|---|---|---|---|---|');
  const partName = (n: string) => n.replace(/^(LayerTreeHost|ProxyMain)::/, '');
  for (const { size, traced, trace } of runs) {
    const m = trace.main;
    const parts = [
      ...trace.mainParts.map((p) => `${partName(p.name)}${p.count > 1 ? ` (${p.count}x)` : ''} ${f(p.ms, 1)} ms`),
      ...(trace.mainRestMs >= 0.05 ? [`other ${f(trace.mainRestMs, 1)} ms`] : []),
    ].join(', ');
    lines.push(
      m
        ? `| ${size.width} x ${size.height} | ${f(traced.seconds, 1)} s, ${f(traced.fps, 1)} | ${m.count} | ${f(m.median, 2)} / ${f(m.p99, 1)} / ${f(m.max, 1)} ms | ${m.over16} | ${m.over50} | ${f((100 * m.busyMs) / (trace.windowMs || NaN), 0)} % | ${trace.mainKind ? `\`${trace.mainKind}\`` : 'a task'}: ${parts || '–'} | ${trace.worker ? `${f(trace.worker.max, 1)} ms (${trace.worker.count} tasks)` : '–'} |`
        : `| ${size.width} x ${size.height} | ${f(traced.seconds, 1)} s, ${f(traced.fps, 1)} | no CrRendererMain thread in the trace | | | | | | |`,
    );
  }
  lines.push('');
  const mains = runs.flatMap((r) => (r.trace.main ? [{ size: r.size, m: r.trace.main }] : []));
  if (mains.length) {
    const over = mains.reduce((n, x) => n + x.m.over16, 0);
    const total = mains.reduce((n, x) => n + x.m.count, 0);
    const worst = mains.reduce((a, b) => (b.m.max > a.m.max ? b : a));
    const p99 = Math.max(...mains.map((x) => x.m.p99));
    lines.push(
      over === 0
        ? `So in the traced drags the goal, no main-thread task over 16 ms, was met: the longest of ${total} tasks took ${f(worst.m.max, 1)} ms (at ${worst.size.width} x ${worst.size.height}).`
        : `So in the traced drags the goal, no main-thread task over 16 ms, was not met: ${over} of ${total} tasks took longer (the longest ${f(worst.m.max, 1)} ms, at ${worst.size.width} x ${worst.size.height}), while 99 % took at most ${f(p99, 1)} ms.`,
    );
    const longTasks = runs.flatMap((r) => r.drag.longTasks);
    if (longTasks.length) {
      lines.push(
        `But the Long Tasks API saw ${longTasks.length} task${longTasks.length > 1 ? 's' : ''} over 50 ms in the untraced drags (the longest ${f(Math.max(...longTasks), 0)} ms; what ran in it: the long animation frames column).`,
      );
    }
    lines.push("These are wall times, so they are upper bounds on the main thread's own work too. They include");
    lines.push('waiting: in `BeginMainFrame::commit` (`ProxyMain::BeginMainFrame::commit`) the main thread blocks');
    lines.push("until the compositor thread has taken the frame's commit (`WaitForCommitCompletion`), and the");
    lines.push('compositor is itself short of CPU here. And they include time the thread was descheduled while the');
    lines.push("two shared cores ran SwiftShader's raster threads, the worker and the browser. The longest task's");
    lines.push("parts are its time in requestAnimationFrame callbacks (`FireAnimationFrame`: the app's frame, with");
    lines.push('three.js\'s draw calls), style, layout, paint and that commit; "other" is the rest of it. "Main');
    lines.push('thread busy" is the tasks\' summed wall time over the traced drag.');
    const cpuSane = mains.every((x) => x.m.cpuMs !== undefined && x.m.cpuOverWall === 0 && x.m.cpuMs <= x.m.busyMs);
    if (cpuSane) {
      lines.push(
        `The tasks' thread CPU time (the trace's \`tdur\`, a rough figure on this VM) sums to ${mains.map((x) => `${f(x.m.cpuMs!, 0)} ms of ${f(x.m.busyMs, 0)} ms wall at ${x.size.width} x ${x.size.height}`).join(', ')}.`,
      );
    } else {
      const bad = mains.reduce((n, x) => n + x.m.cpuOverWall, 0);
      const why = [
        ...(mains.some((x) => x.m.cpuMs === undefined) ? ['not every task has one'] : []),
        ...(bad ? [`${bad} tasks report more CPU time than wall time`] : []),
      ];
      lines.push(
        `The trace's thread CPU times (\`tdur\`) are not used: on this VM they are unreliable${why.length ? ` (${why.join('; ')})` : ''}.`,
      );
    }
    lines.push("The worker's tasks do not block the main thread; its longest one is a bound on a drag step's solve.");
    if (runs.some((r) => !r.trace.marked)) lines.push('(The marks were missing from a trace: that row covers the whole trace.)');
    lines.push('');
  }
  lines.push('## What a drag frame costs without a GPU, before and after its reductions (measured by hand, 2026-12-23)');
  lines.push('');
  lines.push('Before: every other faint copy (25 of 49) at 0.6 of the resolution, the panels redrawn at every');
  lines.push('drag step in the same task as its frame. After: at most 16 copies (13 of 49) at 0.5, the panels');
  lines.push("after the frame and at most every 500 ms (the last step's result always), the caption placed only");
  lines.push('when it changes (it forced a layout at every step). The same scripted drag as above at 800 x 500,');
  lines.push('the two production builds one after the other in one browser (so under the same load, which was');
  lines.push("high: 6 to 15 on two cores), with the processor time of the browser's processes from /proc:");
  lines.push('');
  lines.push('| build | load | frames per second | latency median / 90 % | processor time per frame (all processes / GPU process) |');
  lines.push('|---|---|---|---|---|');
  lines.push('| before | 11.6 | 2.6 | 634 / 860 ms | 171 ms / – |');
  lines.push('| after | 12.0 | 3.0 | 578 / 911 ms | 156 ms / – |');
  lines.push('| after, again | 6.4 | 2.9 | 585 / 795 ms | 156 ms / 120 ms |');
  lines.push('| after, embedded (`?embed=1`: no panel) | 8.8 | 3.4 | 488 / 825 ms | 131 ms / 109 ms |');
  lines.push('| after, at 0.25 of the resolution (a trial, not kept) | 6.8 | 4.8 | 309 / 557 ms | 135 ms / 102 ms |');
  lines.push('');
  lines.push('So the reductions save about a tenth of the processor time per frame (171 to 156 ms). The rest is');
  lines.push("mostly Chromium's GPU process (SwiftShader running the WebGL calls and compositing the");
  lines.push("page), about 100 ms a frame; the page's own thread and the worker together take about 30 ms. On this");
  lines.push('shared machine the frame rate and the latency follow the load more than the build (each row is one');
  lines.push('run: the 0.25 row, taken at another load than the others, did not show what a quarter of the pixels');
  lines.push('saves; the paired measurements below do).');
  lines.push('The whole benchmark run before these changes (on 2026-12-23, load 4.4 before it and 15.7 after it)');
  lines.push('measured in its untraced drags 3.6 frames per second and a latency of 435 / 735 ms (median / 90 %)');
  lines.push('at 800 x 500, 1.6 and 1103 / 1734 ms at 1280 x 720; the tables above are the run after them.');
  lines.push('');
  lines.push('## What the GPU process does in a drag frame (measured by hand, 2026-12-23)');
  lines.push('');
  lines.push("The production build in the benchmark's headless Chromium at 800 x 500, with the view's objects");
  lines.push("reachable from the page for the trial (a build of its own, not the app's). Frames drawn back to");
  lines.push('back as in a drag (the gesture on: 0.5 of the resolution, 13 faint copies, 20 draw calls, 28235');
  lines.push('triangles and 1920 grid lines in the scene, the inset included), without solves; the processor time');
  lines.push("of the browser's processes (utime + stime from /proc) over 20 frames. Each change is measured");
  lines.push('against the frame as it is just before it in the same page, 3 such pairs a change, their medians;');
  lines.push('load average 6.7 to 9.8 on the two cores. A pair with nothing changed differed by up to 27 ms: a');
  lines.push('change below that is not measurable here by itself, only where it repeats.');
  lines.push('');
  lines.push('What the renderer sets: no shadows at all (`shadowMap` off, no light casts one: there are none to');
  lines.push('skip), no multisampling in software rendering (`antialias` false since before), no');
  lines.push('`preserveDrawingBuffer`, pixel ratio 1, CSS `backdrop-filter` and `box-shadow` off in software rendering');
  lines.push("(since before). By thread, in a drag frame of 158 ms in the GPU process: SwiftShader's two worker");
  lines.push("threads 120 ms, the GPU main thread (the command decoder, ANGLE) 35 ms, the display compositor's");
  lines.push('thread (viz) 3 ms: compositing the page is not where the time goes.');
  lines.push('');
  lines.push('| what the frame draws | GPU process ms/frame | all processes ms/frame | frames per second |');
  lines.push('|---|---|---|---|');
  lines.push('| a bare page: one WebGL canvas, cleared each frame (800 x 500, 400 x 250 or 200 x 125: the same) | 12-15 | 14-17 | 30 |');
  lines.push('| the same with a translucent panel of text over a third of it | 15 | 17 | 28 |');
  lines.push('| the same with 3 or 10 render-target clears a frame | 12-13 | 14 | 25-28 |');
  lines.push('| the app, nothing drawn at full resolution (no inset) | 31 | 36 | 18 |');
  lines.push('| the app, nothing drawn through the reduced-resolution path | 60 | 64 | 8 |');
  lines.push('| the app, a drag frame as it was | 107-130 | 111-135 | 3.7-5.0 |');
  lines.push('');
  lines.push('| change to the drag frame (paired) | GPU process ms/frame saved | calls, triangles after |');
  lines.push('|---|---|---|');
  lines.push('| nothing changed (the control) | -27.5 | 20, 28235 |');
  lines.push('| nothing drawn (scene and inset) | 61.5 (and 61.7 in another run) | 1, 1 |');
  lines.push('| no fixed surface (its mesh and grid lines) | 34.5 (34.2) | 18, 15435 |');
  lines.push("| the fixed surface from its coarse mesh (the ray casts', 7200 triangles) | 13.3 | 20, 22635 |");
  lines.push("| coarse fixed surface without grid lines, key bodies from the faint copies' mesh (kept, below) | 35.0 (12.3) | 19, 16995 |");
  lines.push('| no inset (6 draw calls) | 18.5 (8.3, 15.0) | 14, 24905 |');
  lines.push('| a quarter of the resolution instead of a half | 25.0 (11.0) | 20, 28235 |');
  lines.push('| the full resolution instead of a half (the 13 copies kept) | -15.5 (-32.3) | 19, 28234 |');
  lines.push('| the reduced frame copied to the canvas by `blitFramebuffer` instead of the output pass | -2.0 | 19, 28234 |');
  lines.push('| no key bodies / no faint copies / no curves / no markers | 12.0 / 8.0 / 9.5 / -26.0 | |');
  lines.push('| the panels hidden | 15.5 (-8.3) | 20, 28235 |');
  lines.push('| 98,000 more (degenerate) triangles in one draw call | -49.3 | 21, 126275 |');
  lines.push('| 20 more draw calls (spheres, tiny / full size) | 14.0 / -8.0 | 40, 38635 |');
  lines.push('| an opaque canvas (`alpha: false`) or a `desynchronized` one (runs of their own) | within the noise | |');
  lines.push('');
  lines.push("So the GPU process's ~100 ms of a drag frame is: about 13 ms that any WebGL frame costs there");
  lines.push("(handing the canvas to the compositor and compositing it, whatever the canvas' size), about 18");
  lines.push("more that the app's frame costs with nothing drawn, about 30 for the reduced-resolution path itself");
  lines.push("(the second render target and the output pass at the canvas' size; drawing into the canvas at the");
  lines.push('full resolution instead costs 15 to 32 ms more, so the path pays), and about 60 for what the scene');
  lines.push('and the inset draw: the fixed surface the most (about 34 ms), the inset, the key bodies, the copies,');
  lines.push('the curves under 20 ms each. Triangles cost about 0.5 ms per thousand (SwiftShader sets each up on');
  lines.push('the processor), draw calls next to nothing, pixels some (a quarter of them instead of a half saves');
  lines.push('11 to 25 ms). The load inflates it all: the same frame took 105 ms at a load of 7 and 170 at 10');
  lines.push("(SwiftShader's workers wait for each other on two busy cores).");
  lines.push('');
  lines.push("Kept: a gesture's frames draw the fixed surface from its coarse tessellation (the one drags are");
  lines.push("raycast against), without its grid lines, and the bodies at the key poses from the faint copies'");
  lines.push("mesh: 11240 triangles fewer of 28235 (web/src/render/drag-detail.ts; swapped in for the frame's draw");
  lines.push('only, so a still frame, a snapshot, an export or a ray cast never sees them). Not kept: a quarter');
  lines.push("of the resolution (it saves but makes the drag's frames blurred), the inset hidden while dragging");
  lines.push('(it follows the drag), no multisampling (already off), shadows (there are none).');
  lines.push('');
  lines.push('The scripted drag above on the two production builds (before: main; after: with the coarser');
  lines.push('meshes), one after the other in one browser, twice, at 800 x 500 (latency and frames per second as');
  lines.push('above; processor time per frame from /proc):');
  lines.push('');
  lines.push('| build | load | frames per second | latency median / 90 % | GPU process ms/frame | all processes ms/frame |');
  lines.push('|---|---|---|---|---|---|');
  lines.push('| before (first) | 12.1 | 2.7 | 589 / 945 ms | 145.9 | 190.5 |');
  lines.push('| after (first) | 10.1 | 3.1 | 531 / 733 ms | 140.6 | 187.3 |');
  lines.push('| before (second) | 9.1 | 2.4 | 719 / 1009 ms | 147.9 | 192.3 |');
  lines.push('| after (second) | 11.0 | 3.3 | 465 / 702 ms | 109.0 | 146.8 |');
  lines.push(
    '| before, against itself (a control run earlier, the same build twice) | 6.1-8.9 | 2.9-3.2 | 516-586 / 756-808 ms | 125.2-144.4 | 163.7-186.7 |',
  );
  lines.push('');
  lines.push('Medians, before to after: 2.5 to 3.2 frames per second, latency 654 to 498 ms (90 %: 977 to 718), GPU process');
  lines.push('147 to 125 ms a frame, all processes 191 to 167: about 15 % less processor time per frame, at a load of');
  lines.push('about 10 (the control pair of one build against itself differed by up to 7 ms a frame and 70 ms of latency).');
  lines.push('The whole benchmark run after this change (the tables above: load 6.4 before it, 2.5 after it) against');
  lines.push('the one before it (load 3.8 before, 8.2 after): 6.6 against 3.8 frames per second and 224 against 430 ms');
  lines.push('latency (median) at 800 x 500, 5.2 against 1.9 and 332 against 920 ms at 1280 x 720. Most of that is the');
  lines.push('lower load; the paired drags above are the comparison under the same load.');
  lines.push('');
  lines.push("## Where a drag step's latency goes (measured by hand, 2026-12-24)");
  lines.push('');
  lines.push('The scripted drag above at 800 x 500 on a machine nearly to itself (load 2.4), twice, with');
  lines.push("timestamps taken in the page for every step (the pointer event's own time, the drag request sent,");
  lines.push("the worker's answer, the result set in the view, each frame's script) and removed again after:");
  lines.push('');
  lines.push('| part of a step | median, first run | median, second run |');
  lines.push('|---|---|---|');
  lines.push('| the pointer event to its handler (Chromium dispatches pointer moves aligned with animation frames) | 29.8 ms | 23.7 ms |');
  lines.push('| the drag request to its answer (projection, key poses and solve in the worker) | 12.8 ms | 11.4 ms |');
  lines.push('| the result set in the view to the start of the frame that draws it | 50.7 ms | 46.6 ms |');
  lines.push("| that frame's script (three.js's draw calls; the drawing itself is the GPU process's) | 2.7 ms | 2.3 ms |");
  lines.push('| frames for the 150 steps; interval between frames | 163; 67.6 ms | 160; 62.7 ms |');
  lines.push('');
  lines.push("So every frame draws a new step and none is drawn in vain, and a step's result waits most of a");
  lines.push("frame interval for its frame: the next animation frame comes only once SwiftShader's GPU process");
  lines.push('has finished the one before (see above). The latency is about one and a half frame intervals: the');
  lines.push('wait for the frame boundary at which the pointer move is dispatched, then for the frame after the');
  lines.push('answer; only a cheaper frame in software rendering would shorten it. The build of 2026-12-13');
  lines.push('(`d0f14a6`), measured by the same benchmark on the same');
  lines.push('machine minutes apart: 13.9 frames per second and 54 / 67 ms latency at 800 x 500 (frames median');
  lines.push('1), 9.2 and 89 / 105 ms at 1280 x 720; this build, 16.2 and 81 / 123 ms, 10.3 and 153 / 201 ms');
  lines.push('(frames median 2): more frames a second, and more often a frame between a step and the one that');
  lines.push("shows it. Why the older build's steps more often caught the next frame was not found.");
  lines.push('');
  lines.push('Kept since: in software rendering a drag step holds the next frame until its answer is back, at');
  lines.push('most 40 ms from the first step held since the last frame (`FrameLoop.hold`, `HOLD_MAX_MS`;');
  lines.push('web/src/render/frame-loop.ts). The animation frames in between draw nothing, so the GPU process is');
  lines.push('idle when the answer comes and its frame starts at once. The scripted drag, with and without the');
  lines.push('hold, alternating, four drags each (load 3-4):');
  lines.push('');
  lines.push('| viewport | with the hold: latency median / 90 %, frames per second | without: latency, frames per second |');
  lines.push('|---|---|---|');
  lines.push('| 800 x 500 | 48-67 / 95-153 ms, 10.7-15.0 | 107-126 / 148-180 ms, 11.5-13.0 |');
  lines.push('| 1280 x 720 | 105-177 / 208-298 ms, 6.6-8.9 | 176-194 / 233-270 ms, 8.2-8.9 |');
  lines.push('');
  lines.push('So the median latency is about halved at 800 x 500 and a quarter shorter at 1280 x 720, a step is');
  lines.push('drawn in the frame after its move (frames median 1, was 2), and the frame rate is about the same.');
  lines.push('');
  lines.push("Kept next: a drag's steps are sent from `pointerrawupdate` where the browser has it (Chromium),");
  lines.push('not from `pointermove`, which Chromium hands to the page aligned with animation frames, up to a');
  lines.push('frame after the move (web/src/interact/pointer.ts; `pointermove` keeps the hover). With the hold,');
  lines.push('with and without the raw updates, alternating, four drags each (load 1-3.6):');
  lines.push('');
  lines.push('| viewport | raw updates: latency median / 90 %, frames per second | pointermove: latency, frames per second |');
  lines.push('|---|---|---|');
  lines.push('| 800 x 500 | 29-36 / 53-58 ms, 13.8-14.7 | 56-67 / 106-142 ms, 11.1-13.2 |');
  lines.push('| 1280 x 720 | 66-91 / 107-138 ms, 7.7-9.7 | 110-169 / 220-274 ms, 6.5-8.6 |');
  lines.push('');
  lines.push('The median latency is about halved again, the 90th percentile too, and a step still shows in');
  lines.push('the frame after its move.');
  lines.push('');
  lines.push('## Build options of the WebAssembly (measured by hand, 2026-12-12)');
  lines.push('');
  lines.push('250 solves of the default scene in Node 20 (the same V8 as the worker), medians after 50 warm-ups:');
  lines.push('');
  lines.push('| wasm build | solve | size |');
  lines.push('|---|---|---|');
  lines.push('| profile `wasm` as it is (`opt-level = 3`, LTO, wasm-opt -O3) | 1.20 ms | 377 KB |');
  lines.push('| `opt-level = "s"` (CARGO_PROFILE_WASM_OPT_LEVEL=s) | 3.10 ms | 378 KB |');
  lines.push('| `-C target-feature=+simd128` (and wasm-opt --enable-simd) | 1.09 ms | 418 KB |');
  lines.push('');
  lines.push('So the profile keeps `opt-level = 3` ("s" is 2.6 times slower for no smaller file), and SIMD is');
  lines.push('on (`wasm/.cargo/config.toml`, wasm-opt `--enable-simd` in the bootstrap): 10 % faster, and every');
  lines.push('current browser has it. The solve times in the tables above were measured with it. Since');
  lines.push("2026-12-13 the solver reads numbers correctly rounded (serde_json's `float_roundtrip`: key poses come");
  lines.push('back bit for bit), which makes the file 448 KB; the solve time did not change.');
  lines.push('');
  const text = lines.join('\n');
  writeFileSync(`${ROOT}docs/benchmarks/web.md`, text);
  console.log(text);
});
