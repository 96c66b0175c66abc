// The browser every Playwright config here launches: Debian's Chromium (Playwright's own
// download does not work on these machines), with WebGL2 through SwiftShader made explicit.
export const CHROMIUM = '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  // WebGL2 through SwiftShader (software), explicitly.
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
];
