// The edit stream in the real page: a slider dragged with real mouse events is one undo entry,
// and the Euler angles a link, rotlab.set or a tour step gives are the ones shown and reported.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, openTouch, closeAll, settle, screenshot, chromiumOnly } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

const state = (page) => page.evaluate(() => window.rotlab.state());
/// Waits for the next frame: a drag is a press, moves and a release in frames of their own (on a
/// loaded machine a browser may otherwise hand the page all of them between two frames).
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/// Where the α slider's rail is on a 1280×720 page (the panel's first slider; its handle sits in
/// the middle of the rail at α = 0).
async function alphaRail(page) {
  // The rail is found by dragging: a press in the middle of the rail changes nothing at α = 0,
  // and a small move right raises α. Scan down the panel for the first row where it does.
  for (let y = 260; y <= 340; y += 4) {
    await page.mouse.move(89, y);
    await page.mouse.down();
    await page.mouse.move(99, y, { steps: 2 });
    await page.mouse.up();
    await settle(page);
    const s = await state(page);
    if (s.euler.degrees[0] > 0.5 && s.euler.degrees[1] === 0 && s.euler.degrees[2] === 0) {
      await page.keyboard.press('Control+z');
      await settle(page);
      return y;
    }
    if (s.quaternion[0] !== 1) {
      await page.evaluate(() => window.rotlab.set('q=1,0,0,0'));
    }
  }
  throw new Error('no α slider found on the panel');
}

test('one drag of the α slider is one undo entry', async () => {
  const { page, errors } = await open(browser);
  const y = await alphaRail(page);
  const start = await state(page);
  assert.deepEqual(start.quaternion, [1, 0, 0, 0]);

  // One stroke in many frames: the rotation follows every frame.
  await page.mouse.move(89, y);
  await page.mouse.down();
  const seen = new Set();
  for (let i = 1; i <= 8; i++) {
    await page.mouse.move(89 + 6 * i, y);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    seen.add((await state(page)).euler.degrees[0]);
  }
  await page.mouse.up();
  await settle(page);
  const dragged = await state(page);
  assert.ok(dragged.euler.degrees[0] > 20, `α after the drag: ${dragged.euler.degrees[0]}`);
  assert.ok(seen.size >= 6, `the body followed the drag live (${seen.size} distinct α)`);
  await screenshot(page, 'edits-alpha-dragged');

  await page.keyboard.press('Control+z');
  await settle(page);
  const undone = await state(page);
  assert.deepEqual(undone.quaternion, [1, 0, 0, 0], 'one Ctrl+Z undoes the whole drag');
  assert.deepEqual(undone.euler.degrees, [0, 0, 0]);

  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  assert.deepEqual((await state(page)).euler.degrees, dragged.euler.degrees, 'redo brings it back whole');
  assert.deepEqual(errors, []);
});

test('euler=xyz,30,90,20 shows and reports (30, 90, 20): by link, rotlab.set and the tour', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,90,20' });
  let s = await state(page);
  assert.deepEqual(s.euler, { seq: 'xyz', degrees: [30, 90, 20] }, 'by link');
  assert.equal(s.gimbal_lock.locked, true);
  await settle(page);
  await screenshot(page, 'edits-given-angles-at-lock');

  assert.equal(await page.evaluate(() => window.rotlab.set('euler=xyz,0,0,0')), null);
  assert.equal(await page.evaluate(() => window.rotlab.set('euler=xyz,30,90,20')), null);
  s = await state(page);
  assert.deepEqual(s.euler, { seq: 'xyz', degrees: [30, 90, 20] }, 'by rotlab.set');

  // The tour's gimbal-lock step (step 6, after "Three degrees of freedom") is a preset given by
  // these angles.
  assert.equal(await page.evaluate(() => window.rotlab.set('lab=tour')), null);
  await settle(page);
  for (let i = 0; i < 5; i++) {
    await page.keyboard.press('n');
    await settle(page);
  }
  s = await state(page);
  assert.equal(s.lab, 'tour');
  assert.deepEqual(s.euler, { seq: 'xyz', degrees: [30, 90, 20] }, 'by the tour');
  assert.deepEqual(errors, []);
});

test('a gimbal ring dragged with the mouse turns its angle only, as one undo entry', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,40' });
  await settle(page);
  const handles = await page.evaluate(() => window.rotlab.handles());
  assert.deepEqual(handles.map((h) => h.id), ['angle', 'axis', 'body', 'ring:0', 'ring:1', 'ring:2']);
  const before = await state(page);
  // The origin projects into the middle of the scene (right of the panel).
  const [cx, cy] = await page.evaluate(() => window.rotlab.project([0, 0, 0]));
  assert.ok(cx > 340 && cx < 1280 && cy > 30 && cy < 720, `origin at ${cx}, ${cy}`);
  assert.equal(await page.evaluate(() => window.rotlab.project([100, 0, 0])), null, 'behind the camera');

  // Drag the α ring (ring:0) round the origin: a quarter circle about the ring's screen centre.
  const ring = handles.find((h) => h.id === 'ring:0');
  await page.mouse.move(ring.x, ring.y);
  await frame(page);
  await page.mouse.down();
  await frame(page);
  const r = Math.hypot(ring.x - cx, ring.y - cy);
  const a0 = Math.atan2(ring.y - cy, ring.x - cx);
  for (let k = 1; k <= 10; k++) {
    const a = a0 + (k / 10) * 0.8;
    await page.mouse.move(cx + r * Math.cos(a), cy + r * Math.sin(a));
  }
  await frame(page);
  await page.mouse.up();
  await settle(page);
  const after = await state(page);
  assert.ok(Math.abs(after.euler.degrees[0] - before.euler.degrees[0]) > 5, `α moved: ${after.euler.degrees}`);
  assert.equal(after.euler.degrees[1], 20, 'β kept exactly');
  assert.equal(after.euler.degrees[2], 40, 'γ kept exactly');
  await screenshot(page, 'edits-ring-dragged');

  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await state(page)).euler.degrees, [30, 20, 40], 'one undo undoes the ring drag');
  assert.deepEqual(errors, []);
});

test('the body dragged at its handle turns with the arcball, as one undo entry', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,40' });
  await settle(page);
  const before = await state(page);
  const body = (await page.evaluate(() => window.rotlab.handles())).find((h) => h.id === 'body');
  assert.ok(body, 'the body has a handle');
  await page.mouse.move(body.x, body.y);
  await frame(page);
  await page.mouse.down();
  await frame(page);
  for (let k = 1; k <= 8; k++) await page.mouse.move(body.x + 8 * k, body.y - 3 * k);
  await screenshot(page, 'edits-arcball-dragging');
  await page.mouse.up();
  await settle(page);
  const after = await state(page);
  assert.notDeepEqual(after.quaternion, before.quaternion, 'the body turned');
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await state(page)).quaternion, before.quaternion, 'one undo undoes the drag');
  assert.deepEqual(errors, []);
});

test('on a phone a finger on a ring turns it (390×844, touch)', { skip: chromiumOnly('a touch-screen context and DevTools touch events') }, async () => {
  const { page, context, errors, touch } = await openTouch(browser, { fragment: 'euler=xyz,30,20,40' });
  await settle(page);
  const ring = (await page.evaluate(() => window.rotlab.handles())).find((h) => h.id === 'ring:2');
  assert.ok(ring, 'the γ ring has a handle on the phone');
  const [cx, cy] = await page.evaluate(() => window.rotlab.project([0, 0, 0]));
  const r = Math.hypot(ring.x - cx, ring.y - cy);
  const a0 = Math.atan2(ring.y - cy, ring.x - cx);
  await touch('touchStart', [[ring.x, ring.y]]);
  for (let k = 1; k <= 10; k++) {
    const a = a0 + (k / 10) * 0.6;
    await touch('touchMove', [[cx + r * Math.cos(a), cy + r * Math.sin(a)]]);
  }
  await touch('touchEnd', []);
  await page.waitForFunction(() => window.rotlab.state().euler.degrees[2] !== 40);
  const s = await page.evaluate(() => window.rotlab.state());
  assert.deepEqual([s.euler.degrees[0], s.euler.degrees[1]], [30, 20], 'only γ turned');
  const intervention = /Unable to preventDefault inside passive event listener/;
  assert.deepEqual(errors.filter((e) => !intervention.test(e)), []);
  await context.close();
});

test('lab handles: the infer lab drags its "before" tips, the interp lab names A\'s and B\'s', async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=infer' });
  await settle(page);
  const handles = () => page.evaluate(() => window.rotlab.handles());
  const ids = (await handles()).map((h) => h.id);
  for (const id of ['pair:0', 'pair:1', 'pair:2']) assert.ok(ids.includes(id), `${id} in ${ids}`);
  assert.ok(!ids.includes('body'), 'the body shows the fit here: no handle');
  const tip = (await handles()).find((h) => h.id === 'pair:0');
  await page.mouse.move(tip.x, tip.y);
  await frame(page);
  await page.mouse.down();
  await frame(page);
  for (let k = 1; k <= 6; k++) await page.mouse.move(tip.x - 7 * k, tip.y - 8 * k);
  await frame(page);
  await page.mouse.up();
  await settle(page);
  const moved = (await handles()).find((h) => h.id === 'pair:0');
  assert.ok(Math.hypot(moved.x - tip.x, moved.y - tip.y) > 10, 'the tip followed the drag');
  assert.deepEqual((await state(page)).quaternion, [1, 0, 0, 0], 'the main rotation is untouched');

  await page.evaluate(() => window.rotlab.set('lab=interp'));
  await settle(page);
  const interp = (await handles()).map((h) => h.id);
  for (const id of ['A:ring:0', 'A:body', 'B:ring:2', 'B:body']) {
    assert.ok(interp.includes(id), `${id} in ${interp}`);
  }
  assert.deepEqual(errors, []);
});
