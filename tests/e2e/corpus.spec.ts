// Every bad input of the scene format (the solver's corpus, one file per kind, with its exact
// error) is refused by the app with the solver's message, and the current scene stays.
import { readFileSync } from 'node:fs';
import { expect, openApp, test } from './helpers';

const dir = new URL('../../wasm/crates/glide-solver/tests/corpus/', import.meta.url);
const expected: { file: string; path: string; reason: string }[] = JSON.parse(readFileSync(new URL('expected-errors.json', dir), 'utf8'));

test('every bad input of the scene format is refused with its exact message; the scene stays', async ({ page }) => {
  await openApp(page);
  const before = await page.evaluate(() => window.glide.getScene());
  await page.getByText('share & export').click();
  const error = page.getByTestId('import-error');
  for (const { file, path, reason } of expected) {
    await page.getByTestId('import-text').fill(readFileSync(new URL(file, dir), 'utf8'));
    await page.getByTestId('import-apply').click();
    await expect(error, file).toContainText(`${path}: ${reason}`);
    expect(await page.evaluate(() => window.glide.getScene()), file).toEqual(before);
  }
});
