// The two builds (README "Two builds"): the loader fetches one build only, the one for the page's
// backend, and the service worker caches that one and not the other. On automatic a browser with
// a WebGPU adapter gets the WebGPU-only build, one without (or whose adapter request hangs) the
// WebGL2 build. Every request of the browser context (the page's and the service worker's) counts.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, closeAll, webGpuAvailable, BASE_URL, BACKEND } from './harness.mjs';

const WASM = { webgpu: 'rotlab_bg.wasm', webgl2: 'rotlab_webgl_bg.wasm' };
const GLUE = { webgpu: 'rotlab.js', webgl2: 'rotlab_webgl.js' };

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

/// Opens `query` (e.g. '?backend=webgl2') in a fresh context after `init` (an init script, or
/// null); returns the page, its console errors and the names of the files under pkg/ requested.
async function openRecording(query, init = null) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript(() => window.localStorage.setItem('rotlab.visited', '1'));
  if (init) await context.addInitScript(init);
  const requested = new Set();
  context.on('request', (r) => {
    const path = new URL(r.url()).pathname;
    if (path.includes('/pkg/')) requested.add(path.split('/').pop());
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${BASE_URL}${query}#euler=xyz,30,20,10`);
  await page.evaluate(() => window.rotlab.ready);
  return { context, page, errors, requested };
}

/// Waits until the service worker's cache holds `build`'s wasm; returns which wasm it holds.
async function cachedWasm(page, build) {
  await page.waitForFunction(async (wasm) => {
    const key = (await caches.keys()).find((k) => k.startsWith('rotlab-'));
    return !!key && !!(await (await caches.open(key)).match(`pkg/${wasm}`));
  }, WASM[build], { polling: 100, timeout: 30000 });
  return page.evaluate(async (files) => {
    const cache = await caches.open((await caches.keys()).find((k) => k.startsWith('rotlab-')));
    const held = [];
    for (const file of files) if (await cache.match(`pkg/${file}`)) held.push(file);
    return held;
  }, Object.values(WASM));
}

function assertOnly(requested, build) {
  const other = build === 'webgpu' ? 'webgl2' : 'webgpu';
  assert.ok(requested.has(WASM[build]) && requested.has(GLUE[build]), `fetched ${[...requested]}`);
  assert.ok(!requested.has(WASM[other]) && !requested.has(GLUE[other]), `fetched the other build too: ${[...requested]}`);
}

test(`?backend=${BACKEND} fetches and caches the ${BACKEND} build only`, async (t) => {
  if (BACKEND === 'webgpu') {
    const probe = await openRecording('?backend=webgl2');
    const available = await webGpuAvailable(probe.page);
    await probe.context.close();
    if (!available) { t.skip('this Chromium offers no WebGPU adapter'); return; }
  }
  const { page, errors, requested } = await openRecording(`?backend=${BACKEND}`);
  assert.equal((await page.evaluate(() => window.rotlab.state())).backend, BACKEND);
  assert.deepEqual(await cachedWasm(page, BACKEND), [WASM[BACKEND]], 'the service worker caches this build only');
  assertOnly(requested, BACKEND);
  assert.deepEqual(errors, []);
});

if (BACKEND === 'webgpu') {
  test('automatic: a browser with a WebGPU adapter gets the WebGPU-only build', async (t) => {
    const { page, errors, requested } = await openRecording('');
    if (!(await webGpuAvailable(page))) { t.skip('this Chromium offers no WebGPU adapter'); return; }
    assert.equal((await page.evaluate(() => window.rotlab.state())).backend, 'webgpu');
    assertOnly(requested, 'webgpu');
    assert.deepEqual(errors, []);
  });
} else {
  test('automatic: a browser without WebGPU gets the WebGL2 build', async () => {
    const { page, errors, requested } = await openRecording('', () => {
      Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined });
    });
    assert.equal((await page.evaluate(() => window.rotlab.state())).backend, 'webgl2');
    assertOnly(requested, 'webgl2');
    assert.deepEqual(errors, []);
  });

  test('automatic: an adapter request that never answers falls back to the WebGL2 build in time', async () => {
    const started = Date.now();
    const { page, errors, requested } = await openRecording('', () => {
      if (navigator.gpu) navigator.gpu.requestAdapter = () => new Promise(() => {});
    });
    assert.equal((await page.evaluate(() => window.rotlab.state())).backend, 'webgl2');
    assertOnly(requested, 'webgl2');
    const picked = await page.evaluate(() => performance.getEntriesByName('rotlab-build-picked')[0]?.startTime);
    assert.ok(picked < 5000, `the build was picked after ${picked} ms`);
    console.log(`ready after ${Date.now() - started} ms with a hanging adapter request`);
    assert.deepEqual(errors, []);
  });
}
