// Deploy: a new build served over an old one. The service worker's cache ends up with the new
// build's files only (although the HTTP cache still holds the old ones); the page that was open
// during the update keeps getting the old build's files until it is reloaded; the page reloaded
// after the update runs the new build throughout, and the old cache is then deleted.
//
// Two builds are made from one dist/ (ROTLAB_DIST, default ../../dist): copies A and B whose
// index.html, loader, glue and wasm differ (a comment, a <meta>, a wasm custom section) and whose
// service workers carry different build ids. A private server serves A, then B, from the same
// URL, with `Cache-Control: max-age=3600` as static hosts send, so the browser's HTTP cache
// holds A's files when B is installed.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, serveDir, DIST, BACKEND, BUILD_FILES } from './harness.mjs';

// The files a page on ?backend=BACKEND is made of (its build's glue and wasm last); each
// differs between A and B.
const { glue, wasm } = BUILD_FILES[BACKEND];
const MARKED = ['index.html', 'rotlab.js', glue, wasm];
// The other build's files, which that page never uses: no cache may hold them.
const UNUSED = Object.values(BUILD_FILES[BACKEND === 'webgpu' ? 'webgl2' : 'webgpu']);

/// A wasm custom section (id 0) named `name` holding `text`: valid anywhere after the header.
function customSection(name, text) {
  const leb = (n) => { const out = []; do { let b = n & 0x7f; n >>>= 7; if (n) b |= 0x80; out.push(b); } while (n); return out; };
  const body = [...leb(name.length), ...Buffer.from(name), ...Buffer.from(text)];
  return Buffer.from([0, ...leb(body.length), ...body]);
}

/// A copy of dist/ marked as build `tag` (precompressed copies left out: the server sends identity).
function makeBuild(tag) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), `rotlab-build-${tag}-`));
  fs.cpSync(DIST, dir, { recursive: true, filter: (f) => !/\.(br|gz)$/.test(f) });
  const edit = (rel, change) => fs.writeFileSync(path.join(dir, rel), change(fs.readFileSync(path.join(dir, rel))));
  edit('index.html', (b) => Buffer.from(String(b).replace('</head>', `  <meta name="rotlab-e2e-build" content="${tag}">\n</head>`)));
  edit('rotlab.js', (b) => Buffer.concat([b, Buffer.from(`\n// e2e build ${tag}\n`)]));
  edit(glue, (b) => Buffer.concat([b, Buffer.from(`\n// e2e build ${tag}\n`)]));
  edit(wasm, (b) => Buffer.concat([b, customSection('rotlab-e2e-build', tag)]));
  let sw = String(fs.readFileSync(path.join(dir, 'sw.js')));
  const build = /const BUILD = '([^']*)'/.exec(sw)?.[1];
  assert.ok(build && build !== '__ROTLAB_BUILD__', 'dist/sw.js has its build id filled in');
  sw = sw.replace(`const BUILD = '${build}'`, `const BUILD = '${build}-${tag}'`);
  fs.writeFileSync(path.join(dir, 'sw.js'), sw);
  const sha = Object.fromEntries(MARKED.map((rel) => [rel, crypto.createHash('sha256').update(fs.readFileSync(path.join(dir, rel))).digest('hex')]));
  return { dir, tag, cache: `rotlab-${build}-${tag}`, sha };
}

let browser;
let builds;
let server;
let serving;

before(async () => {
  builds = { A: makeBuild('A'), B: makeBuild('B') };
  server = await serveDir(() => serving.dir, { headers: { 'cache-control': 'max-age=3600' } });
  browser = await launch();
});

after(async () => {
  await browser?.close();
  await server?.close();
  for (const b of Object.values(builds ?? {})) fs.rmSync(b.dir, { recursive: true, force: true });
});

/// SHA-256 of each marked file as the page gets it now (through its service worker).
function pageHashes(page) {
  return page.evaluate(async (files) => {
    const out = {};
    for (const rel of files) {
      const bytes = await (await fetch(rel)).arrayBuffer();
      out[rel] = [...new Uint8Array(await crypto.subtle.digest('SHA-256', bytes))].map((b) => b.toString(16).padStart(2, '0')).join('');
    }
    return out;
  }, MARKED);
}

/// SHA-256 of each marked file in the cache named `name` (null where it holds none).
function cacheHashes(page, name, files = MARKED) {
  return page.evaluate(async ({ files, name }) => {
    const cache = await caches.open(name);
    const out = {};
    for (const rel of files) {
      const response = await cache.match(rel);
      if (!response) { out[rel] = null; continue; }
      const bytes = await response.arrayBuffer();
      out[rel] = [...new Uint8Array(await crypto.subtle.digest('SHA-256', bytes))].map((b) => b.toString(16).padStart(2, '0')).join('');
    }
    return out;
  }, { files, name });
}

const rotlabCaches = (page) => page.evaluate(async () => (await caches.keys()).filter((k) => k.startsWith('rotlab-')));
const runningBuild = (page) => page.evaluate(() => document.querySelector('meta[name="rotlab-e2e-build"]')?.content);

test('a new build served over an old one replaces the service worker cache without mixing versions, also in the open page', async () => {
  const { A, B } = builds;
  const url = `${server.url}?backend=${BACKEND}#euler=xyz,10,20,30`;
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const errors = [];
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));

  // Build A: first visit, then its service worker caches every file.
  serving = A;
  await page.goto(url);
  await page.evaluate(() => window.rotlab.ready);
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(() => !!navigator.serviceWorker.controller);
  // The loader asks the worker to cache the build it runs once it is ready.
  await page.waitForFunction(async ({ name, wasm }) => !!(await (await caches.open(name)).match(wasm)), { name: A.cache, wasm }, { polling: 100, timeout: 10000 });
  assert.deepEqual(await rotlabCaches(page), [A.cache]);
  assert.deepEqual(await cacheHashes(page, A.cache), A.sha);
  assert.equal(await runningBuild(page), 'A');

  // Build B is deployed; the open page (A) checks for an update and B takes over.
  serving = B;
  await page.evaluate(async () => {
    const registration = await navigator.serviceWorker.getRegistration();
    const changed = new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
    await registration.update();
    await changed;
    // controllerchange fires as B starts activating; its activate handler deletes A's cache.
    const worker = registration.active;
    if (worker.state !== 'activated') {
      await new Promise((r) => worker.addEventListener('statechange', () => { if (worker.state === 'activated') r(); }));
    }
  });
  // B's cache holds B's files only, although the HTTP cache still held A's (max-age=3600).
  assert.deepEqual(await cacheHashes(page, B.cache), B.sha, "B's cache has B's files");
  assert.deepEqual(await cacheHashes(page, B.cache, UNUSED), { [UNUSED[0]]: null, [UNUSED[1]]: null }, 'nor the build the page does not use');
  // The open page keeps build A until it is reloaded: whatever it loads now is A's, from A's
  // cache, kept while the page is open.
  assert.deepEqual((await rotlabCaches(page)).sort(), [A.cache, B.cache].sort(), "A's cache is kept for the open page");
  assert.equal(await runningBuild(page), 'A', 'the open page runs on');
  assert.deepEqual(await pageHashes(page), A.sha, 'every file the open page fetches now is from A');
  const hash = await page.evaluate(() => window.location.hash);
  assert.equal(await page.evaluate(() => window.rotlab.set('euler=xyz,40,20,30')), null, 'the old page still works');
  await page.waitForFunction((before) => window.location.hash !== before, hash);

  // Reloaded, the page is B throughout, and A's cache goes once no page uses it.
  await page.reload();
  await page.evaluate(() => window.rotlab.ready);
  assert.equal(await runningBuild(page), 'B');
  assert.deepEqual(await pageHashes(page), B.sha, 'every file of the reloaded page is from B');
  await page.waitForFunction(async (cache) => {
    const keys = (await caches.keys()).filter((k) => k.startsWith('rotlab-'));
    return keys.length === 1 && keys[0] === cache;
  }, B.cache, { polling: 100, timeout: 10000 });
  const state = await page.evaluate(() => window.rotlab.state());
  assert.ok(Math.abs(state.euler.degrees[0] - 40) < 1e-9, 'the fragment survived the update');
  assert.deepEqual(errors, []);
  await context.close();
});
