import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

// The app imports the core by its package name, exactly as a user of the npm package would.
const core = fileURLToPath(new URL('./src/core/index.ts', import.meta.url));

export default defineConfig({
  resolve: { alias: { arcpace: core } },
  build: { outDir: 'dist-app', emptyOutDir: true, sourcemap: true },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1' },
});
