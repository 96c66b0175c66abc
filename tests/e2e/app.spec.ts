// The first end-to-end slice: the app loads its solver worker, draws the default scene (the
// toroidal cutter at four key poses over the wave), and redraws when the panel changes it.
import {
  amberPixels,
  bluePixels,
  capture,
  changedFraction,
  choose,
  drawnFraction,
  expect,
  keyBoxes,
  openApp,
  test,
} from './helpers';

test.describe('default scene', () => {
  test('the worker answers and the fixed surface and the cutter at each key pose are drawn', async ({ page }) => {
    await openApp(page);
    const status = page.getByTestId('status');
    await expect(status).toHaveAttribute('data-worker', 'ready');
    await expect(status).toContainText('solver ready');

    const scene = await page.evaluate(() => window.glide.getScene());
    expect(scene).toMatchObject({ mode: 'glide', fixed: { preset: 'wave' }, moving: { preset: 'cutter' } });
    expect(scene.contacts).toHaveLength(4);

    const img = await capture(page);
    expect(drawnFraction(img)).toBeGreaterThan(0.2);
    expect(bluePixels(img) / (img.width * img.height)).toBeGreaterThan(0.15);

    // A body at each key pose, each where the view says it is.
    const boxes = await keyBoxes(page);
    expect(boxes).toHaveLength(4);
    for (const [i, box] of boxes.entries()) {
      expect(box.x1 - box.x0, `key pose ${i} on screen`).toBeGreaterThan(10);
      expect(amberPixels(img, box), `amber pixels of key pose ${i}`).toBeGreaterThan(150);
    }
    // And nowhere else: the amber is all inside those boxes.
    const inside = boxes.reduce((n, b) => n + amberPixels(img, b), 0);
    expect(amberPixels(img)).toBeLessThanOrEqual(inside);
  });

  test('the status line shows what the solver said about the scene', async ({ page }) => {
    await openApp(page);
    const outcome = await page.evaluate(() =>
      window.glide.solved().then(
        (r) => ({ ok: true as const, levels: r.levels.length }),
        (e: Error) => ({ ok: false as const, message: e.message }),
      ),
    );
    const status = page.getByTestId('status');
    if (outcome.ok) {
      await expect(status).toHaveAttribute('data-solve', 'ok');
      await expect(page.getByTestId('solve-message')).toContainText('solved in');
      expect(outcome.levels).toBe(5);
    } else {
      // A mode without a solver yet (or a refusal) is shown, and the scene is still drawn.
      await expect(status).toHaveAttribute('data-solve', 'error');
      await expect(page.getByTestId('solve-message')).toHaveText(outcome.message);
      expect(drawnFraction(await capture(page))).toBeGreaterThan(0.2);
    }
  });

  test('a scene that fails validation is refused with the field named, and the scene is kept', async ({ page }) => {
    await openApp(page);
    const before = await page.evaluate(() => window.glide.getScene());
    const message = await page.evaluate(async () => {
      const bad = window.glide.getScene();
      bad.contacts![1].fixed_uv = [9, 0];
      return window.glide.setScene(bad).then(
        () => 'accepted',
        (e: Error) => e.message,
      );
    });
    expect(message).toMatch(/contacts\[1\]\.fixed_uv/);
    expect(await page.evaluate(() => window.glide.getScene())).toEqual(before);
  });

  test('orbiting with the mouse moves the camera and redraws', async ({ page }) => {
    await openApp(page);
    const before = await capture(page);
    const box = (await page.locator('#view').boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.6);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.55, { steps: 8 });
    await page.mouse.up();
    await page.waitForTimeout(600); // damping settles
    await page.evaluate(() => window.glide.idle());
    expect(changedFraction(before, await capture(page))).toBeGreaterThan(0.05);
  });
});

test.describe('panel', () => {
  test('choosing another fixed surface re-tessellates and redraws, key poses on the new surface', async ({ page }) => {
    await openApp(page);
    const before = await capture(page);
    await choose(page, 'fixed-preset', 'ellipsoid');
    const scene = await page.evaluate(() => window.glide.getScene());
    expect(scene.fixed.preset).toBe('ellipsoid');
    for (const c of scene.contacts!) expect(Math.abs(c.fixed_uv[1])).toBeLessThan(Math.PI / 2);

    const after = await capture(page);
    expect(changedFraction(before, after)).toBeGreaterThan(0.1);
    expect(bluePixels(after) / (after.width * after.height)).toBeGreaterThan(0.1);
    const boxes = await keyBoxes(page);
    expect(boxes).toHaveLength(4);
    // Key poses lie around the ellipsoid: some may be behind it, most must show.
    const visible = boxes.filter((b) => amberPixels(after, b) > 100).length;
    expect(visible).toBeGreaterThanOrEqual(2);
    await expect(page.getByTestId('status')).toHaveAttribute('data-worker', 'ready');
  });

  test('choosing another moving surface redraws the bodies at the key poses', async ({ page }) => {
    await openApp(page);
    const before = await capture(page);
    const boxesBefore = await keyBoxes(page);
    await choose(page, 'moving-preset', 'sphere');
    const scene = await page.evaluate(() => window.glide.getScene());
    expect(scene.moving).toEqual({ preset: 'sphere' });
    const after = await capture(page);
    const boxesAfter = await keyBoxes(page);
    // A unit sphere is much bigger than the cutter: the bodies' screen boxes grow.
    for (const [i, b] of boxesAfter.entries()) {
      const a = boxesBefore[i];
      expect(b.x1 - b.x0, `key pose ${i}`).toBeGreaterThan(1.5 * (a.x1 - a.x0));
    }
    expect(amberPixels(after)).toBeGreaterThan(2 * amberPixels(before));
    expect(changedFraction(before, after)).toBeGreaterThan(0.03);
  });

  test('switching to curve mode removes the bodies and the moving-surface choice', async ({ page }) => {
    await openApp(page);
    await expect(page.getByTestId('moving-preset')).toBeVisible();
    const before = await capture(page);
    await choose(page, 'mode', 'curve on surface');
    expect(await page.evaluate(() => window.glide.getScene().mode)).toBe('curve');
    await expect(page.getByTestId('moving-preset')).toBeHidden();
    const after = await capture(page);
    expect(amberPixels(before)).toBeGreaterThan(500);
    expect(amberPixels(after)).toBeLessThan(amberPixels(before) / 20);
    expect(bluePixels(after) / (after.width * after.height)).toBeGreaterThan(0.15);
    // And back: the key poses come back where they were.
    await choose(page, 'mode', 'gliding motion');
    expect(await page.evaluate(() => window.glide.getScene().contacts![3].fixed_uv)).toEqual([2.1, 1.2]);
    expect(amberPixels(await capture(page))).toBeGreaterThan(amberPixels(before) * 0.8);
  });
});
