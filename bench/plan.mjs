#!/usr/bin/env node
// node bench/plan.mjs [--curves N]: how long curvatureLimited takes to plan, and how far its duration is from
// the optimum of a 10⁶-step forward–backward pass. Bundles bench/plan.ts with esbuild ('arcpace' resolved to
// src/core through tsconfig.json's paths), as bench/bench.mjs does, and runs it with the allocator's defaults.
import { pathToFileURL } from 'node:url';
import { bundle } from './bundle.mjs';

await import(pathToFileURL(await bundle('plan')).href);
