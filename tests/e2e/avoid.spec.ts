// Collision-free gliding in the app (docs/avoid.md): *avoid collisions* and its clearance in the
// tool panel on the example of a long tool in a valley (toggled off, its collision run is back;
// on again, gone, every final pose keeping the clearance by the result), the poses the
// avoidance moved drawn in their own shade with their clearance on hover, a refused clearance
// said naming the field, the key rule (key poses may tilt) one undo step, and an obstacle
// added, dragged (one undo step), kept in a link and in the saved scene file, and deleted; a
// sphere's radius edited in the obstacles folder (one undo step, solved with it; a radius of 0
// refused naming the field; a box's corners likewise). All
// on one page: each check is a step.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import type { ResultJson } from '../../web/src/scene/types';
import { capture, choose, drag, expect, onCanvas, openApp, openFolder, result, step, test } from './helpers';

const EXAMPLE = 'avoid-long-tool-valley';

/** The clearance tolerance the result holds (docs/avoid.md: `1e-3 c + 1e-9`). */
const tolerance = (c: number) => 1e-3 * c + 1e-9;

const collisions = (r: ResultJson) => r.stats.problems.filter((p) => p.kind === 'collision');

/** Opens a panel folder by the test id of its element and its title. */
async function openPanelFolder(page: Page, id: string, title: string): Promise<void> {
  const head = page.getByTestId(id).getByText(title, { exact: true });
  if ((await head.getAttribute('aria-expanded')) !== 'true') await head.click();
  await expect(head).toHaveAttribute('aria-expanded', 'true');
}

/** Sets the avoid checkbox and waits for the app. */
async function setAvoid(page: Page, on: boolean): Promise<void> {
  await page.getByTestId('avoid').locator('input').setChecked(on);
  await page.evaluate(() => window.glide.idle());
}

/** Pixels within 40 of the CSS colour `hex` in each channel. */
function shadePixels(img: PNG, hex: string): number {
  const [r, g, b] = [1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16));
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    if (Math.abs(img.data[i] - r) < 40 && Math.abs(img.data[i + 1] - g) < 40 && Math.abs(img.data[i + 2] - b) < 40) n++;
  }
  return n;
}

/** Every pose the result's avoidance moved keeps the clearance; none collides. */
function expectClear(r: ResultJson): void {
  const a = r.stats.avoid!;
  expect(a, 'stats.avoid').toBeDefined();
  expect(collisions(r), 'collision runs').toEqual([]);
  expect(a.min_clearance!).toBeGreaterThanOrEqual(a.clearance - tolerance(a.clearance));
  expect(a.moved.length).toBe(a.active_poses);
  expect(a.moved.length).toBeGreaterThan(0);
  for (const m of a.moved) expect(m.clearance!, `pose ${m.pose}`).toBeGreaterThanOrEqual(a.clearance - tolerance(a.clearance));
}

test('avoid collisions, moved poses and obstacles, on one page', async ({ page, context, problems }) => {
  // Each avoiding solve of the valley runs its free glide too; a dozen solves in software WebGL.
  test.setTimeout(5 * 60_000);
  await openApp(page);
  await page.evaluate((name) => window.glide.loadExample(name), EXAMPLE);
  await openPanelFolder(page, 'tool-panel', 'tool');
  const opened = await page.evaluate(() => window.glide.getScene());
  const c = opened.avoid!.clearance!;

  await step(problems, 'the valley example opens avoided: every moved pose keeps the clearance, none collides', async () => {
    expect(opened.avoid).toEqual({ clearance: 0.05 });
    await expect(page.getByTestId('avoid').locator('input')).toBeChecked();
    await expect(page.getByTestId('clearance').locator('input')).toHaveValue(String(c));
    expectClear(await result(page));
    // The caption says how to toggle it.
    await expect(page.locator('.caption')).toContainText('Untick avoid collisions in the tool panel');
  });

  await step(problems, 'the moved poses are drawn in their own shade, their clearance in the tooltip', async () => {
    const r = await result(page);
    await page.evaluate(() => window.glide.debug.settled());
    const drawn = await page.evaluate(() => window.glide.debug.movedPoses());
    expect(drawn.poses).toEqual(r.stats.avoid!.moved.map((m) => m.pose));
    expect(shadePixels(await capture(page), drawn.color), 'pixels of the moved shade').toBeGreaterThan(50);
    // A hover over a moved copy names its pose and clearance.
    let tip = '';
    for (const p of drawn.points) {
      const at = await onCanvas(page, p);
      await page.mouse.move(at.x, at.y);
      await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
      tip = await page.evaluate(() => window.glide.debug.viewTooltip());
      if (tip) break;
    }
    expect(tip).toMatch(/^pose \d+, moved by the avoidance: clearance 0\.05\d* \(required 0\.05\)$/);
    await page.mouse.move(5, 5);
  });

  await step(problems, 'avoid off: the collision run is back; on again: gone, one undo step each', async () => {
    await setAvoid(page, false);
    expect((await page.evaluate(() => window.glide.getScene())).avoid).toBeUndefined();
    const free = await result(page);
    expect(free.stats.avoid).toBeUndefined();
    expect(collisions(free).length, 'the free glide collides').toBeGreaterThan(0);
    expect((await page.evaluate(() => window.glide.debug.movedPoses())).poses).toEqual([]);
    await setAvoid(page, true);
    expect((await page.evaluate(() => window.glide.getScene())).avoid).toEqual({ clearance: c });
    const avoided = await result(page);
    expectClear(avoided);
    // The diagnostics give the price of keeping clear.
    await openFolder(page, 'diagnostics');
    const ratio = Number(await page.getByTestId('stat-energy-ratio').textContent());
    expect(ratio).toBeCloseTo(avoided.stats.avoid!.energy_ratio, 4);
    expect(ratio).toBeGreaterThanOrEqual(1 - 1e-9);
    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    expect((await page.evaluate(() => window.glide.getScene())).avoid).toBeUndefined();
    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    expect(await page.evaluate(() => window.glide.getScene())).toEqual(opened);
  });

  await step(problems, 'a negative clearance is refused naming the field; scene and motion stay the last good ones', async () => {
    const before = await result(page);
    const input = page.getByTestId('clearance').locator('input');
    await input.fill('-0.1');
    await input.press('Enter');
    await page.evaluate(() => window.glide.idle());
    await expect(page.getByTestId('avoid-error')).toContainText('avoid.clearance');
    await expect(page.getByTestId('avoid-error')).toContainText('the value was not taken');
    await expect(input).toHaveValue(String(c));
    expect(await page.evaluate(() => window.glide.getScene())).toEqual(opened);
    expect((await result(page)).levels.at(-1)!.poses).toEqual(before.levels.at(-1)!.poses);
  });

  await step(problems, 'key poses may tilt: written as avoid.keys, one undo step; the keys are clear, so the motion stays', async () => {
    const before = await result(page);
    const keys = page.getByTestId('avoid-keys');
    await expect(keys).toHaveAttribute('title', /never its contact point/);
    await keys.locator('input').setChecked(true);
    await page.evaluate(() => window.glide.idle());
    expect((await page.evaluate(() => window.glide.getScene())).avoid).toEqual({ ...opened.avoid, keys: 'tilt' });
    const tilted = await result(page);
    expectClear(tilted);
    // The example's key poses keep the clearance: none tilts, the motion is the kept one.
    expect(tilted.levels.at(-1)!.poses).toEqual(before.levels.at(-1)!.poses);
    expect(await page.evaluate(() => window.glide.undo())).toBe(true);
    expect(await page.evaluate(() => window.glide.getScene())).toEqual(opened);
    await expect(keys.locator('input')).not.toBeChecked();
  });

  await step(
    problems,
    'an obstacle is added, drawn, dragged (undo puts it back), kept in a link, a file and a motion, deleted',
    async () => {
      await openPanelFolder(page, 'obstacles-panel', 'obstacles');
      await page.getByTestId('obstacle-add-sphere').locator('button').click();
      await page.evaluate(() => window.glide.idle());
      const added = await page.evaluate(() => window.glide.getScene());
      expect(added.obstacles).toHaveLength(1);
      const ball = added.obstacles![0];
      if (!('sphere' in ball)) throw new Error('a sphere was added');
      expect(ball.sphere.radius).toBeGreaterThan(0);
      // The caption folded, so that nothing of the page lies over the obstacle.
      await page.getByTestId('caption-name').click();
      await page.evaluate(() => window.glide.debug.settled());
      const [p] = await page.evaluate(() => window.glide.debug.obstacleScreenPoints());
      expect(p).toBeDefined();
      const over = await page.evaluate(({ x, y }) => {
        const r = document.querySelector('#view')!.getBoundingClientRect();
        return document.elementFromPoint(r.left + x, r.top + y)?.id;
      }, p);
      expect(over, 'the canvas under the obstacle').toBe('view');
      const from = await onCanvas(page, p);
      await drag(page, from, { x: from.x + 60, y: from.y - 40 });
      const dragged = await page.evaluate(() => window.glide.getScene());
      const moved = dragged.obstacles![0];
      if (!('sphere' in moved)) throw new Error('still a sphere');
      expect(moved.sphere.radius).toBe(ball.sphere.radius);
      expect(Math.hypot(...moved.sphere.center.map((x, k) => x - ball.sphere.center[k]))).toBeGreaterThan(0.05);
      const drawnAt = (await page.evaluate(() => window.glide.debug.obstacleScreenPoints()))[0];
      expect(Math.hypot(drawnAt.x - p.x - 60, drawnAt.y - p.y + 40)).toBeLessThan(8);
      // One step for the whole drag: undo puts it back where it was added, redo where it went.
      expect(await page.evaluate(() => window.glide.undo())).toBe(true);
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(added);
      expect(await page.evaluate(() => window.glide.redo())).toBe(true);
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(dragged);
      // The result checks the final poses against it.
      const r = await result(page);
      expect(r.stats.avoid).toBeDefined();
      // A link reopens the scene with the obstacle, bit for bit.
      const link = await page.evaluate(() => window.glide.link());
      const p2 = await context.newPage();
      await p2.goto(link);
      await p2.waitForFunction(() => window.glide !== undefined);
      await p2.evaluate(() => window.glide.ready());
      await p2.evaluate(() => window.glide.idle());
      expect(await p2.evaluate(() => window.glide.getScene())).toEqual(dragged);
      expect(await p2.evaluate(() => window.glide.debug.obstacleScreenPoints())).toHaveLength(1);
      await p2.close();
      // The saved scene file holds it too, and opens back to the same scene.
      await openFolder(page, 'share & export');
      const [d] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-scene').click()]);
      const text = readFileSync((await d.path())!, 'utf8');
      expect(JSON.parse(text)).toEqual(dragged);
      await page.evaluate((t) => window.glide.setScene(JSON.parse(t)), text);
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(dragged);
      // A rigid-body motion keeps the obstacle and draws it, and is solved with it.
      await choose(page, 'mode', 'rigid-body motion');
      const motion = await page.evaluate(() => window.glide.getScene());
      expect(motion.mode).toBe('motion');
      expect(motion.obstacles).toEqual(dragged.obstacles);
      expect(motion.avoid).toBeUndefined();
      await expect(page.getByTestId('obstacles-panel')).toBeVisible();
      expect(await page.evaluate(() => window.glide.debug.obstacleScreenPoints())).toHaveLength(1);
      expect((await result(page)).mode).toBe('motion');
      expect(await page.evaluate(() => window.glide.undo())).toBe(true);
      await page.evaluate(() => window.glide.idle());
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(dragged);
      await page.getByTestId('obstacle-delete-0').click();
      await page.evaluate(() => window.glide.idle());
      expect((await page.evaluate(() => window.glide.getScene())).obstacles).toBeUndefined();
      expect(await page.evaluate(() => window.glide.debug.obstacleScreenPoints())).toEqual([]);
    },
  );

  await step(
    problems,
    'a sphere’s radius is edited (one undo step, solved with it); a radius of 0 is refused naming the field; a box’s corners likewise',
    async () => {
      const before = await page.evaluate(() => window.glide.getScene());
      await openPanelFolder(page, 'obstacles-panel', 'obstacles');
      await page.getByTestId('obstacle-add-sphere').locator('button').click();
      await page.evaluate(() => window.glide.idle());
      const added = await page.evaluate(() => window.glide.getScene());
      const ball = added.obstacles![0];
      if (!('sphere' in ball)) throw new Error('a sphere was added');
      await expect(page.getByTestId('obstacle-edit')).toHaveValue('0');
      const radius = page.getByTestId('obstacle-radius');
      await expect(radius).toHaveAttribute('title', /radius/);
      await expect(page.getByTestId('obstacle-min-x')).toBeHidden();
      const input = radius.locator('input');
      await expect(input).toHaveValue(String(ball.sphere.radius));
      const r2 = Number((ball.sphere.radius * 1.5).toPrecision(3));
      await input.fill(String(r2));
      await input.press('Enter');
      await page.evaluate(() => window.glide.idle());
      const resized = await page.evaluate(() => window.glide.getScene());
      expect(resized.obstacles).toEqual([{ sphere: { center: ball.sphere.center, radius: r2 } }]);
      await expect(page.getByTestId('panel').getByTestId('undo')).toHaveAttribute('title', 'Undo: obstacle 1 (sphere): radius');
      // Solved with the bigger sphere.
      const r = await result(page);
      expect(r.stats.avoid).toBeDefined();
      expect((await page.evaluate(() => window.glide.status())).solve).not.toBe('error');
      // Refused: said naming the field, the field back to the last good radius, the scene unchanged.
      await input.fill('0');
      await input.press('Enter');
      await page.evaluate(() => window.glide.idle());
      await expect(page.getByTestId('obstacle-error')).toContainText('obstacles[0].sphere.radius');
      await expect(page.getByTestId('obstacle-error')).toContainText('the value was not taken');
      await expect(input).toHaveValue(String(r2));
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(resized);
      // One undo step puts the radius back.
      expect(await page.evaluate(() => window.glide.undo())).toBe(true);
      await page.evaluate(() => window.glide.idle());
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(added);
      await expect(input).toHaveValue(String(ball.sphere.radius));
      expect(await page.evaluate(() => window.glide.undo())).toBe(true);
      await page.evaluate(() => window.glide.idle());
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(before);

      // A box: its corners typed; a min above its max refused naming the field.
      await page.getByTestId('obstacle-add-box').locator('button').click();
      await page.evaluate(() => window.glide.idle());
      const boxed = await page.evaluate(() => window.glide.getScene());
      const box = boxed.obstacles![0];
      if (!('box' in box)) throw new Error('a box was added');
      await expect(radius).toBeHidden();
      const minX = page.getByTestId('obstacle-min-x').locator('input');
      await expect(minX).toHaveValue(String(box.box.min[0]));
      await minX.fill(String(box.box.max[0] + 1));
      await minX.press('Enter');
      await page.evaluate(() => window.glide.idle());
      await expect(page.getByTestId('obstacle-error')).toContainText('obstacles[0].box.min');
      await expect(minX).toHaveValue(String(box.box.min[0]));
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(boxed);
      const maxZ = page.getByTestId('obstacle-max-z').locator('input');
      const z = Number((box.box.max[2] + 0.5).toPrecision(4));
      await maxZ.fill(String(z));
      await maxZ.press('Enter');
      await page.evaluate(() => window.glide.idle());
      expect((await page.evaluate(() => window.glide.getScene())).obstacles).toEqual([
        { box: { min: box.box.min, max: [box.box.max[0], box.box.max[1], z] } },
      ]);
      await expect(page.getByTestId('panel').getByTestId('undo')).toHaveAttribute('title', 'Undo: obstacle 1 (box): max z');
      expect(await page.evaluate(() => window.glide.undo())).toBe(true);
      expect(await page.evaluate(() => window.glide.undo())).toBe(true);
      await page.evaluate(() => window.glide.idle());
      expect(await page.evaluate(() => window.glide.getScene())).toEqual(before);
    },
  );
});
