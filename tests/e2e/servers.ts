// Where the two servers of the end-to-end tests listen: the Vite dev server, and the production
// build served under a sub-path (as a course site would host it). One source for the Playwright
// config and for the tests that need both origins at once (a course page on one, the app on the
// other).
export const DEV_PORT = Number(process.env.GLIDE_E2E_DEV_PORT ?? 5174);
export const PREVIEW_PORT = Number(process.env.GLIDE_E2E_PREVIEW_PORT ?? 4174);
export const PREVIEW_BASE = '/gliding/demo/';
export const DEV_URL = `http://127.0.0.1:${DEV_PORT}/`;
export const BUILD_URL = `http://127.0.0.1:${PREVIEW_PORT}${PREVIEW_BASE}`;
