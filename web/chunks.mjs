// The code of a chapter after the first (web/parts.mjs: chunk(name, load) around each import of
// a launch, transfers, interplanetary or assignments module). Here, for the single file
// dist/apsis.html and for Node (scripts/prerender.mjs, the tests), the module is in the bundle and
// load() gives it. dist/index.html is built with web/chunkload.mjs in this module's place
// (scripts/bundle-web.mjs): each chapter's modules are then their own classic script,
// dist/apsis-<name>.js, loaded when the chapter is first built.

/** The module load() imports (name: the chapter whose file holds it in dist/index.html). */
export const chunk = (name, load) => load();
