import { defineConfig } from 'vitest/config';

// `npm run fuzz`'s web part (tests/fuzz): not in `npm test`.
export default defineConfig({
  test: {
    include: ['tests/fuzz/**/*.test.ts'],
    environment: 'node',
    testTimeout: 3_600_000,
  },
});
