// Details of the view: key labels behind a surface are drawn hollow; the inset's key points are
// dragged over the moving surface with the mouse (where each key pose touches with the tool);
// software rendering draws at a reduced resolution and fewer faint copies of the body while a
// drag runs, sharp and whole again after it. The tests at the default size share one page (a
// page opens in 6-8 s in software rendering), each a step, the orbits last; the framing beside
// the panel opens its own at its own size.
import { GESTURE_COPIES, gestureCopies } from '../../web/src/render/draw-quality';
import { drag, expect, keyPoint, onCanvas, openApp, result, settled, step, test, undoAll } from './helpers';

test('labels, the inset and the reduced resolution, on one page', async ({ page, problems }) => {
  // The budget of the four tests these steps were.
  test.setTimeout(4 * 60_000);
  await openApp(page);
  const opened = await page.evaluate(() => window.glide.getScene());

  await step(problems, 'a press in the inset away from its key points neither moves a key nor adds one', async () => {
    const before = await page.evaluate(() => window.glide.getScene());
    const inset = (await page.getByTestId('inset').boundingBox())!;
    const points = await page.evaluate(() => window.glide.debug.insetKeyPoints());
    const canvas = (await page.locator('#view').boundingBox())!;
    // A corner of the inset far from every key point.
    const corner = { x: inset.x + 12, y: inset.y + inset.height - 12 };
    for (const k of points) expect(Math.hypot(canvas.x + k.x - corner.x, canvas.y + k.y - corner.y)).toBeGreaterThan(30);
    await page.mouse.dblclick(corner.x, corner.y);
    await page.evaluate(() => window.glide.idle());
    expect(await page.evaluate(() => window.glide.getScene())).toEqual(before);
  });

  await step(problems, 'dragging a key point in the inset moves where that key pose touches on the moving surface', async () => {
    const before = await page.evaluate(() => window.glide.getScene());
    // The default keys all touch at the same point of the cutter: of the markers there, the
    // selected key's is picked.
    const handle = await keyPoint(page, 2);
    await page.mouse.click(handle.x, handle.y);
    await page.evaluate(() => window.glide.idle());
    const points = await page.evaluate(() => window.glide.debug.insetKeyPoints());
    expect(points.length).toBe(4);
    const inset = (await page.getByTestId('inset').boundingBox())!;
    const p = points.find((k) => k.index === 2)!;
    const from = await onCanvas(page, p);
    expect(from.x).toBeGreaterThan(inset.x);
    expect(from.x).toBeLessThan(inset.x + inset.width);
    const target = { x: from.x + 14, y: from.y - 18 };
    expect(target.y).toBeGreaterThan(inset.y);
    await drag(page, from, target, 10);

    const after = await page.evaluate(() => window.glide.getScene());
    const i = p.index;
    expect(await page.evaluate(() => window.glide.selected()), 'the dragged key is selected').toBe(i);
    const [a0, b0] = before.contacts![i].moving_uv;
    const [a1, b1] = after.contacts![i].moving_uv;
    expect(Math.hypot(a1 - a0, b1 - b0), 'the contact point on the moving surface moved').toBeGreaterThan(0.05);
    // Only that: its contact point on the fixed surface and the other keys are as they were.
    expect(after.contacts![i].fixed_uv).toEqual(before.contacts![i].fixed_uv);
    expect(after.contacts![i].angle).toBe(before.contacts![i].angle);
    for (const k of [0, 1, 2, 3].filter((k) => k !== i)) expect(after.contacts![k]).toEqual(before.contacts![k]);

    // The motion is solved for the new contact and stays in contact.
    const r = await result(page);
    const final = r.levels[r.levels.length - 1];
    const key = final.contacts![i * 16].moving_uv;
    expect(key[0]).toBeCloseTo(a1, 9);
    expect(key[1]).toBeCloseTo(b1, 9);
    expect(r.stats.max_contact_gap!).toBeLessThan(1e-9);
  });
  await undoAll(page, opened);

  await step(problems, 'key labels hidden by the surface are drawn hollow, and come back when seen from above', async () => {
    const labels = page.locator('.key-label');
    await expect(labels).toHaveCount(4);
    // The default view looks down on the wave: every label is in front.
    expect(await page.evaluate(() => window.glide.debug.occludedLabels())).toBe(0);
    await expect(page.locator('.key-label.occluded')).toHaveCount(0);

    // Orbit under the surface with the mouse (a vertical drag over empty space): now the wave is
    // between the eye and every label above it.
    const box = (await page.locator('#view').boundingBox())!;
    const at = { x: box.x + box.width * 0.3, y: box.y + box.height * 0.22 };
    const orbit = async (dy: number) => {
      await drag(page, at, { x: at.x, y: at.y + dy }, 20);
      await settled(page); // the orbit's damping ends
    };
    await orbit(-420);
    await expect(page.locator('.key-label.occluded')).toHaveCount(4);
    await expect(page.locator('.key-label.occluded').first()).toHaveCSS('outline-style', 'dashed');
    // And back over it.
    await orbit(420);
    await expect(page.locator('.key-label.occluded')).toHaveCount(0);
  });

  await step(
    problems,
    'software rendering draws a drag at a reduced resolution with fewer faint copies and coarser meshes, and the view sharp and whole again after it',
    async () => {
      expect(await page.evaluate(() => window.glide.debug.software())).toBe(true); // SwiftShader here
      const copies = () => page.evaluate(() => window.glide.debug.levelCopies());
      const poses = async () => (await result(page)).levels.at(-1)!.poses!.length;
      // At rest every computed pose of the final level is drawn faint.
      const all = await poses();
      expect(all).toBeGreaterThan(GESTURE_COPIES);
      expect(await copies()).toBe(all);
      const from = await keyPoint(page, 1);
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      // A click draws at full resolution; a drag past its first frames at the reduced one.
      for (let k = 1; k <= 12; k++) {
        await page.mouse.move(from.x + 4 * k, from.y + 2 * k);
        await settled(page);
      }
      await page.evaluate(() => window.glide.idle());
      expect(await page.evaluate(() => window.glide.debug.resolutionScale())).toBeLessThan(1);
      // While dragging, a few copies spread over the motion (draw-quality.ts).
      expect(await copies()).toBe(gestureCopies(await poses()));
      expect(await copies()).toBeLessThan(await poses());
      // And the fixed surface and the key bodies from their coarser meshes (drag-detail.ts).
      const coarser = () => page.evaluate(() => window.glide.debug.coarserTriangles());
      expect(await coarser()).toBeGreaterThan(0);
      await page.mouse.up();
      await page.evaluate(() => window.glide.idle());
      expect(await page.evaluate(() => window.glide.debug.resolutionScale())).toBe(1);
      expect(await copies()).toBe(await poses());
      expect(await coarser()).toBe(0);
      // The same for an orbit.
      const box = (await page.locator('#view').boundingBox())!;
      const at = { x: box.x + box.width * 0.3, y: box.y + box.height * 0.22 };
      await page.mouse.move(at.x, at.y);
      await page.mouse.down();
      for (let k = 1; k <= 12; k++) {
        await page.mouse.move(at.x + 6 * k, at.y);
        await settled(page);
      }
      expect(await page.evaluate(() => window.glide.debug.resolutionScale())).toBeLessThan(1);
      expect(await copies()).toBeLessThan(await poses());
      await page.mouse.up();
      await settled(page);
      expect(await page.evaluate(() => window.glide.debug.resolutionScale())).toBe(1);
      expect(await copies()).toBe(await poses());
    },
  );
});

test('the scene is framed in the part of the view the panel leaves free', async ({ page }) => {
  await page.setViewportSize({ width: 1200, height: 720 });
  await page.goto('./#example=cutter-ellipsoid');
  await page.waitForFunction(() => window.glide !== undefined);
  await page.evaluate(() => window.glide.ready());
  await page.evaluate(() => window.glide.pause());
  await page.evaluate(() => window.glide.idle());
  const canvas = (await page.locator('#view').boundingBox())!;
  const panel = (await page.locator('#panel .lil-gui.lil-root').boundingBox())!;
  const boxes = await page.evaluate(() => window.glide.debug.keyScreenBoxes());
  expect(boxes).toHaveLength(4);
  // No key pose under the panel, and the scene's middle in the middle of the free part.
  for (const b of boxes) expect(canvas.x + b.x1).toBeLessThan(panel.x);
  const x0 = Math.min(...boxes.map((b) => b.x0));
  const x1 = Math.max(...boxes.map((b) => b.x1));
  const free = panel.x - canvas.x;
  expect(Math.abs((x0 + x1) / 2 - free / 2)).toBeLessThan(free * 0.15);

  // Closing the panel gives the scene the whole width again: it moves right.
  await page.locator('#panel .lil-gui.lil-root > .lil-title').click();
  await settled(page); // the panel folds up with a transition
  const after = await page.evaluate(() => window.glide.debug.keyScreenBoxes());
  const mid = (bs: typeof boxes) => (Math.min(...bs.map((b) => b.x0)) + Math.max(...bs.map((b) => b.x1))) / 2;
  expect(mid(after) - mid(boxes)).toBeGreaterThan(60);
});
