#!/usr/bin/env node
// node bench/focus.mjs: bundles bench/focus.ts as bench.mjs bundles run.ts, and runs it once with the
// allocator's defaults (see focus.ts for its environment variables).
import { spawnSync } from 'node:child_process';
import { bundle, root } from './bundle.mjs';

const outfile = await bundle('focus');
const env = { ...process.env };
delete env.MALLOC_MMAP_THRESHOLD_;
delete env.MALLOC_TRIM_THRESHOLD_;
const child = spawnSync(process.execPath, [...process.argv.slice(2), outfile], { cwd: root, stdio: 'inherit', env });
process.exit(child.status ?? 1);
