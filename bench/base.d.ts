// The core of another commit, bundled by bench/graph.mjs under this name: typed as today's (the bench casts).
declare module 'arcpace-base' {
  export * from 'arcpace';
}
