// On stage: a presenter's clicker (PageDown/PageUp, the arrows) steps the tour with no press
// dropped, H and `&panel=` hide the panel, and the axis overlay and the ghost are hidden by their
// fragment keys (so an embed can set them) and by rotlab.set.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, state } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

const degrees = async (page) => (await state(page)).euler.degrees;
/// The tour's step 6 (gimbal lock) and step 7 (the lock at β = −90°) are given by Euler angles in
/// x-y-z, shown exactly: they tell which step is on.
const STEP_6 = [30, 90, 20];
const STEP_7 = [30, -90, 20];

test('a clicker steps the tour: 10 quick PageDowns are 10 steps, PageUp and the arrows go back and on', async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=tour' });
  // The keyboard to the page (a blank part of the tour's panel, no field, no ring).
  await page.mouse.click(1200, 690);
  await settle(page);
  const first = await degrees(page);
  // Ten presses as quickly as the browser delivers them, no frame waited for between them.
  for (let i = 0; i < 10; i++) await page.keyboard.press('PageDown');
  await settle(page);
  const eleventh = await degrees(page);
  assert.notDeepEqual(eleventh, first);
  assert.notDeepEqual(eleventh, STEP_6);
  for (let i = 0; i < 5; i++) await page.keyboard.press('PageUp');
  await page.waitForFunction((want) => JSON.stringify(window.rotlab.state().euler.degrees) === JSON.stringify(want), STEP_6);
  assert.deepEqual(await degrees(page), STEP_6, 'step 11 − 5 = step 6');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction((want) => JSON.stringify(window.rotlab.state().euler.degrees) === JSON.stringify(want), STEP_7);
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction((want) => JSON.stringify(window.rotlab.state().euler.degrees) === JSON.stringify(want), STEP_6);
  for (let i = 0; i < 5; i++) await page.keyboard.press('PageDown');
  await page.waitForFunction((want) => JSON.stringify(window.rotlab.state().euler.degrees) === JSON.stringify(want), eleventh);
  assert.deepEqual(errors, []);
});

test('H and &panel=0 hide the panel and the scene takes its room; the fragment says so', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,10' });
  await settle(page);
  assert.equal((await state(page)).shown.panel, true);
  const [shownX] = await page.evaluate(() => window.rotlab.project([0, 0, 0]));
  await page.mouse.click(1200, 690); // the scene: the keyboard to the page
  await page.keyboard.press('h');
  await page.waitForFunction(() => window.rotlab.state().shown.panel === false);
  await page.waitForFunction(() => window.location.hash.includes('panel=0'));
  await settle(page);
  const [hiddenX] = await page.evaluate(() => window.rotlab.project([0, 0, 0]));
  // The scene's centre moves left by about half the panel's width.
  assert.ok(shownX - hiddenX > 100, `the scene's centre ${shownX} → ${hiddenX}`);
  await screenshot(page, 'stage-panel-hidden');
  await page.keyboard.press('h');
  await page.waitForFunction(() => window.rotlab.state().shown.panel === true);
  await page.waitForFunction(() => !window.location.hash.includes('panel=0'));
  assert.equal(await page.evaluate(() => window.rotlab.set('panel=0')), null);
  await page.waitForFunction(() => window.rotlab.state().shown.panel === false);
  assert.equal(await page.evaluate(() => window.rotlab.set('panel=2')) === null, false, 'panel=2 is an error');
  assert.equal((await state(page)).shown.panel, false, 'and keeps the state');
  assert.deepEqual(errors, []);
});

test('&axisangle=0 and &ghost=0 hide the axis overlay (and its handles) and the ghost', async () => {
  const { page, errors } = await open(browser, { fragment: 'euler=xyz,30,20,10&axisangle=0&ghost=0' });
  await settle(page);
  let s = await state(page);
  assert.deepEqual(s.shown, { panel: true, axisangle: false, ghost: false });
  let ids = (await page.evaluate(() => window.rotlab.handles())).map((h) => h.id);
  assert.ok(!ids.includes('axis') && !ids.includes('angle'), ids.join(', '));
  const hidden = await screenshot(page, 'stage-overlays-hidden');
  assert.equal(await page.evaluate(() => window.rotlab.set('axisangle=1&ghost=1')), null);
  await page.waitForFunction(() => window.rotlab.state().shown.axisangle && window.rotlab.state().shown.ghost);
  await settle(page);
  ids = (await page.evaluate(() => window.rotlab.handles())).map((h) => h.id);
  assert.ok(ids.includes('axis') && ids.includes('angle'), ids.join(', '));
  const shown = await screenshot(page, 'stage-overlays-shown');
  // The scene (right of the panel) differs where the axis, the angle arc and the ghost are drawn.
  let differing = 0;
  for (let y = 40; y < shown.height; y += 2) {
    for (let x = 360; x < shown.width; x += 2) {
      const i = (y * shown.width + x) * 4;
      const d = Math.abs(shown.data[i] - hidden.data[i]) + Math.abs(shown.data[i + 1] - hidden.data[i + 1])
        + Math.abs(shown.data[i + 2] - hidden.data[i + 2]);
      if (d > 60) differing += 1;
    }
  }
  assert.ok(differing > 500, `${differing} sampled pixels differ`);
  // The same for the ghost alone: it is drawn, and hidden again by rotlab.set.
  assert.equal(await page.evaluate(() => window.rotlab.set('ghost=0')), null);
  await page.waitForFunction(() => !window.rotlab.state().shown.ghost && window.rotlab.state().shown.axisangle);
  s = await state(page);
  assert.deepEqual(s.shown, { panel: true, axisangle: true, ghost: false });
  assert.deepEqual(errors, []);
});
