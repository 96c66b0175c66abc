// Pictures of the view: `glide.snapshot({width, height})` gives a PNG of exactly that size,
// drawn off screen (the canvas on screen keeps its size), showing the scene.
import { PNG } from 'pngjs';
import { amberPixels, bluePixels, drawnFraction, expect, openApp, test } from './helpers';

test('snapshot: a PNG of exactly the asked size, for slides, with the scene in it', async ({ page }) => {
  await openApp(page);
  const canvasBefore = await page.locator('#view').evaluate((c: HTMLCanvasElement) => [c.width, c.height]);
  const b64 = await page.evaluate(async () => {
    const blob = await window.glide.snapshot({ width: 3840, height: 2160 });
    const bytes = new Uint8Array(await blob.arrayBuffer());
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return { type: blob.type, data: btoa(s) };
  });
  expect(b64.type).toBe('image/png');
  const png = PNG.sync.read(Buffer.from(b64.data, 'base64'));
  expect([png.width, png.height]).toEqual([3840, 2160]);
  expect(drawnFraction(png), 'not blank').toBeGreaterThan(0.1);
  expect(bluePixels(png), 'the fixed surface').toBeGreaterThan(100_000);
  expect(amberPixels(png), 'the cutter at the key poses').toBeGreaterThan(5_000);
  expect(await page.locator('#view').evaluate((c: HTMLCanvasElement) => [c.width, c.height])).toEqual(canvasBefore);

  const refusal = await page.evaluate(() =>
    window.glide.snapshot({ width: 0, height: 100 }).then(
      () => 'taken',
      (e: Error) => e.message,
    ),
  );
  expect(refusal).toBe('snapshot: width must be a whole number of pixels from 1 to 8192, got 0');
});
