#!/usr/bin/env node
// npm run bench:closest: bundles bench/closestPoint.ts with esbuild ('arcpace' → src/core through
// tsconfig.json's paths; Node 20 does not run TypeScript) into node_modules/.cache/arcpace-bench/ and runs it.
import { pathToFileURL } from 'node:url';
import { bundle, root } from './bundle.mjs';

const outfile = await bundle('closestPoint');
process.chdir(root);
await import(pathToFileURL(outfile).href);
