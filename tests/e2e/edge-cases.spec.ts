// The solver's shared edge cases (tests/corpus/edge-cases.json) through the app's automation
// interface: a refused scene is refused with the solver's message and the scene stays; an
// accepted one is solved with its documented convergence and notes, in contact.
import { loadEdgeCases } from '../../web/src/testing/edge-cases';
import { expect, openApp, test } from './helpers';

const cases = loadEdgeCases();

test('every edge case gives its documented answer in the app', async ({ page }) => {
  await openApp(page);
  for (const c of cases) {
    const before = await page.evaluate(() => window.glide.getScene());
    const outcome = await page.evaluate(
      (scene) =>
        window.glide.setScene(scene as never).then(
          () => window.glide.solved().then((r) => ({ result: r })),
          (e: Error) => ({ error: e.message }),
        ),
      c.scene,
    );
    if (c.error) {
      expect('error' in outcome ? outcome.error : '', c.name).toContain(c.error);
      expect(await page.evaluate(() => window.glide.getScene()), c.name).toEqual(before);
      continue;
    }
    expect('result' in outcome, `${c.name}: ${'error' in outcome ? outcome.error : ''}`).toBe(true);
    const r = (outcome as { result: { stats: { converged: boolean; notes: string[]; max_contact_gap?: number } } }).result;
    if (c.converged !== undefined) expect(r.stats.converged, c.name).toBe(c.converged);
    for (const want of c.notes_contain ?? []) {
      expect(
        r.stats.notes.some((n) => n.includes(want)),
        `${c.name}: ${want}`,
      ).toBe(true);
    }
    if (r.stats.max_contact_gap !== undefined) expect(r.stats.max_contact_gap, c.name).toBeLessThan(1e-9);
  }
});
