// Key times and approximation in the app (docs/timing.md, "In the app"): the timeline's key-time
// markers sit in proportion to the times; dragging one is one step (undone and redone), never
// past its neighbour, and makes the timing custom; the stiffness slider approximates (its end
// interpolates) and a pin keeps its key exact, the others off it; a glTF export's keyframes lie
// at the level times; the diagnostics plot is in time with key times, its key marks at the key
// times; a closed motion's period end has its own marker, dragged (one step, kept after the last
// key) and typed; the noisy example is smoothed. All on one page: each check is a step.
import type { Page } from '@playwright/test';
import { expect, openApp, openFolder, result, step, test, undoAll } from './helpers';

const scene = (page: Page) => page.evaluate(() => window.glide.getScene());
const idle = (page: Page) => page.evaluate(() => window.glide.idle());
const canUndo = (page: Page) => page.evaluate(() => [window.glide.canUndo(), window.glide.canRedo()]);

/** The centres (x, CSS pixels) of the key-time markers, in key order. */
async function markerXs(page: Page): Promise<number[]> {
  const boxes = await page.getByTestId('key-time').evaluateAll((els) => els.map((e) => e.getBoundingClientRect()));
  return boxes.map((b) => b.x + b.width / 2);
}

test('key times and approximation, on one page', async ({ page, problems }) => {
  test.setTimeout(4 * 60_000);
  await openApp(page);
  const opened = await scene(page);

  await step(problems, 'a marker per key, evenly spaced for uniform times; a drag is one step, clamped, undone and redone', async () => {
    const markers = page.getByTestId('key-time');
    await expect(markers).toHaveCount(4);
    for (let i = 0; i < 4; i++) await expect(markers.nth(i)).toHaveAttribute('data-index', String(i));
    const xs = await markerXs(page);
    const d = xs[1] - xs[0];
    expect(d).toBeGreaterThan(20);
    for (let i = 1; i < 4; i++) expect(Math.abs(xs[i] - xs[i - 1] - d)).toBeLessThan(1.5);

    const trackWidth = () => page.locator('#timeline .track').evaluate((e) => e.getBoundingClientRect().width);
    const track = await trackWidth();

    // Key 2 dragged far past key 3: it stops just before key 3's time.
    const box = (await markers.nth(1).boundingBox())!;
    const y = box.y + box.height / 2;
    await page.mouse.move(xs[1], y);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) await page.mouse.move(xs[1] + (k / 10) * (xs[3] - xs[1]), y);
    await page.mouse.up();
    await idle(page);
    const s1 = await scene(page);
    const times = s1.times as number[];
    expect(times).toHaveLength(4);
    expect([times[0], times[2], times[3]]).toEqual([0, 2, 3]);
    expect(times[1]).toBeGreaterThan(1.9);
    expect(times[1]).toBeLessThan(2);
    await expect(page.getByTestId('panel').getByTestId('undo')).toHaveAttribute('title', 'Undo: time of key pose 2');
    const r1 = await result(page);
    expect(r1.levels[0].times).toEqual(times);
    // The marker followed: now next to key 3's.
    const after = await markerXs(page);
    expect(after[2] - after[1]).toBeLessThan(0.1 * d);
    // The label's change from "0 %" to a time did not shorten the track under the pointer.
    expect(Math.abs((await trackWidth()) - track)).toBeLessThan(0.5);

    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    await idle(page);
    expect(await scene(page)).toEqual(opened);
    expect(await canUndo(page)).toEqual([false, true]);
    expect((await result(page)).levels[0].times).toEqual([0, 1, 2, 3]);
    expect(await page.evaluate(() => window.glide.redo())).toBe(true);
    await idle(page);
    expect(await scene(page)).toEqual(s1);
    expect(await canUndo(page)).toEqual([true, false]);
  });

  await step(problems, 'a glTF export puts its keyframes at the level times (seconds)', async () => {
    const { data, times, poses } = await page.evaluate(async () => {
      const glb = new Uint8Array(await window.glide.gltf());
      let s = '';
      for (let i = 0; i < glb.length; i += 0x8000) s += String.fromCharCode(...glb.subarray(i, i + 0x8000));
      const r = await window.glide.solved();
      const last = r.levels[r.levels.length - 1];
      return { data: btoa(s), times: last.times!, poses: last.poses! };
    });
    expect(times).toHaveLength(poses.length);
    const bytes = new Uint8Array(Buffer.from(data, 'base64'));
    const validator = await import('gltf-validator');
    expect((await validator.validateBytes(bytes)).issues.numErrors).toBe(0);
    const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
    const gltf = await new GLTFLoader().parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '');
    const clip = gltf.animations[0];
    for (const track of clip.tracks) {
      expect(track.times.length).toBe(times.length);
      // Stored as 32-bit floats.
      for (const [i, t] of times.entries()) expect(Math.abs(track.times[i] - t)).toBeLessThan(1e-6 * Math.max(1, t));
    }
    expect(clip.duration).toBeCloseTo(3, 5);
  });

  await step(problems, 'the timeline runs in the scene’s time: seeking half way is t = 1.5 of 3, playing moves on', async () => {
    await page.evaluate(() => window.glide.seek(0.5));
    await expect(page.getByTestId('timeline-label')).toHaveText('t = 1.50');
    await page.evaluate(() => window.glide.play());
    await expect(page.getByTestId('timeline-label')).not.toHaveText('t = 1.50');
    await page.evaluate(() => window.glide.pause());
    const t = Number((await page.getByTestId('timeline-label').textContent())!.slice(4));
    expect(t).toBeGreaterThan(1.5);
    expect(t).toBeLessThanOrEqual(3);
  });
  await undoAll(page, opened);

  await step(problems, 'a focused marker moves by a hundredth of the duration with the arrow keys', async () => {
    await page.getByTestId('key-time').nth(2).focus();
    await page.keyboard.press('ArrowLeft');
    await idle(page);
    const times = (await scene(page)).times as number[];
    expect(times.map((t) => Number(t.toFixed(12)))).toEqual([0, 1, 1.97, 3]);
    await expect(page.getByTestId('panel').getByTestId('undo')).toHaveAttribute('title', 'Undo: time of key pose 3');
  });
  await undoAll(page, opened);

  await step(problems, 'the timing control: chord times from the solver, markers placed by them', async () => {
    await openFolder(page, 'key times');
    await page.getByTestId('timing').locator('select').selectOption('chord');
    await idle(page);
    expect((await scene(page)).times).toBe('chord');
    const t = (await result(page)).levels[0].times!;
    const xs = await markerXs(page);
    const width = xs[3] - xs[0];
    for (let i = 1; i < 3; i++) expect(Math.abs((xs[i] - xs[0]) / width - (t[i] - t[0]) / (t[3] - t[0]))).toBeLessThan(0.02);
    await expect(page.getByTestId('timing')).toHaveAttribute('title', /chord/);
  });
  await undoAll(page, opened);

  await step(
    problems,
    'approximate: the slider approximates, a pinned key has deviation 0, the others more; its end interpolates',
    async () => {
      await openFolder(page, 'key times');
      const slider = page.getByTestId('approximate');
      await expect(slider).toHaveAttribute('title', /stiffness/);
      await slider.fill('0');
      await idle(page);
      expect((await scene(page)).approximate).toBe(1);
      await expect(page.getByTestId('approximate-value')).toHaveText('λ = 1.0');
      const pins = page.getByTestId('pin');
      await expect(pins).toHaveCount(4);
      await pins.nth(0).click();
      await idle(page);
      expect((await scene(page)).approximate).toEqual([null, 1, 1, 1]);
      await expect(pins.nth(0)).toHaveAttribute('aria-pressed', 'true');
      const d = (await result(page)).stats.key_deviation!;
      expect(d).toHaveLength(4);
      expect(d[0]).toBe(0);
      for (const x of d.slice(1)) expect(x).toBeGreaterThan(1e-4);
      const shown = page.getByTestId('key-deviation');
      await expect(shown).toHaveCount(4);
      await expect(shown.nth(0)).toHaveText('0');

      await slider.fill(await slider.getAttribute('max').then((m) => m!));
      await idle(page);
      expect((await scene(page)).approximate).toBeUndefined();
      await expect(page.getByTestId('approximate-value')).toHaveText('interpolate');
      await expect(pins.first()).toBeHidden();
      expect((await result(page)).stats.key_deviation).toBeUndefined();
    },
  );
  await undoAll(page, opened);

  await step(problems, 'a time typed out of order is refused by the solver naming times; the last motion stays', async () => {
    await openFolder(page, 'key times');
    const before = await result(page);
    await page.evaluate(() => window.glide.select(1));
    const field = page.getByTestId('key-time-value').locator('input');
    await field.fill('5');
    await field.press('Enter');
    await idle(page);
    expect((await scene(page)).times).toEqual([0, 5, 2, 3]);
    const status = await page.evaluate(() => window.glide.status());
    expect(status.solve).toBe('error');
    expect(status.solveText).toContain('times[2]: must be greater than times[1] = 5');
    await expect(page.locator('#status')).toContainText('times[2]');
    // The last motion is still the one drawn and described.
    const n = before.levels.at(-1)!.poses!.length;
    await expect(page.getByTestId('steps-output')).toContainText(`final level: ${n} poses`);
    await undoAll(page, opened);
    expect((await result(page)).levels.at(-1)!.poses).toEqual(before.levels.at(-1)!.poses);
  });

  await step(problems, 'with key times the diagnostics plot is in time: its x axis “time”, the key marks at the key times', async () => {
    await page.evaluate((s) => window.glide.setScene({ ...s, times: [0, 0.4, 2, 3] }), opened);
    await idle(page);
    await openFolder(page, 'diagnostics');
    // The plot is redrawn at most once a frame.
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    const plot = page.getByTestId('diag-plot');
    await expect(plot).toHaveAttribute('data-x-title', 'time · ▲ key poses');
    await expect(plot).toHaveAttribute('aria-label', /against time;/);
    await expect(page.getByTestId('plot-y-title')).toHaveText('↑ speed (length per unit time)');
    const marks = await page.evaluate(() => {
      const over = document.querySelector('[data-testid="diag-plot"] .u-over')!.getBoundingClientRect();
      return [...document.querySelectorAll<HTMLElement>('[data-testid="plot-key"]')].map((m) => {
        const r = m.getBoundingClientRect();
        return { at: (r.x + r.width / 2 - over.x) / over.width, title: m.title };
      });
    });
    expect(marks.map((m) => m.title)).toEqual(['key 1 at t = 0.000', 'key 2 at t = 0.400', 'key 3 at t = 2.000', 'key 4 at t = 3.000']);
    for (const [i, t] of [0, 0.4, 2, 3].entries()) expect(Math.abs(marks[i].at - t / 3), `key ${i + 1}`).toBeLessThan(0.02);
    // Uniform again: s along the motion.
    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    await idle(page);
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    await expect(plot).toHaveAttribute('data-x-title', /^s along the motion/);
    await expect(page.getByTestId('plot-key').nth(1)).toHaveAttribute('title', 'key 2 at s = 0.333');
  });
  await undoAll(page, opened);

  await step(problems, 'a closed motion’s period end has its own marker: dragged as one step, kept after the last key, typed', async () => {
    // Custom times from the start, so that the timeline's label (t = ...) keeps its width during the drag.
    await page.evaluate((s) => window.glide.setScene({ ...s, closed: true, times: [0, 1, 2, 3, 4] }), opened);
    await idle(page);
    const closed = await scene(page);
    const end = page.getByTestId('period-end');
    await expect(end).toBeVisible();
    await expect(end).toHaveAttribute('data-time', '4');
    await expect(page.getByTestId('key-time')).toHaveCount(4);
    const xs = await markerXs(page);
    const box = (await end.boundingBox())!;
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    // Evenly spaced: the period's end one key spacing after key 4.
    expect(Math.abs(x - xs[3] - (xs[3] - xs[2]))).toBeLessThan(1.5);
    const perUnit = xs[1] - xs[0];
    const dragTo = async (to: number) => {
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let k = 1; k <= 8; k++) await page.mouse.move(x + (k / 8) * (to - x), y);
      await page.mouse.up();
      await idle(page);
    };
    await dragTo(x + perUnit);
    const later = (await scene(page)).times as number[];
    expect(later.slice(0, 4)).toEqual([0, 1, 2, 3]);
    expect(later[4]).toBeGreaterThan(4.8);
    expect(later[4]).toBeLessThan(5.2);
    await expect(page.getByTestId('panel').getByTestId('undo')).toHaveAttribute('title', 'Undo: time of the period’s end');
    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    await idle(page);
    expect(await scene(page)).toEqual(closed);
    // Dragged far before key 4, it stops just after it.
    await dragTo(xs[0]);
    const clamped = (await scene(page)).times as number[];
    expect(clamped[4]).toBeGreaterThan(3);
    expect(clamped[4]).toBeLessThan(3.05);
    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    await idle(page);
    // Typed in the key times folder: the motion lasts the period (t_0 to the end).
    await openFolder(page, 'key times');
    const field = page.getByTestId('period-end-value').locator('input');
    await expect(field).toHaveValue('4');
    await expect(page.getByTestId('period-end-value')).toHaveAttribute('title', /period/);
    await field.fill('6');
    await field.press('Enter');
    await idle(page);
    expect((await scene(page)).times).toEqual([0, 1, 2, 3, 6]);
    await expect(end).toHaveAttribute('data-time', '6');
    await page.evaluate(() => window.glide.seek(0.5));
    await expect(page.getByTestId('timeline-label')).toHaveText('t = 3.00');
  });
  await undoAll(page, opened);

  await step(problems, 'the example of noisy poses is smoothed: pinned ends exact, the keys between near', async () => {
    await page.evaluate(() => window.glide.loadExample('gripper-noisy-smoothed'));
    const r = await result(page);
    const d = r.stats.key_deviation!;
    expect(d).toHaveLength(9);
    expect([d[0], d[8]]).toEqual([0, 0]);
    for (const x of d.slice(1, 8)) {
      expect(x).toBeGreaterThan(0);
      expect(x).toBeLessThan(0.5);
    }
    await expect(page.getByTestId('key-time')).toHaveCount(9);
  });
});
