// Reading a Chromium trace (browser.startTracing / stopTracing, JSON trace event format) for the
// browser benchmark: the tasks of the page's main thread and of its worker, in wall time.
// Pure functions; times in milliseconds unless a name says otherwise.

/** The trace categories the benchmark records. */
export const TRACE_CATEGORIES = [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'v8',
  'toplevel',
  'blink',
  'blink.user_timing',
  'gpu',
  'cc',
  'viz',
];

/** One event of the JSON trace format (only the fields used here). */
export interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  /** Microseconds. */
  ts: number;
  /** Microseconds, 'X' events. */
  dur?: number;
  /** Thread CPU microseconds, 'X' events (unreliable on a busy VM). */
  tdur?: number;
  cat?: string;
  args?: Record<string, unknown>;
}

/** A timed slice on one thread: a complete ('X') event or a matched 'B'/'E' pair. */
export interface Slice {
  name: string;
  pid: number;
  tid: number;
  /** Microseconds. */
  ts: number;
  /** Microseconds. */
  dur: number;
  /** Thread CPU microseconds, where the trace has it. */
  tdur?: number;
}

export interface ThreadInfo {
  pid: number;
  tid: number;
  name: string;
}

/** The task wrapper: each task the scheduler runs is one of these (a nested 'RunTask' duplicates it). */
export const TASK_EVENT = 'ThreadControllerImpl::RunTask';
/** Wrappers left out of a task's breakdown: they only contain the work. */
export const WRAPPER_EVENTS = new Set(['RunTask', TASK_EVENT, 'ProxyMain::BeginMainFrame']);

/**
 * The events of the trace, whether it is an array or an object with `traceEvents`. Chromium writes
 * one event a line, so a trace too large for one string (a few hundred MB) is read line by line.
 */
export function parseTrace(json: string | Uint8Array): TraceEvent[] {
  const events: TraceEvent[] = [];
  const decoder = new TextDecoder();
  const line = (l: string) => {
    const t = l.trim().replace(/,$/, '');
    if (!t.startsWith('{') || !t.endsWith('}')) return;
    try {
      const e = JSON.parse(t) as Partial<TraceEvent>;
      if (typeof e.ph === 'string' && typeof e.name === 'string') events.push(e as TraceEvent);
    } catch {
      // the first or last line of the file, not an event
    }
  };
  if (typeof json === 'string') json.split('\n').forEach(line);
  else {
    for (let start = 0; start < json.length; ) {
      let end = json.indexOf(0x0a, start);
      if (end < 0) end = json.length;
      if (end > start) line(decoder.decode(json.subarray(start, end)));
      start = end + 1;
    }
  }
  if (events.length) return events;
  // Not one event a line: the whole file at once.
  const text = typeof json === 'string' ? json : decoder.decode(json);
  const data: unknown = JSON.parse(text.trim().replace(/,\s*$/, '') || '[]');
  const all = Array.isArray(data) ? data : (data as { traceEvents?: unknown }).traceEvents;
  return Array.isArray(all) ? (all as TraceEvent[]) : [];
}

/** Thread names from the 'M' (metadata) events named 'thread_name'. */
export function threadNames(events: readonly TraceEvent[]): ThreadInfo[] {
  const out = new Map<string, ThreadInfo>();
  for (const e of events) {
    if (e.ph === 'M' && e.name === 'thread_name') {
      const name = e.args?.name;
      if (typeof name === 'string') out.set(`${e.pid}:${e.tid}`, { pid: e.pid, tid: e.tid, name });
    }
  }
  return [...out.values()];
}

/** All slices of the trace: 'X' events and 'B'/'E' pairs matched per thread. */
export function slices(events: readonly TraceEvent[]): Slice[] {
  const out: Slice[] = [];
  const open = new Map<string, TraceEvent[]>();
  for (const e of events) {
    if (e.ph === 'X' && typeof e.dur === 'number') {
      out.push({ name: e.name, pid: e.pid, tid: e.tid, ts: e.ts, dur: e.dur, tdur: e.tdur });
    } else if (e.ph === 'B' || e.ph === 'E') {
      const key = `${e.pid}:${e.tid}`;
      const stack = open.get(key) ?? [];
      open.set(key, stack);
      if (e.ph === 'B') stack.push(e);
      else {
        const b = stack.pop();
        if (b) out.push({ name: b.name, pid: b.pid, tid: b.tid, ts: b.ts, dur: e.ts - b.ts });
      }
    }
  }
  return out;
}

/** The timestamp (µs) of the first event with this name, e.g. a performance.mark() of the page. */
export function markTime(events: readonly TraceEvent[], name: string): number | undefined {
  let t: number | undefined;
  for (const e of events) if (e.name === name && e.ph !== 'M' && (t === undefined || e.ts < t)) t = e.ts;
  return t;
}

const onThread = (s: Slice, t: ThreadInfo) => s.pid === t.pid && s.tid === t.tid;

/**
 * The page's renderer main thread and its dedicated worker: of several 'CrRendererMain' threads,
 * the one in the worker's process, else the one with the most tasks.
 */
export function pageThreads(
  threads: readonly ThreadInfo[],
  all: readonly Slice[],
): { main: ThreadInfo | undefined; worker: ThreadInfo | undefined } {
  const workers = threads.filter((t) => t.name === 'DedicatedWorker thread');
  const mains = threads.filter((t) => t.name === 'CrRendererMain');
  const taskCount = (t: ThreadInfo) => all.reduce((n, s) => n + (s.name === TASK_EVENT && onThread(s, t) ? 1 : 0), 0);
  const byTasks = <T extends ThreadInfo>(ts: T[]) =>
    ts
      .map((t) => ({ t, n: taskCount(t) }))
      .sort((a, b) => b.n - a.n)
      .map((x) => x.t);
  let main: ThreadInfo | undefined;
  const inWorkerPid = mains.filter((m) => workers.some((w) => w.pid === m.pid));
  if (mains.length === 1) main = mains[0];
  else if (inWorkerPid.length >= 1) main = byTasks(inWorkerPid)[0];
  else main = byTasks(mains)[0];
  const sameProcess = workers.filter((w) => main && w.pid === main.pid);
  const worker = byTasks(sameProcess.length ? sameProcess : workers)[0];
  return { main, worker };
}

/** The tasks (ThreadControllerImpl::RunTask) of a thread that lie inside [from, to] (µs). */
export function tasksOf(all: readonly Slice[], thread: ThreadInfo, from = -Infinity, to = Infinity): Slice[] {
  return all.filter((s) => s.name === TASK_EVENT && onThread(s, thread) && s.ts >= from && s.ts + s.dur <= to).sort((a, b) => a.ts - b.ts);
}

export interface Part {
  name: string;
  /** Total wall time of the events of that name in the breakdown, ms. */
  ms: number;
  count: number;
}

/**
 * Events the breakdown stops at even when they only contain other events: units of work with a
 * plain meaning (a requestAnimationFrame callback, a script call, style, layout, paint, waiting
 * for the compositor to take the commit).
 */
export const STOP_EVENTS = new Set([
  'FireAnimationFrame',
  'FunctionCall',
  'EventDispatch',
  'TimerFire',
  'UpdateLayoutTree',
  'Layout',
  'PrePaint',
  'Paint',
  'Layerize',
  'LayerTreeHost::WaitForCommitCompletion',
]);

interface Node {
  slice: Slice;
  children: Node[];
}

/** The events on the task's thread fully inside it, as a tree under the task. */
function eventTree(all: readonly Slice[], task: Slice): Node {
  const end = task.ts + task.dur;
  const inside = all
    .filter((s) => s !== task && s.pid === task.pid && s.tid === task.tid && s.ts >= task.ts && s.ts + s.dur <= end)
    .sort((a, b) => a.ts - b.ts || b.dur - a.dur); // a parent before its children
  const root: Node = { slice: task, children: [] };
  const stack: Node[] = [root];
  for (const s of inside) {
    while (stack.length > 1 && s.ts + s.dur > stack[stack.length - 1].slice.ts + stack[stack.length - 1].slice.dur) stack.pop();
    const node: Node = { slice: s, children: [] };
    stack[stack.length - 1].children.push(node);
    stack.push(node);
  }
  return root;
}

/**
 * What a task spent its time in: starting from the task, the breakdown goes down through the task
 * wrappers (WRAPPER_EVENTS) and through containers (events whose children cover at least `cover`
 * of them), and stops at events with time of their own, events of STOP_EVENTS and leaves; those
 * are summed by name, largest first. The task's time outside them is the caller's "rest".
 */
export function breakdown(all: readonly Slice[], task: Slice, cover = 0.9): Part[] {
  const parts: Slice[] = [];
  const visit = (n: Node, top: boolean) => {
    const inChildren = n.children.reduce((a, c) => a + c.slice.dur, 0);
    const down =
      top ||
      WRAPPER_EVENTS.has(n.slice.name) ||
      (!STOP_EVENTS.has(n.slice.name) && n.children.length > 0 && inChildren >= cover * n.slice.dur);
    if (down) for (const c of n.children) visit(c, false);
    else parts.push(n.slice);
  };
  visit(eventTree(all, task), true);
  const byName = new Map<string, Part>();
  for (const s of parts) {
    const p = byName.get(s.name) ?? { name: s.name, ms: 0, count: 0 };
    p.ms += s.dur / 1000;
    p.count += 1;
    byName.set(s.name, p);
  }
  return [...byName.values()].sort((a, b) => b.ms - a.ms);
}

/** What kind of task it is: the longest event inside it other than the task wrappers, e.g. ProxyMain::BeginMainFrame. */
export function taskKind(all: readonly Slice[], task: Slice): string | undefined {
  let kind: Slice | undefined;
  for (const s of all) {
    if (s === task || s.pid !== task.pid || s.tid !== task.tid || s.name === TASK_EVENT || s.name === 'RunTask') continue;
    if (s.ts >= task.ts && s.ts + s.dur <= task.ts + task.dur && (!kind || s.dur > kind.dur)) kind = s;
  }
  return kind?.name;
}

export interface TaskStats {
  count: number;
  /** Wall times, ms. */
  median: number;
  p99: number;
  max: number;
  over16: number;
  over50: number;
  /** Sum of the tasks' wall times, ms. */
  busyMs: number;
  /** Sum of the tasks' thread CPU times, ms, where every task has one; undefined otherwise. */
  cpuMs: number | undefined;
  /** Tasks whose CPU time exceeds their wall time (a sign that the CPU clock is off). */
  cpuOverWall: number;
  longest: Slice | undefined;
}

const sortedQuantile = (s: readonly number[], q: number) => (s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN);

export function taskStats(tasks: readonly Slice[]): TaskStats {
  const ms = tasks.map((t) => t.dur / 1000).sort((a, b) => a - b);
  const n = ms.length;
  const median = n ? (n % 2 ? ms[(n - 1) / 2] : (ms[n / 2 - 1] + ms[n / 2]) / 2) : NaN;
  let longest: Slice | undefined;
  for (const t of tasks) if (!longest || t.dur > longest.dur) longest = t;
  const withCpu = tasks.filter((t) => typeof t.tdur === 'number');
  return {
    count: n,
    median,
    p99: sortedQuantile(ms, 0.99),
    max: n ? ms[n - 1] : NaN,
    over16: ms.filter((x) => x > 16).length,
    over50: ms.filter((x) => x > 50).length,
    busyMs: ms.reduce((a, b) => a + b, 0),
    cpuMs: n && withCpu.length === n ? withCpu.reduce((a, t) => a + t.tdur!, 0) / 1000 : undefined,
    cpuOverWall: withCpu.filter((t) => t.tdur! > t.dur).length,
    longest,
  };
}

export interface DragTrace {
  /** The window analysed, ms (between the page's marks; the whole trace without them). */
  windowMs: number;
  marked: boolean;
  main: TaskStats | undefined;
  /** The longest main-thread task's kind, its biggest parts (see breakdown), and its time outside all its parts, ms. */
  mainKind: string | undefined;
  mainParts: Part[];
  mainRestMs: number;
  worker: TaskStats | undefined;
  threads: { name: string; count: number }[];
}

/** Everything the benchmark reports from one traced drag, between the marks `startMark` and `endMark`. */
export function analyseDrag(events: readonly TraceEvent[], startMark: string, endMark: string): DragTrace {
  const all = slices(events);
  const threads = threadNames(events);
  const t0 = markTime(events, startMark);
  const t1 = markTime(events, endMark);
  const marked = t0 !== undefined && t1 !== undefined && t1 > t0;
  const tasksAll = all.filter((s) => s.name === TASK_EVENT);
  const from = marked ? t0! : Math.min(...tasksAll.map((s) => s.ts));
  const to = marked ? t1! : Math.max(...tasksAll.map((s) => s.ts + s.dur));
  const { main, worker } = pageThreads(threads, all);
  const mainStats = main ? taskStats(tasksOf(all, main, from, to)) : undefined;
  const workerStats = worker ? taskStats(tasksOf(all, worker, from, to)) : undefined;
  const counts = new Map<string, number>();
  for (const s of tasksAll) {
    if (s.ts < from || s.ts + s.dur > to) continue;
    const name = threads.find((t) => onThread(s, t))?.name ?? `${s.pid}:${s.tid}`;
    counts.set(name, (counts.get(name) ?? 0) + 1);
  }
  const longest = mainStats?.longest;
  const parts = longest ? breakdown(all, longest) : [];
  return {
    windowMs: (to - from) / 1000,
    marked,
    main: mainStats,
    mainKind: longest && taskKind(all, longest),
    mainParts: parts.filter((p) => p.ms >= 0.05).slice(0, 5),
    mainRestMs: longest ? longest.dur / 1000 - parts.reduce((a, p) => a + p.ms, 0) : NaN,
    worker: workerStats,
    threads: [...counts].map(([name, count]) => ({ name, count })).sort((a, b) => b.count - a.count),
  };
}
