// The two builds (README "Two builds"): the loader fetches one build only, the one for the page's
// backend, and the service worker caches that one and not the other until a page needs it. On
// automatic a browser with a WebGPU adapter gets the WebGPU-only build, one without (or whose
// adapter request hangs) the WebGL2 build; a WebGPU build that cannot start hands over to the
// WebGL2 build. Each test serves dist/ itself and reads the server's log, so every request counts:
// the page's and its service worker's.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, serveDir, webGpuAvailable, BACKEND, BUILD_FILES, DIST } from './harness.mjs';

const OTHER = BACKEND === 'webgpu' ? 'webgl2' : 'webgpu';

let browser;
let server;
let context;
before(async () => { browser = await launch(); });
// Also in `after`: node runs no afterEach hook for a test that skipped itself, and a server left
// open would keep the file's process alive.
async function closeTest() {
  await context?.close();
  await server?.close();
  context = null;
  server = null;
}
afterEach(closeTest);
after(async () => { await closeTest(); await browser?.close(); });

/// A fresh server of dist/ and a fresh browser context (no HTTP cache, no service worker).
async function freshContext() {
  await closeTest();
  server = await serveDir(() => DIST);
  context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  return context;
}

/// Opens `query` (e.g. '?backend=webgl2') in `context` after the init script `init` (or none);
/// returns the page and its console errors once `rotlab.ready` resolved.
async function openIn(context, query, init = null) {
  await context.addInitScript(() => window.localStorage.setItem('rotlab.visited', '1'));
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${server.url}${query}#euler=xyz,30,20,10`);
  await page.evaluate(() => window.rotlab.ready);
  return { page, errors };
}

/// Which builds' files the server was asked for so far: { webgpu: [...], webgl2: [...] }.
function fetched() {
  const out = {};
  for (const [build, files] of Object.entries(BUILD_FILES)) {
    out[build] = Object.values(files).filter((f) => server.requests.includes(f));
  }
  return out;
}

function assertFetchedOnly(build, what) {
  const got = fetched();
  assert.deepEqual(got[build].sort(), Object.values(BUILD_FILES[build]).sort(), `${what}: ${build}'s glue and wasm`);
  const other = build === 'webgpu' ? 'webgl2' : 'webgpu';
  assert.deepEqual(got[other], [], `${what}: nothing of the ${other} build (asked for: ${server.requests.join(' ')})`);
}

/// Waits until the service worker's cache holds `build`'s wasm; returns the builds whose glue and
/// wasm it holds.
async function cachedBuilds(page, build) {
  await page.waitForFunction(async (wasm) => {
    const key = (await caches.keys()).find((k) => k.startsWith('rotlab-'));
    return !!key && !!(await (await caches.open(key)).match(wasm));
  }, BUILD_FILES[build].wasm, { polling: 100, timeout: 30000 });
  return page.evaluate(async (builds) => {
    const cache = await caches.open((await caches.keys()).find((k) => k.startsWith('rotlab-')));
    const held = [];
    for (const [name, { glue, wasm }] of Object.entries(builds)) {
      if (await cache.match(glue) && await cache.match(wasm)) held.push(name);
    }
    return held.sort();
  }, BUILD_FILES);
}

const build = (page) => page.evaluate(() => { const s = window.rotlab.state(); return { build: s.build, backend: s.backend }; });

test(`?backend=${BACKEND} fetches and caches the ${BACKEND} build only; the other comes only when a page asks for it`, async (t) => {
  const context = await freshContext();
  const { page, errors } = await openIn(context, `?backend=${BACKEND}`);
  assert.deepEqual(await build(page), { build: BACKEND, backend: BACKEND });
  assert.deepEqual(await cachedBuilds(page, BACKEND), [BACKEND], 'the service worker caches this build only');
  assertFetchedOnly(BACKEND, 'a first visit');
  assert.deepEqual(errors, []);

  if (OTHER === 'webgpu' && !(await webGpuAvailable(page))) { t.diagnostic('no WebGPU adapter: the second half skipped'); return; }
  const second = await openIn(context, `?backend=${OTHER}`);
  assert.deepEqual(await build(second.page), { build: OTHER, backend: OTHER });
  assert.ok(fetched()[OTHER].includes(BUILD_FILES[OTHER].wasm), `the ${OTHER} build is fetched once a page needs it`);
  assert.deepEqual(await cachedBuilds(second.page, OTHER), ['webgl2', 'webgpu'], 'and kept offline beside the first');
  assert.deepEqual(second.errors, []);
});

test('automatic: a browser with a WebGPU adapter gets the WebGPU-only build', async (t) => {
  const context = await freshContext();
  const { page, errors } = await openIn(context, '');
  if (!(await webGpuAvailable(page))) { t.skip('this browser offers no WebGPU adapter'); return; }
  assert.deepEqual(await build(page), { build: 'webgpu', backend: 'webgpu' });
  assertFetchedOnly('webgpu', 'automatic with an adapter');
  assert.deepEqual(errors, []);
});

test('automatic: a browser without WebGPU gets the WebGL2 build', async () => {
  const context = await freshContext();
  const { page, errors } = await openIn(context, '', () => {
    Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined });
  });
  assert.deepEqual(await build(page), { build: 'webgl2', backend: 'webgl2' });
  assertFetchedOnly('webgl2', 'automatic without navigator.gpu');
  assert.deepEqual(errors, []);
});

test('automatic: an adapter request that never answers falls back to the WebGL2 build in time', async () => {
  const context = await freshContext();
  const { page, errors } = await openIn(context, '', () => {
    if (navigator.gpu) navigator.gpu.requestAdapter = () => new Promise(() => {});
  });
  assert.deepEqual(await build(page), { build: 'webgl2', backend: 'webgl2' });
  assertFetchedOnly('webgl2', 'automatic with a hanging adapter request');
  const picked = await page.evaluate(() => performance.getEntriesByName('rotlab-build-picked')[0]?.startTime);
  assert.ok(picked < 5000, `the build was picked after ${picked} ms`);
  assert.deepEqual(errors, []);
});

test('automatic: an adapter that gives no device hands over to the WebGL2 build on a fresh canvas', async (t) => {
  const context = await freshContext();
  const probe = await openIn(context, '?backend=webgl2');
  const available = await webGpuAvailable(probe.page);
  if (!available) { t.skip('this browser offers no WebGPU adapter'); return; }
  server.requests.length = 0;
  const { page, errors } = await openIn(context, '', () => {
    GPUAdapter.prototype.requestDevice = () => Promise.reject(new DOMException('no device for this test', 'OperationError'));
  });
  assert.deepEqual(await build(page), { build: 'webgl2', backend: 'webgl2' });
  // The WebGPU build was tried first (from the network: the worker had only cached the WebGL2 one).
  assert.ok(fetched().webgpu.includes(BUILD_FILES.webgpu.wasm), `asked for: ${server.requests.join(' ')}`);
  assert.equal(await page.evaluate(() => document.querySelectorAll('canvas').length), 1, 'one canvas');
  assert.equal(await page.evaluate(() => document.getElementById('rotlab_status').className), 'hidden');
  assert.deepEqual(errors, [], 'the failed start is a warning, not an error');
});
