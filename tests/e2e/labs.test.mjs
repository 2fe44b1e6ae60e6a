// The labs: opened and closed through the JS API and the URL fragment, a screenshot of each.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, distinctColours } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

test('rotlab.set("lab=…") opens a lab, lab=none closes it, an unknown lab is an error', async () => {
  const { page, errors } = await open(browser);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, null);
  assert.equal(await page.evaluate(() => window.rotlab.set('lab=interp')), null);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, 'interp');
  assert.equal(await page.evaluate(() => window.rotlab.set('lab=none')), null);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, null);
  const err = await page.evaluate(() => window.rotlab.set('lab=nope'));
  assert.equal(typeof err, 'string');
  assert.match(err, /unknown lab/);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, null);
  assert.deepEqual(errors, []);
});

test('#lab=compose in the URL opens the lab on load', async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=compose' });
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, 'compose');
  assert.deepEqual(errors, []);
});

for (const lab of ['interp', 'compose', 'apply', 'infer', 'euler', '2d', 'spline', 'tour']) {
  test(`screenshot of lab=${lab}`, async () => {
    const { page, errors } = await open(browser, { fragment: `axis=1,-2,0.5&angle=60&lab=${lab}` });
    assert.equal((await page.evaluate(() => window.rotlab.state())).lab, lab);
    await settle(page);
    const png = await screenshot(page, `labs-${lab}`);
    // The central area (between the two panels) is drawn, not blank.
    assert.ok(distinctColours(png, [400, 40, 900, 680]) > 20, `lab ${lab} looks blank`);
    assert.deepEqual(errors, []);
  });
}

/// The quaternion of the page's rotation, sign-normalised (w ≥ 0) for comparisons.
async function quaternion(page) {
  const q = (await page.evaluate(() => window.rotlab.state())).quaternion;
  return q[0] < 0 ? q.map((c) => -c) : q;
}

function close(a, b, tol = 1e-9) {
  return a.every((x, i) => Math.abs(x - b[i]) <= tol);
}

test('lab=tour: opening applies step 1, N and P step through the presets', async () => {
  const { page, errors } = await open(browser, { fragment: 'conv=zxz&lab=tour' });
  await page.waitForFunction(() => window.rotlab.state().euler.seq === 'xyz');
  let state = await page.evaluate(() => window.rotlab.state());
  assert.equal(state.lab, 'tour');
  const step1 = state.euler.degrees;
  assert.ok(close(step1, [20, -15, 35], 1e-6), `step 1: ${step1}`);
  await page.mouse.click(650, 400); // focus the scene, not a text field
  await page.keyboard.press('n');
  // Step 2: the notes' example matrix, X(30°)·Z(60°), in intrinsic XYZ.
  await page.waitForFunction(() => Math.abs(window.rotlab.state().matrix[0][0] - 0.5) < 1e-9);
  state = await page.evaluate(() => window.rotlab.state());
  const s = Math.sqrt(3);
  const want = [[0.5, -s / 2, 0], [0.75, s / 4, -0.5], [s / 4, 0.25, s / 2]];
  assert.ok(state.matrix.every((row, i) => close(row, want[i])), JSON.stringify(state.matrix));
  // Shown in the convention the notes built it in: intrinsic X-Y′-Z″ (30°, 0°, 60°).
  assert.equal(state.euler.seq, 'XYZ');
  assert.deepEqual(state.euler.degrees, [30, 0, 60]);
  await settle(page);
  await screenshot(page, 'labs-tour-step2');
  await page.keyboard.press('p');
  await page.waitForFunction(() => Math.abs(window.rotlab.state().euler.degrees[0] - 20) < 1e-6);
  assert.deepEqual(errors, []);
});

test('lab=spline: N jumps to the next keyframe and Space plays', async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=spline' });
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, 'spline');
  await settle(page);
  const before = await screenshot(page, 'labs-spline-key0');
  await page.mouse.click(650, 400);
  await page.keyboard.press('n');
  await settle(page);
  const after = await screenshot(page, 'labs-spline-key1');
  // The body moved to keyframe 1: the central area changed.
  let changed = 0;
  for (let y = 40; y < 680; y += 2) {
    for (let x = 360; x < 940; x += 2) {
      const i = (y * before.width + x) * 4;
      if (Math.abs(before.data[i] - after.data[i]) + Math.abs(before.data[i + 1] - after.data[i + 1]) > 30) changed++;
    }
  }
  assert.ok(changed > 500, `only ${changed} pixels changed after N`);
  // Space plays: frames keep coming without input.
  const frames = await page.evaluate(() => window.rotlab.frames());
  await page.keyboard.press('Space');
  // Software rendering on a busy machine draws a few frames a second: wait for some.
  await page.waitForFunction((f) => window.rotlab.frames() > f + 3, frames, { timeout: 20000 });
  await page.keyboard.press('Space');
  assert.deepEqual(errors, []);
});
