import { defineConfig } from 'vite';

// The app lives in web/; the wasm package (web/pkg, built by scripts/bootstrap.sh) is inside
// that root, so the dev server serves it without any fs.allow exception.
export default defineConfig({
  root: 'web',
  // Relative asset URLs: the built site works from any sub-path (e.g. beside course pages).
  base: './',
  publicDir: '../public',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js alone is ~600 kB minified; that is expected, not a warning worth printing.
    chunkSizeWarningLimit: 1000,
  },
  // The solver worker is a module worker (it imports the wasm-bindgen glue, which uses
  // import.meta.url to find the .wasm file).
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
});
