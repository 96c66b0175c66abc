// The app in a frame of a course page: finding its frame, and the browser options for course
// pages that a test serves itself (a route).
import type { Frame, Page } from '@playwright/test';
import { CHROMIUM, CHROMIUM_ARGS } from '../chromium';
import { expect } from './helpers';

/**
 * Launch options for specs whose course page is served by the test itself (a route): Chromium
 * counts such a page as a public site, and its local-network checks would block the app's frame
 * from the loopback servers.
 */
export const ROUTED_PAGES = {
  launchOptions: { executablePath: CHROMIUM, args: [...CHROMIUM_ARGS, '--disable-features=LocalNetworkAccessChecks'] },
};

/** The frame of the page showing the app at `app`, once its worker answered. */
export async function appFrame(page: Page, app: string): Promise<Frame> {
  const origin = new URL(app).origin;
  await expect.poll(() => page.frames().some((f) => f.url().startsWith(origin))).toBe(true);
  const frame = page.frames().find((f) => f.url().startsWith(origin))!;
  await frame.waitForFunction(() => window.glide !== undefined);
  await frame.evaluate(() => window.glide.ready());
  await frame.evaluate(() => window.glide.idle());
  return frame;
}
