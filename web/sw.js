// Service worker: after the first visit rotlab works offline. Cache-first for the app's own files;
// the cache name carries the build id (written by `cargo xtask dist`), so a new build replaces it.
//
// A new build takes over at once (skipWaiting, clients.claim), but a page that was open when it
// did keeps the build it started with until it is reloaded: every later request of that page is
// answered from its own build's cache, which is kept until no open page uses it. Which page uses
// which older cache is written down in the `rotlab:pages` cache (a worker may be stopped and
// started again between two requests, losing its variables).
const BUILD = '__ROTLAB_BUILD__';
const CACHE = `rotlab-${BUILD}`;
// Every file of dist/ but the two builds' glue and wasm, listed by `cargo xtask dist`.
const FILES = ['./', /*__ROTLAB_FILES__*/];
// The files of each build (its snippets, glue and wasm last; `web/rotlab.js` imports one): cached once a page has used it,
// never before, so a browser with WebGPU never downloads the WebGL2 build.
const BUILDS = { /*__ROTLAB_BUILDS__*/ };

// `cache: 'reload'` skips the HTTP cache: a host's max-age must not put the previous build's
// files into this build's cache.
const fresh = (file) => new Request(file, { cache: 'reload' });

// The builds an earlier cache of rotlab held: a new version caches those builds, so that an
// updated page still works offline, and no other.
async function buildsInUse() {
  const used = new Set();
  for (const key of await caches.keys()) {
    if (!key.startsWith('rotlab-') || key === CACHE) continue;
    const old = await caches.open(key);
    for (const [build, files] of Object.entries(BUILDS)) {
      if (await old.match(files[files.length - 1], { ignoreSearch: true })) used.add(build);
    }
  }
  return [...used];
}

const PAGES = 'rotlab:pages';
const PAGES_KEY = './rotlab-pages.json';

/// { active: the cache of the build in charge, kept: { client id: the older cache it uses } }
let pages = null;

async function readPages() {
  if (pages) return pages;
  const stored = await (await caches.open(PAGES)).match(PAGES_KEY);
  pages = stored ? await stored.json() : { active: null, kept: {} };
  return pages;
}

async function writePages(next) {
  pages = next;
  await (await caches.open(PAGES)).put(PAGES_KEY, new Response(JSON.stringify(next), {
    headers: { 'content-type': 'application/json' },
  }));
}

/// Forgets pages that have closed or reloaded, and deletes every rotlab cache no page uses.
async function prune() {
  const { active, kept } = await readPages();
  const still = {};
  for (const [id, cache] of Object.entries(kept)) {
    if (await self.clients.get(id)) still[id] = cache;
  }
  if (Object.keys(still).length !== Object.keys(kept).length) await writePages({ active, kept: still });
  const used = new Set([CACHE, ...Object.values(still)]);
  const stale = (await caches.keys()).filter((k) => k.startsWith('rotlab-') && !used.has(k));
  await Promise.all(stale.map((k) => caches.delete(k)));
}

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const files = [...FILES];
    for (const build of await buildsInUse()) files.push(...BUILDS[build]);
    await (await caches.open(CACHE)).addAll(files.map(fresh));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    // The pages open now were loaded by the build in charge until now (or by one it kept for
    // them): they keep that build.
    const { active, kept } = await readPages();
    const next = {};
    for (const client of await self.clients.matchAll({ type: 'window', includeUncontrolled: true })) {
      const cache = kept[client.id] ?? active;
      if (cache && cache !== CACHE && await caches.has(cache)) next[client.id] = cache;
    }
    await writePages({ active: CACHE, kept: next });
    await prune();
    await self.clients.claim();
  })());
});

// The loader's `{ rotlab: 1, method: 'cache-build', build }` once its build runs: the page may
// have fetched it before this worker controlled the page. `no-cache` revalidates the copy the
// page has just downloaded (a 304 from hosts that send ETag or Last-Modified) instead of
// downloading it again.
self.addEventListener('message', (event) => {
  const data = event.data;
  if (data === null || typeof data !== 'object' || data.rotlab !== 1 || data.method !== 'cache-build') return;
  const files = Object.hasOwn(BUILDS, data.build) ? BUILDS[data.build] : null;
  if (!files) return;
  event.waitUntil(caches.open(CACHE).then(async (cache) => {
    const missing = [];
    for (const file of files) if (!(await cache.match(file, { ignoreSearch: true }))) missing.push(file);
    await cache.addAll(missing.map((file) => new Request(file, { cache: 'no-cache' })));
  }));
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith((async () => {
    // A navigation has no client yet: it starts a page of this build.
    const { kept } = await readPages();
    let own = request.mode !== 'navigate' && event.clientId ? kept[event.clientId] : undefined;
    if (own && !(await caches.has(own))) own = undefined;
    if (!own && Object.keys(kept).length) event.waitUntil(prune());
    const cache = await caches.open(own ?? CACHE);
    const cached = await cache.match(request, { ignoreSearch: true });
    if (cached) return cached;
    const response = await fetch(request);
    if (response.ok && !own) cache.put(request, response.clone());
    return response;
  })());
});
