// Service worker: after the first visit rotlab works offline. Cache-first for the app's own files;
// the cache name carries the build id (written by `cargo xtask dist`), so a new build replaces it.
const BUILD = '__ROTLAB_BUILD__';
const CACHE = `rotlab-${BUILD}`;
// Every file of dist/ but the two builds' glue and wasm, listed by `cargo xtask dist`.
const FILES = ['./', /*__ROTLAB_FILES__*/];
// The glue and wasm of each build (`web/rotlab.js` imports one): cached once a page has used it,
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

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const files = [...FILES];
    for (const build of await buildsInUse()) files.push(...BUILDS[build]);
    await (await caches.open(CACHE)).addAll(files.map(fresh));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('rotlab-') && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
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
  event.respondWith(
    caches.open(CACHE).then(async (cache) => {
      const cached = await cache.match(request, { ignoreSearch: true });
      if (cached) return cached;
      const response = await fetch(request);
      if (response.ok) cache.put(request, response.clone());
      return response;
    }),
  );
});
