// The app embedded in a long course page: the wheel scrolls the page unless the view has focus
// or Ctrl is held (then it zooms, and a hint says so); `readonly=1` takes no edits but orbits;
// `reset=1` brings back the scene of the link.
import type { Frame, Page } from '@playwright/test';
import { ROUTED_PAGES, appFrame } from './frames';
import { expect, test } from './helpers';

test.use(ROUTED_PAGES);

/** A lecture page at its own origin with the app in an iframe between long paragraphs. */
async function lecture(page: Page, src: string): Promise<Frame> {
  await page.route('http://course.test/**', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><body style="margin:0;font:16px sans-serif">
        <div style="height:500px">Lecture notes before the figure.</div>
        <iframe id="app" src="${src}" style="width:640px;height:400px;border:0;display:block"></iframe>
        <div style="height:3000px">Lecture notes after the figure.</div></body>`,
    }),
  );
  await page.goto('http://course.test/lecture.html');
  const frame = await appFrame(page, src);
  await page.evaluate(() => window.scrollTo(0, 300));
  return frame;
}

/** Width on screen of key pose 1's body: grows when the view zooms in. */
async function keyWidth(frame: Frame): Promise<number> {
  return frame.evaluate(() => {
    const b = window.glide.debug.keyScreenBoxes()[0];
    return b.x1 - b.x0;
  });
}

/** The middle of the iframe, in page coordinates. */
async function middle(page: Page): Promise<{ x: number; y: number }> {
  const box = (await page.locator('#app').boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test('embedded, the wheel scrolls the page; it zooms with Ctrl held or once the view was clicked', async ({ page, baseURL }) => {
  const frame = await lecture(page, `${baseURL}?embed=1`);
  const m = await middle(page);
  const width0 = await keyWidth(frame);
  await page.mouse.move(m.x, m.y);
  await page.mouse.wheel(0, 240);
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(400);
  await expect(frame.getByTestId('wheel-hint')).toHaveClass(/shown/);
  expect(await keyWidth(frame)).toBeCloseTo(width0, 3);

  // Ctrl held: the view zooms in and the page stays.
  const m1 = await middle(page);
  await page.mouse.move(m1.x, m1.y);
  const scrolled = await page.evaluate(() => window.scrollY);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -120);
  await page.keyboard.up('Control');
  await frame.evaluate(() => window.glide.idle());
  await expect.poll(() => keyWidth(frame)).toBeGreaterThan(width0 * 1.1);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);

  // A click (away from the key poses: over a selected one the wheel turns it) gives the view
  // focus: now the plain wheel zooms (out) and the page stays.
  const zoomed = await keyWidth(frame);
  const box = (await page.locator('#app').boundingBox())!;
  await page.mouse.click(box.x + 24, box.y + 90);
  expect(await frame.evaluate(() => window.glide.selected())).toBeNull();
  await page.mouse.wheel(0, 240);
  await frame.evaluate(() => window.glide.idle());
  await expect.poll(() => keyWidth(frame)).toBeLessThan(zoomed * 0.9);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);
});

test('read-only: a drag and the keyboard change nothing and there is no history; orbiting still works', async ({ page, baseURL }) => {
  const frame = await lecture(page, `${baseURL}?embed=1&readonly=1`);
  const before = await frame.evaluate(() => window.glide.getScene());
  await expect(frame.getByTestId('undo')).toHaveCount(0);
  await expect(frame.getByTestId('redo')).toHaveCount(0);
  // Drag key pose 1's contact point: nothing moves but the camera (an orbit).
  const box = (await page.locator('#app').boundingBox())!;
  const pts = await frame.evaluate(() => window.glide.debug.keyScreenPoints());
  const from = { x: box.x + pts[0].x, y: box.y + pts[0].y };
  const width0 = await keyWidth(frame);
  const boxes0 = await frame.evaluate(() => window.glide.debug.keyScreenBoxes());
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 60, from.y + 30, { steps: 10 });
  await page.mouse.up();
  await frame.evaluate(() => window.glide.idle());
  expect(await frame.evaluate(() => window.glide.getScene())).toEqual(before);
  expect(await frame.evaluate(() => window.glide.selected())).toBeNull();
  const boxes1 = await frame.evaluate(() => window.glide.debug.keyScreenBoxes());
  expect(Math.abs(boxes1[1].x0 - boxes0[1].x0) + Math.abs(boxes1[1].y0 - boxes0[1].y0), 'the view orbited').toBeGreaterThan(5);
  // Keys: delete, turn, undo, add.
  await page.mouse.click(box.x + 20, box.y + box.height - 80);
  for (const key of ['Delete', ']', 'n', 'Control+z']) await page.keyboard.press(key);
  await frame.evaluate(() => window.glide.idle());
  expect(await frame.evaluate(() => window.glide.getScene())).toEqual(before);
  // The page may still set a scene.
  await frame.evaluate(async () => {
    const s = window.glide.getScene();
    await window.glide.setScene({ ...s, steps: 2 });
  });
  expect((await frame.evaluate(() => window.glide.getScene())).steps).toBe(2);
  expect(width0).toBeGreaterThan(0);
});

test('reset brings back the scene of the link', async ({ page, baseURL }) => {
  const frame = await lecture(page, `${baseURL}?embed=1&reset=1#example=cutter-hypar`);
  const opened = await frame.evaluate(() => window.glide.getScene());
  expect(opened.fixed?.preset).toBe('hypar');
  await frame.evaluate(async () => window.glide.loadExample('gripper-open'));
  expect((await frame.evaluate(() => window.glide.getScene())).mode).toBe('motion');
  await frame.getByTestId('reset').click();
  await expect.poll(() => frame.evaluate(() => window.glide.getScene())).toEqual(opened);
});
