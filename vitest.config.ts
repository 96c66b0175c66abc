import { defineConfig } from 'vitest/config';

// Web unit tests only: the Playwright specs in tests/e2e run with `npx playwright test`.
export default defineConfig({
  test: {
    include: ['web/**/*.test.ts'],
    exclude: ['node_modules/**', 'dist/**', 'tests/**'],
    environment: 'node',
  },
});
