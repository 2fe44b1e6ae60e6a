// The panel in the real page: the convention and the rotation through the JS API and the URL
// fragment, Euler ranges of proper conventions, gimbal lock, and screenshots on a projector and a phone.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, distinctColours, state } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

test('conv=ZYX re-expresses the same rotation and is written back to the fragment', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,10' });
  const before = await state(page);
  assert.equal(before.euler.seq, 'xyz');
  assert.equal(await page.evaluate(() => window.rotlab.set('conv=ZYX')), null);
  const after = await state(page);
  assert.equal(after.euler.seq, 'ZYX');
  assert.deepEqual(after.quaternion, before.quaternion, 'the rotation does not change');
  // Intrinsic ZYX is extrinsic xyz read backwards: the angles come back in reverse order.
  [10, 20, 30].forEach((v, i) => close(after.euler.degrees[i], v, 1e-9, `ZYX angle ${i}`));
  await page.waitForFunction(() => window.location.hash.includes('conv=ZYX'));
  const hash = await page.evaluate(() => window.location.hash);
  assert.match(hash, /^#q=[^&]+&conv=ZYX/);
  await settle(page);
  await screenshot(page, 'panel-conv-ZYX');
  assert.deepEqual(errors, []);
});

test('proper conventions report β in [0°, 180°] and the outer angles in (−180°, 180°]', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=zxz,30,45,60' });
  let s = await state(page);
  assert.equal(s.euler.seq, 'zxz');
  [30, 45, 60].forEach((v, i) => close(s.euler.degrees[i], v, 1e-9, `zxz angle ${i}`));
  // A negative middle angle is the same rotation as β > 0 with α and γ turned by 180°.
  assert.equal(await page.evaluate(() => window.rotlab.set('euler=zxz,30,-45,60')), null);
  s = await state(page);
  const [a, b, c] = s.euler.degrees;
  close(b, 45, 1e-9, 'β');
  close(a, -150, 1e-9, 'α');
  close(c, -120, 1e-9, 'γ');
  for (const seq of ['xyx', 'XZX', 'yzy', 'ZYZ']) {
    assert.equal(await page.evaluate((f) => window.rotlab.set(f), `euler=${seq},170,178,-170`), null);
    s = await state(page);
    assert.equal(s.euler.seq, seq);
    assert.ok(s.euler.degrees[1] >= 0 && s.euler.degrees[1] <= 180, `${seq} β = ${s.euler.degrees[1]}`);
    for (const i of [0, 2]) {
      assert.ok(s.euler.degrees[i] > -180 && s.euler.degrees[i] <= 180, `${seq} angle ${i} = ${s.euler.degrees[i]}`);
    }
    assert.equal(s.gimbal_lock.locked, false, `${seq}: 2° from the lock is outside the 1° warning`);
  }
  await page.waitForFunction(() => window.location.hash.includes('conv=ZYZ'));
  assert.deepEqual(errors, []);
});

test('every convention the fragment names becomes state().euler.seq', async () => {
  const { page, errors } = await open(browser);
  for (const seq of ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'XYZ', 'ZXZ', 'yxy', 'ZYX']) {
    assert.equal(await page.evaluate((f) => window.rotlab.set(f), `conv=${seq}`), null);
    assert.equal((await state(page)).euler.seq, seq);
  }
  for (const bad of ['conv=xxz', 'conv=xYz', 'conv=abc']) {
    assert.equal(typeof await page.evaluate((f) => window.rotlab.set(f), bad), 'string', bad);
  }
  assert.equal((await state(page)).euler.seq, 'ZYX', 'a bad convention changes nothing');
  assert.deepEqual(errors, []);
});

test('a reflection matrix is refused with the reason, and the rotation stays', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,10,20,30' });
  const before = await state(page);
  const err = await page.evaluate(() => window.rotlab.set('m=1,0,0,0,1,0,0,0,-1'));
  assert.match(err, /reflection/);
  assert.deepEqual(await state(page), before);
  assert.deepEqual(errors, []);
});

test('panel screenshots: projector 1280×720 and phone 390×844, also at gimbal lock', async () => {
  for (const [name, viewport] of [
    ['panel-1280x720', { width: 1280, height: 720 }],
    ['panel-390x844', { width: 390, height: 844 }],
  ]) {
    const { page, errors } = await open(browser, { viewport, fragment: 'euler=xyz,30,20,10' });
    await settle(page);
    const png = await screenshot(page, name);
    assert.equal(png.width, viewport.width);
    // The panel (left on the projector, bottom on the phone) has text on it.
    const panelRect = viewport.width >= 700
      ? [0, 40, 330, viewport.height]
      : [0, Math.floor(viewport.height * 0.6), viewport.width, viewport.height];
    assert.ok(distinctColours(png, panelRect) > 8, `${name}: the panel looks blank`);

    assert.equal(await page.evaluate(() => window.rotlab.set('euler=xyz,20,89.5,10')), null);
    const s = await state(page);
    assert.equal(s.gimbal_lock.locked, true);
    await settle(page);
    await screenshot(page, `${name}-gimbal-lock`);
    assert.deepEqual(errors, []);
    await closeAll();
  }
});
