import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  // arcpace and arcpace/three from their sources (exact ids: a prefix alias would turn arcpace/three into a path under index.ts).
  resolve: {
    alias: [
      { find: /^arcpace\/three$/, replacement: fileURLToPath(new URL('./src/three/three.ts', import.meta.url)) },
      { find: /^arcpace$/, replacement: fileURLToPath(new URL('./src/core/index.ts', import.meta.url)) },
    ],
  },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
