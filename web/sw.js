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
// Every file of dist/, listed by `cargo xtask dist`.
const FILES = ['./', /*__ROTLAB_FILES__*/];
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
  // `cache: 'reload'` skips the HTTP cache: a host's max-age must not put the previous build's
  // files into this build's cache.
  const requests = FILES.map((file) => new Request(file, { cache: 'reload' }));
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(requests)).then(() => self.skipWaiting()));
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
