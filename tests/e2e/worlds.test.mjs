// Every world's conventions in the real page: the frame presets and the reading toggle from the
// URL and the JS API (validated like the other keys, reported by rotlab.state(), redrawing the
// scene while the body does not move), and rotlab.identify, the convention detective.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, state, set } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });


/// Pixels that differ (any channel by more than 40) between two screenshots, in the scene's half.
function changed(a, b) {
  let n = 0;
  for (let y = 0; y < a.height; y += 2) {
    for (let x = Math.floor(a.width / 2); x < a.width; x += 2) {
      const i = (y * a.width + x) * 4;
      if (Math.abs(a.data[i] - b.data[i]) > 40 || Math.abs(a.data[i + 1] - b.data[i + 1]) > 40
        || Math.abs(a.data[i + 2] - b.data[i + 2]) > 40) n++;
    }
  }
  return n;
}

test('frame presets: every key, reported, in the address bar, the body kept', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,20,30,40' });
  const start = await state(page);
  assert.equal(start.frame, 'ros');
  assert.equal(start.reading, 'active');
  assert.equal(start.quat_convention, 'hamilton');
  await settle(page);
  const ros = await screenshot(page, 'worlds-ros');
  for (const frame of ['ned', 'gl', 'unity', 'unreal', 'blender', 'ros']) {
    assert.equal(await set(page, `frame=${frame}`), null, frame);
    const s = await state(page);
    assert.equal(s.frame, frame);
    assert.deepEqual(s.quaternion, start.quaternion, `${frame}: the body does not move`);
  }
  assert.equal(await set(page, 'frame=unity&quat=jpl'), null);
  await settle(page);
  const hash = await page.evaluate(() => window.location.hash);
  assert.ok(hash.includes('frame=unity') && hash.includes('quat=jpl'), hash);
  assert.equal((await state(page)).quat_convention, 'jpl');
  const unity = await screenshot(page, 'worlds-unity');
  assert.ok(changed(ros, unity) > 50, 'the world axes are redrawn along Unity\'s x, y, z');
  const err = await set(page, 'frame=maya');
  assert.equal(err, "frame: expected ros, ned, gl, unity, unreal or blender, got 'maya'");
  assert.equal((await state(page)).frame, 'unity', 'a rejected key changes nothing');
  assert.equal(typeof await set(page, 'quat=ijk'), 'string');
  assert.deepEqual(errors, []);
});

test('the reading toggle: passive turns the frame axes, not the body', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,0,0,90' });
  await settle(page);
  const active = await screenshot(page, 'worlds-active');
  assert.equal(await set(page, 'reading=passive'), null);
  await settle(page);
  const s = await state(page);
  assert.equal(s.reading, 'passive');
  assert.deepEqual(s.quaternion[0].toFixed(6), Math.SQRT1_2.toFixed(6), 'the same rotation');
  const passive = await screenshot(page, 'worlds-passive');
  assert.ok(changed(active, passive) > 50, 'the scene shows another thing moving');
  assert.equal(typeof await set(page, 'reading=both'), 'string');
  assert.equal((await state(page)).reading, 'passive');
  assert.equal(await set(page, 'reading=active'), null);
  assert.deepEqual(errors, []);
});

test('rotlab.identify lists readings best first, all within the tolerance', async () => {
  const { page, errors } = await open(browser);
  const fits = await page.evaluate(() => window.rotlab.identify(
    '0, 0, 0.7071067811865476, 0.7071067811865476', '0, 0, 90'));
  assert.ok(Array.isArray(fits) && fits.length > 0, JSON.stringify(fits));
  assert.ok(fits.every((f) => f.error <= 1e-6 && typeof f.reading === 'string'));
  assert.match(fits[0].reading, /scalar last/);
  for (let i = 1; i < fits.length; i++) assert.ok(fits[i].error >= 0);
  // MATLAB's angle2dcm example, printed with 4 decimals: a passive DCM of ZYX yaw-pitch-roll.
  const dcm = await page.evaluate(() => window.rotlab.identify(
    'dcm =\n    0.7036    0.7036   -0.0998\n   -0.7071    0.7071         0\n    0.0706    0.0706    0.9950',
    '0.7854, 0.1, 0'));
  assert.match(dcm[0].reading, /passive/);
  assert.match(dcm[0].call, /from_euler\('ZYX'/);
  // Unity's worked example: Quaternion.Euler(0, 90, 0) takes forward to right.
  const unity = await page.evaluate(() => window.rotlab.identify('0, 90, 0', '0,0,1 -> 1,0,0, 0,1,0 -> 0,1,0'));
  assert.ok(unity.some((f) => /Quaternion\.Euler/.test(f.reading)), JSON.stringify(unity));
  const bad = await page.evaluate(() => window.rotlab.identify('1 2', '0 0 0'));
  assert.equal(typeof bad, 'string');
  assert.deepEqual(errors, []);
});
