// Lecture hall and web features: lecture mode, postMessage embedding, offline, touch, export.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { launch, launchScaled, open, openTouch, closeAll, settle, screenshot, distinctColours, chromiumOnly, serveDir, BASE_URL, BACKEND, BUILD_FILES, DIST } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

test('lecture mode from the fragment and the L key; the state says so', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,20,89.5,10&lecture=1' });
  let state = await page.evaluate(() => window.rotlab.state());
  assert.equal(state.lecture, true);
  await settle(page);
  await screenshot(page, 'lecture-1280x720');
  await page.mouse.click(900, 400); // focus the canvas (scene), not a text field
  await page.keyboard.press('l');
  await page.waitForFunction(() => window.rotlab.state().lecture === false);
  assert.ok(!(await page.evaluate(() => window.location.hash)).includes('lecture=1'));
  assert.equal(await page.evaluate(() => window.rotlab.set('lecture=yes')), "lecture: expected 1 or 0, got 'yes'");
  state = await page.evaluate(() => window.rotlab.state());
  assert.equal(state.lecture, false);
  assert.deepEqual(errors, []);
});

test('a minimal panel for the lecturer: views=… shows only the chosen views', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,20,89.5,10&lecture=1&views=euler' });
  assert.deepEqual((await page.evaluate(() => window.rotlab.state())).views, ['euler']);
  await settle(page);
  await screenshot(page, 'lecture-minimal-panel');
  assert.match(await page.evaluate(() => window.rotlab.set('views=euler,bogus')), /unknown view 'bogus'/);
  assert.equal(await page.evaluate(() => window.rotlab.set('views=all')), null);
  // Every view: euler, quaternion, matrix, axis-angle, rotation-vector, paste, copy, world.
  assert.equal((await page.evaluate(() => window.rotlab.state())).views.length, 8);
  assert.deepEqual(errors, []);
});

test('rotlab.on("change") reports every change', async () => {
  const { page, errors } = await open(browser);
  const seen = await page.evaluate(async () => {
    const states = [];
    let wake = null;
    const off = window.rotlab.on('change', (s) => { states.push(s.euler.degrees[0]); if (wake) wake(); });
    const next = () => new Promise((resolve) => { wake = resolve; });
    let event = next();
    window.rotlab.set('euler=xyz,10,0,0');
    await event;
    event = next();
    window.rotlab.set('euler=xyz,20,0,0');
    await event;
    off();
    const hash = window.location.hash;
    window.rotlab.set('euler=xyz,30,0,0');
    while (window.location.hash === hash) await new Promise((r) => setTimeout(r, 20));
    await new Promise((r) => setTimeout(r, 200));
    return states;
  });
  assert.deepEqual(seen.map((d) => Math.round(d)), [10, 20], `events: ${JSON.stringify(seen)}`);
  assert.ok(Math.abs(seen[0] - 10) < 1e-9 && Math.abs(seen[1] - 20) < 1e-9);
  assert.deepEqual(errors, []);
});

test('a burst of changes writes the address bar at most every 0.35 s, and its last state always', async () => {
  const { page, errors } = await open(browser);
  const result = await page.evaluate(async () => {
    let writes = 0;
    const replace = window.history.replaceState.bind(window.history);
    window.history.replaceState = (...args) => { writes += 1; return replace(...args); };
    const frames = window.rotlab.frames();
    const start = performance.now();
    for (let i = 1; i <= 25; i++) {
      window.rotlab.set(`euler=xyz,${i},0,0`);
      // Wait for the frame that applies it.
      const before = window.rotlab.frames();
      while (window.rotlab.frames() === before) await new Promise((r) => requestAnimationFrame(r));
    }
    const seconds = (performance.now() - start) / 1000;
    const drawn = window.rotlab.frames() - frames;
    // The last state (α = 25°) reaches the address bar without any further input.
    const [w, x] = window.rotlab.state().quaternion;
    const last = `#q=${w},${x},`;
    const deadline = performance.now() + 5000;
    while (!window.location.hash.startsWith(last) && performance.now() < deadline) {
      await new Promise((r) => setTimeout(r, 50));
    }
    return { writes, seconds, drawn, last, hash: window.location.hash };
  });
  assert.ok(result.drawn >= 25, `only ${result.drawn} frames for 25 changes`);
  assert.ok(result.writes <= Math.floor(result.seconds / 0.35) + 2,
    `${result.writes} address-bar writes in ${result.seconds.toFixed(2)} s`);
  assert.ok(result.hash.startsWith(result.last), `the address bar ends at ${result.hash}, not ${result.last}…`);
  assert.deepEqual(errors, []);
});

test('embedded: the example slide drives rotlab through postMessage; bad shapes are ignored', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${BASE_URL}embed-example.html`);
  const inner = page.frames().find((f) => f.url().includes('index.html'));
  await inner.evaluate(() => window.rotlab.ready);
  assert.equal((await inner.evaluate(() => window.rotlab.state())).embed, '1');
  await page.waitForFunction(() => document.getElementById('readout').textContent.startsWith('xyz'));
  await page.click('text=β = 90° (lock)');
  await page.waitForFunction(() => document.getElementById('readout').textContent.includes('gimbal lock'));
  const state = await inner.evaluate(() => window.rotlab.state());
  assert.equal(state.gimbal_lock.locked, true);
  // Unknown shapes and wrong argument types do nothing; a valid call with a bad fragment replies with the error.
  const replies = await page.evaluate(async () => {
    const target = document.getElementById('rotlab').contentWindow;
    const got = [];
    const listener = (e) => { if (e.data && e.data.rotlab === 1 && e.data.id) got.push(e.data); };
    window.addEventListener('message', listener);
    for (const junk of ['set q=0,0,0,1', { method: 'set', args: ['q=0,0,0,1'] }, { rotlab: 1, id: 'a', method: 'eval', args: ['1'] },
      { rotlab: 1, id: 'b', method: 'set', args: [42] }, { rotlab: 2, id: 'c', method: 'set', args: ['q=0,0,0,1'] }, null]) {
      target.postMessage(junk, '*');
    }
    target.postMessage({ rotlab: 1, id: 'bad', method: 'set', args: ['q=1,2'] }, '*');
    await new Promise((r) => setTimeout(r, 500));
    window.removeEventListener('message', listener);
    return got;
  });
  assert.deepEqual(replies.map((r) => r.id), ['bad']);
  assert.match(replies[0].result, /expected 4 numbers, got 2/);
  assert.deepEqual((await inner.evaluate(() => window.rotlab.state())).quaternion, state.quaternion);
  await settle(page);
  await screenshot(page, 'embed-example');
  assert.deepEqual(errors, []);
  await context.close();
});

test('touch at 390×844: one finger orbits, two fingers pinch-zoom', { skip: chromiumOnly('a touch-screen context, DevTools touch events and --force-device-scale-factor') }, async () => {
  const phone = await launchScaled(2);
  const { page, context, errors, touch } = await openTouch(phone, { fragment: 'euler=xyz,30,20,10', deviceScaleFactor: 2 });
  assert.equal(await page.evaluate(() => window.devicePixelRatio), 2);
  assert.equal(await page.evaluate(() => document.querySelector('canvas').width), 780, 'a phone\'s pixels');
  const before = (await page.evaluate(() => window.rotlab.state())).camera;
  // The scene is the upper part of a narrow window (the panel goes under it). A finger on a ring
  // turns the ring: this one starts at the scene's left edge, on no ring, and orbits.
  await touch('touchStart', [[8, 145]]);
  for (let i = 1; i <= 10; i++) await touch('touchMove', [[8 + 8 * i, 145 + 2 * i]]);
  await touch('touchEnd', []);
  await page.waitForFunction((yaw) => window.rotlab.state().camera.yaw_degrees !== yaw, before.yaw_degrees);
  const orbited = (await page.evaluate(() => window.rotlab.state())).camera;
  await touch('touchStart', [[150, 200], [250, 200]]);
  for (let i = 1; i <= 10; i++) await touch('touchMove', [[150 - 5 * i, 200], [250 + 5 * i, 200]]);
  await touch('touchEnd', []);
  await page.waitForFunction((d) => window.rotlab.state().camera.distance < d, orbited.distance);
  await settle(page);
  const png = await screenshot(page, 'touch-390x844');
  assert.ok(distinctColours(png, [0, 0, png.width, png.height]) > 20);
  // eframe listens to touchmove on the document, where Chrome makes listeners passive and logs an
  // intervention when eframe calls preventDefault; the canvas has touch-action: none, so the page
  // never scrolls. Any other console error fails the test.
  const intervention = /Unable to preventDefault inside passive event listener/;
  assert.deepEqual(errors.filter((e) => !intervention.test(e)), []);
  await context.close();
  await phone.close();
});

test(`offline: after one visit the service worker serves the page (the ${BACKEND} build) with the server stopped`, async () => {
  // A private server, so stopping it does not disturb the other tests.
  const server = await serveDir(() => DIST);
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(`${server.url}?backend=${BACKEND}#euler=xyz,10,20,30`);
  await page.evaluate(() => window.rotlab.ready);
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(async () => (await caches.keys()).some((k) => k.startsWith('rotlab-')));
  await page.waitForFunction(async (file) => {
    const cache = await caches.open((await caches.keys()).find((k) => k.startsWith('rotlab-')));
    return !!(await cache.match(file));
  }, BUILD_FILES[BACKEND].wasm);
  await server.close();
  await page.reload();
  await page.evaluate(() => window.rotlab.ready);
  const state = await page.evaluate(() => window.rotlab.state());
  assert.ok(Math.abs(state.euler.degrees[2] - 30) < 1e-9, 'the fragment survived the offline reload');
  assert.equal(state.build, BACKEND, 'offline, the page runs the build it used online');
  await settle(page);
  await screenshot(page, 'offline-reload');
  await context.close();
});

test('Save PNG (the S key) offers a download of the scene', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,10' });
  await page.mouse.click(900, 400);
  await settle(page); // the click's frame first: on a loaded software renderer frames take ~0.3 s
  const download = page.waitForEvent('download', { timeout: 30000 });
  await page.keyboard.press('s');
  const file = await download;
  assert.equal(file.suggestedFilename(), 'rotlab-scene.png');
  const saved = await file.path();
  const bytes = fs.readFileSync(saved);
  assert.equal(bytes.subarray(1, 4).toString(), 'PNG');
  assert.ok(bytes.length > 10000, `PNG of the scene is only ${bytes.length} bytes`);
  assert.deepEqual(errors, []);
});

test('nothing lost: the state survives a reload through the URL fragment', async () => {
  const { page, errors } = await open(browser);
  assert.equal(await page.evaluate(() => window.rotlab.set('euler=ZXZ,40,60,-20&lecture=1')), null);
  const before = await page.evaluate(() => window.rotlab.state());
  await page.waitForFunction(() => window.location.hash.includes('conv=ZXZ'));
  assert.equal(typeof (await page.evaluate(() => window.rotlab.set('m=1,0,0,0,1,0,0,0,-1'))), 'string');
  await page.reload();
  await page.evaluate(() => window.rotlab.ready);
  const after = await page.evaluate(() => window.rotlab.state());
  assert.deepEqual(after.quaternion, before.quaternion);
  assert.equal(after.euler.seq, 'ZXZ');
  assert.equal(after.lecture, true);
  assert.deepEqual(errors, []);
});

test('a panic shows a visible message with a reload link over the last frame', async () => {
  // The release app offers no way to panic on purpose, so the test stands in for eframe's panic
  // handler: the served wasm-bindgen glue reports a panic message once `window.__test_panic` is set.
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.route(`**/${BUILD_FILES[BACKEND].glue}`, async (route) => {
    const response = await route.fetch();
    const body = `${await response.text()}
WebHandle.prototype.panic_message = function () { return window.__test_panic; };`;
    await route.fulfill({ response, body });
  });
  const page = await context.newPage();
  await page.goto(`${BASE_URL}?backend=${BACKEND}#euler=xyz,30,20,10`);
  await page.evaluate(() => window.rotlab.ready);
  await page.evaluate(() => { window.__test_panic = 'index out of bounds: <b>not html</b>'; });
  await page.waitForFunction(() => document.getElementById('rotlab_status').className === 'error', null, { timeout: 5000 });
  const status = await page.evaluate(() => {
    const s = document.getElementById('rotlab_status');
    return { text: s.textContent, bold: s.querySelectorAll('b').length, link: s.querySelector('a')?.textContent };
  });
  assert.match(status.text, /internal error: index out of bounds: <b>not html<\/b>/);
  assert.equal(status.bold, 0, 'the message is text, not HTML');
  assert.equal(status.link, 'Reload rotlab');
  const png = await screenshot(page, 'panic-message');
  assert.ok(distinctColours(png, [0, 0, png.width, png.height]) > 5, 'not a blank page');
  await Promise.all([page.waitForEvent('load'), page.click('text=Reload rotlab')]);
  await page.waitForFunction(() => window.rotlab !== undefined);
  await page.evaluate(() => window.rotlab.ready);
  assert.ok(Math.abs((await page.evaluate(() => window.rotlab.state())).euler.degrees[0] - 30) < 1e-9, 'reload keeps the rotation');
  await context.close();
});

test('a first visit without a fragment shows the welcome card; a link or a return visit does not', async () => {
  const first = await open(browser, { firstVisit: true });
  await settle(first.page);
  assert.equal((await first.page.evaluate(() => window.rotlab.state())).welcome, true);
  await screenshot(first.page, 'first-visit-card');
  const linked = await open(browser, { firstVisit: true, fragment: 'euler=xyz,30,0,0' });
  assert.equal((await linked.page.evaluate(() => window.rotlab.state())).welcome, false, 'a link shows what it links to');
  const back = await open(browser);
  assert.equal((await back.page.evaluate(() => window.rotlab.state())).welcome, false, 'a return visit');
  assert.deepEqual([...first.errors, ...linked.errors, ...back.errors], []);
});
