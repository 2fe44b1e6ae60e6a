// The walking skeleton: the real page renders, the JS API and the URL fragment drive it.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, countColour, distinctColours, webGpuAvailable, launchWithoutGpu, BASE_URL, BACKEND } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

test(`the page renders the scene on ${BACKEND} and reports its state`, async () => {
  const { page, errors, readyMs } = await open(browser);
  console.log(`ready after ${readyMs} ms (${BACKEND})`);
  const state = await page.evaluate(() => window.rotlab.state());
  assert.equal(state.backend, BACKEND);
  assert.equal(state.build, BACKEND, 'each backend runs its own build (README "Two builds")');
  assert.deepEqual(state.quaternion, [1, 0, 0, 0]);
  assert.equal(state.euler.seq, 'xyz');
  assert.ok([1, 4].includes(state.msaa), `msaa ${state.msaa}`);
  await settle(page);
  const png = await screenshot(page, `skeleton-${BACKEND}`);
  // The scene (right of the panel) is not blank and shows the body's axis colours.
  const sceneRect = [400, 0, png.width, png.height];
  assert.ok(distinctColours(png, sceneRect) > 20, 'scene looks blank');
  assert.ok(countColour(png, [220, 60, 60], { rect: sceneRect, tolerance: 60 }) > 30, 'no red x axis in the scene');
  assert.ok(countColour(png, [70, 190, 80], { rect: sceneRect, tolerance: 60 }) > 30, 'no green y axis in the scene');
  // The panel's background is the renderer's flat backdrop (egui fills no panel): between its
  // text it is exactly the dark theme's panel colour.
  const panelRect = [0, 30, 330, png.height];
  const panelPixels = (panelRect[2] - panelRect[0]) * (panelRect[3] - panelRect[1]);
  const background = countColour(png, [27, 27, 27], { rect: panelRect, tolerance: 1 });
  assert.ok(background > 0.4 * panelPixels, `only ${background} of ${panelPixels} panel pixels have the panel colour`);
  assert.deepEqual(errors, []);
});

test('rotlab.set(euler=xyz,30,0,0) gives q = (cos 15°, sin 15°, 0, 0)', async () => {
  const { page, errors } = await open(browser);
  const err = await page.evaluate(() => window.rotlab.set('euler=xyz,30,0,0'));
  assert.equal(err, null);
  const { quaternion, euler, matrix } = await page.evaluate(() => window.rotlab.state());
  const h = 15 * Math.PI / 180;
  [Math.cos(h), Math.sin(h), 0, 0].forEach((v, i) => close(quaternion[i], v, 1e-12, `q[${i}]`));
  close(euler.degrees[0], 30, 1e-9, 'alpha');
  close(matrix[1][1], Math.cos(2 * h), 1e-12, 'm22');
  await page.waitForFunction(() => window.location.hash.startsWith('#q='));
  await settle(page);
  await screenshot(page, 'skeleton-euler-30');
  assert.deepEqual(errors, []);
});

test('#q=… in the URL on load sets the state, and hashchange applies a new one', async () => {
  const { page, errors } = await open(browser, { fragment: 'q=0,0,0,1' });
  let state = await page.evaluate(() => window.rotlab.state());
  assert.deepEqual(state.quaternion, [0, 0, 0, 1]);
  close(state.axis_angle.degrees, 180, 1e-12, 'angle');
  await page.evaluate(() => { window.location.hash = 'axis=0,0,1&angle=90'; });
  await page.waitForFunction(() => Math.abs(window.rotlab.state().axis_angle.degrees - 90) < 1e-9);
  state = await page.evaluate(() => window.rotlab.state());
  close(state.quaternion[0], Math.SQRT1_2, 1e-15, 'w');
  close(state.quaternion[3], Math.SQRT1_2, 1e-15, 'z');
  // hashchange is queued: a frame may write the previous state back into the address bar
  // before it fires. The new fragment must still win (the event's newURL, not location.hash).
  await page.evaluate(() => {
    window.location.hash = 'axis=1,0,0&angle=60';
    window.history.replaceState(null, '', '#q=1,0,0,0');
  });
  await page.waitForFunction(() => Math.abs(window.rotlab.state().axis_angle.degrees - 60) < 1e-9);
  assert.deepEqual(errors, []);
});

test('a bad fragment returns an error and keeps the state', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,10,20,30' });
  const before = await page.evaluate(() => window.rotlab.state());
  for (const bad of ['q=1,2,3', 'q=0,0,0,0', 'm=1,0,0,0,1,0,0,0,-1', 'euler=xyz,1,2', 'nonsense', 'q=nan,0,0,0']) {
    const err = await page.evaluate((f) => window.rotlab.set(f), bad);
    assert.equal(typeof err, 'string', `${bad} should be rejected`);
    assert.ok(err.length > 5, `message for ${bad}: ${err}`);
  }
  assert.match(await page.evaluate(() => window.rotlab.set('q=1,2,3')), /expected 4 numbers, got 3/);
  assert.deepEqual(await page.evaluate(() => window.rotlab.state()), before);
  assert.deepEqual(errors, []);
});

test('gimbal lock: β near 90° is reported', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,20,89.5,10' });
  const state = await page.evaluate(() => window.rotlab.state());
  assert.equal(state.gimbal_lock.locked, true);
  close(state.gimbal_lock.margin_degrees, 0.5, 1e-6, 'margin');
  await settle(page);
  await screenshot(page, 'skeleton-gimbal-lock');
  assert.deepEqual(errors, []);
});

test('WebGPU renders too, where the browser offers it', async (t) => {
  const probe = await open(browser, { backend: 'webgl2' });
  const available = await webGpuAvailable(probe.page);
  await probe.context.close();
  if (!available) { t.skip('this browser offers no WebGPU adapter'); return; }
  const { page, errors, readyMs } = await open(browser, { backend: 'webgpu', fragment: 'euler=xyz,30,20,10' });
  console.log(`ready after ${readyMs} ms (webgpu)`);
  const state = await page.evaluate(() => window.rotlab.state());
  assert.equal(state.backend, 'webgpu');
  await settle(page);
  const png = await screenshot(page, 'skeleton-webgpu');
  assert.ok(distinctColours(png, [400, 0, png.width, png.height]) > 20, 'scene looks blank');
  assert.deepEqual(errors, []);
});

test('without WebGPU and WebGL2 the page says so in plain text', async () => {
  const bare = await launchWithoutGpu();
  try {
    const page = await (await bare.newContext({ viewport: { width: 1280, height: 720 } })).newPage();
    await page.goto(BASE_URL);
    await page.waitForFunction(() => document.getElementById('rotlab_status').className === 'error');
    const text = await page.textContent('#rotlab_status');
    assert.match(text, /needs WebGPU or WebGL2/);
    await screenshot(page, 'no-gpu-message');
  } finally {
    await bare.close();
  }
});
