// Runs every ```ts block of README.md as a module and checks each `// →` comment against what the
// console.log on that line (or the line above a comment-only line) printed first: numbers to the digits
// shown, words as written. A README whose examples drift from the code fails here.
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { inspect } from 'node:util';
import { afterAll, describe, expect, it } from 'vitest';

const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
const blocks = [...readme.matchAll(/```ts\n([\s\S]*?)```/g)].map((m) => m[1]!);
const dir = new URL('./.readme-blocks/', import.meta.url);

interface Expectation { line: number; text: string }

function instrument(code: string): { source: string; expectations: Expectation[] } {
  const lines = code.split('\n');
  const expectations: Expectation[] = [];
  let lastLog = -1;
  const out = lines.map((line, i) => {
    const arrow = line.indexOf('// →');
    const text = arrow >= 0 ? line.slice(arrow + 4).trim() : '';
    if (line.includes('console.log(')) {
      lastLog = i;
      if (arrow >= 0) expectations.push({ line: i, text });
      return line.replace('console.log(', `__log(${i}, `);
    }
    if (arrow >= 0 && line.trim().startsWith('// →') && lastLog >= 0) expectations.push({ line: lastLog, text });
    return line;
  });
  return { source: `${out.join('\n')}\n`, expectations };
}

const numbers = (s: string) => [...s.matchAll(/-?\d+(?:\.(\d+))?(?:e-?\d+)?/g)].map((m) => ({ value: Number(m[0]), decimals: m[1]?.length ?? 0 }));
const words = (s: string) => s.replace(/\([^)]*\)/g, ' ').replace(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g, ' ').match(/[A-Za-z_]\w*/g) ?? [];

afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('README examples', () => {
  it('has examples', () => expect(blocks.length).toBeGreaterThan(10));
  blocks.forEach((code, b) => {
    it(`block ${b + 1}: ${code.split('\n').find((l) => l.includes('arcpace'))?.replace(/^import \{ | \} from.*$/g, '') ?? ''}`, async () => {
      const { source, expectations } = instrument(code);
      const printed = new Map<number, string>();
      (globalThis as Record<string, unknown>).__log = (line: number, ...args: unknown[]) => {
        if (!printed.has(line)) printed.set(line, args.map((a) => (typeof a === 'string' ? a : inspect(a, { depth: 5, breakLength: Infinity }))).join(' '));
      };
      mkdirSync(dir, { recursive: true });
      const file = new URL(`block-${b + 1}.ts`, dir);
      writeFileSync(file, `declare const __log: (line: number, ...args: unknown[]) => void;\n${source}`);
      await import(/* @vite-ignore */ file.href);
      for (const { line, text } of expectations) {
        const got = printed.get(line);
        expect(got, `line ${line + 1} printed nothing`).toBeDefined();
        const want = numbers(text.replace(/\([^)]*\)/g, ' '));
        const have = numbers(got!);
        expect(have.length, `line ${line + 1}: ${got} vs ${text}`).toBeGreaterThanOrEqual(want.length);
        want.forEach((w, i) => {
          expect(Math.abs(have[i]!.value - w.value), `line ${line + 1}: number ${i + 1} of "${got}" vs "${text}"`)
            .toBeLessThanOrEqual(0.5 * 10 ** -w.decimals + 1e-12);
        });
        for (const word of words(text)) expect(got, `line ${line + 1}`).toContain(word);
      }
    });
  });
});
