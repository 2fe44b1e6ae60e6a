// The notes made live: lab=notes, the notes' notation (&notation=notes) and the tour's steps on
// the notes (the other lock, the three degrees of freedom, the worked examples).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, distinctColours } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

function close(a, b, tol = 1e-9) {
  return a.every((x, i) => Math.abs(x - b[i]) <= tol);
}

test('lab=notes opens and draws its page and views', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,40&lab=notes' });
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, 'notes');
  await settle(page);
  const png = await screenshot(page, 'labs-notes');
  assert.ok(distinctColours(png, [400, 40, 900, 680]) > 20, 'lab notes looks blank');
  assert.deepEqual(errors, []);
});

test('notation=notes is kept in the URL; a wrong notation is refused', async () => {
  const { page, errors } = await open(browser, { fragment: 'axis=0,0,1&angle=90&notation=notes' });
  await page.waitForFunction(() => window.location.hash.includes('notation=notes'));
  assert.equal(await page.evaluate(() => window.rotlab.state().notation), 'notes');
  const err = await page.evaluate(() => window.rotlab.set('notation=greek'));
  assert.equal(err, "notation: expected notes or rotlab, got 'greek'");
  assert.equal(await page.evaluate(() => window.rotlab.set('notation=rotlab')), null);
  await page.waitForFunction(() => !window.location.hash.includes('notation='));
  assert.equal(await page.evaluate(() => window.rotlab.state().notation), 'rotlab');
  assert.deepEqual(errors, []);
});

test('the tour: three degrees of freedom, the lock at β = −90°, the notes\' worked examples', async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=tour' });
  await page.waitForFunction(() => window.rotlab.state().lab === 'tour');
  await page.mouse.click(650, 400); // focus the scene, not a text field
  const step = async (times) => {
    for (let i = 0; i < times; i++) await page.keyboard.press('n');
  };
  // Step 5: three degrees of freedom.
  await step(4);
  await page.waitForFunction(() => Math.abs(window.rotlab.state().euler.degrees[0] + 25) < 1e-9);
  // Step 7: β = −90°, shown exactly, where γ + α survives.
  await step(2);
  await page.waitForFunction(() => window.rotlab.state().euler.degrees[1] === -90);
  let state = await page.evaluate(() => window.rotlab.state());
  assert.deepEqual(state.euler.degrees, [30, -90, 20]);
  assert.equal(state.gimbal_lock.locked, true);
  await settle(page);
  await screenshot(page, 'labs-tour-lock-minus-90');
  // Step 14: u = x, α = π/4 is the quarter turn about x.
  await step(7);
  const h = Math.SQRT1_2;
  await page.waitForFunction((h) => Math.abs(window.rotlab.state().quaternion[1] - h) < 1e-12, h);
  state = await page.evaluate(() => window.rotlab.state());
  assert.ok(close(state.quaternion, [h, h, 0, 0], 1e-12), JSON.stringify(state.quaternion));
  // Step 17: Z(π/2), applied to (0, 1, 0) in the apply lab.
  await step(3);
  await page.waitForFunction((h) => Math.abs(window.rotlab.state().quaternion[3] - h) < 1e-12, h);
  state = await page.evaluate(() => window.rotlab.state());
  assert.ok(close(state.quaternion, [h, 0, 0, h], 1e-12), JSON.stringify(state.quaternion));
  await settle(page);
  await screenshot(page, 'labs-tour-right-hand-rule');
  // The tour ends where it did: inference, the last of 21 steps.
  await step(10);
  await page.waitForFunction(() => Math.abs(window.rotlab.state().euler.degrees[2] - 50) < 1e-6);
  assert.deepEqual(errors, []);
});
