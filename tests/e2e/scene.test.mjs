// The scene in the real page: rings, axis and angle, and the lost axis at gimbal lock are drawn.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, countColour, BACKEND } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

// Colours of the scene (sRGB), as in crates/rotlab_app/src/scene/content.rs. Lit tubes vary in
// brightness, so the tolerance is wide and each colour must cover a good number of pixels.
const RING = { alpha: [0xe8, 0x57, 0x5a], beta: [0x5c, 0xb8, 0x5c], gamma: [0x4a, 0x90, 0xd9] };
const ROTATION_AXIS = [0xf2, 0xd1, 0x6b];
const LOST_AXIS = [0xff, 0x5f, 0xd2];

async function sceneShot(fragment, name) {
  const { page, errors } = await open(browser, { fragment });
  await settle(page);
  const png = await screenshot(page, `scene-${name}-${BACKEND}`);
  assert.deepEqual(errors, []);
  // The scene is right of the panel at 1280×720.
  const rect = [560, 40, png.width, png.height];
  const count = (rgb) => countColour(png, rgb, { rect, tolerance: 45 });
  console.log(name, Object.fromEntries(Object.entries({ ...RING, axis: ROTATION_AXIS, lost: LOST_AXIS }).map(([k, v]) => [k, count(v)])));
  return { count };
}

test('a generic rotation: the three gimbal rings and the rotation axis are drawn', async () => {
  const { count } = await sceneShot('euler=xyz,30,20,10', 'generic');
  for (const [name, rgb] of Object.entries(RING)) assert.ok(count(rgb) > 400, `ring ${name}: ${count(rgb)} px`);
  assert.ok(count(ROTATION_AXIS) > 150, `rotation axis: ${count(ROTATION_AXIS)} px`);
  assert.ok(count(LOST_AXIS) < 50, `no lost axis away from lock: ${count(LOST_AXIS)} px`);
});

test('at gimbal lock the lost axis is drawn', async () => {
  const { count } = await sceneShot('euler=xyz,20,90,10', 'locked');
  assert.ok(count(LOST_AXIS) > 150, `lost axis: ${count(LOST_AXIS)} px`);
});

test('the identity draws no rotation arc but still the rings', async () => {
  const { count } = await sceneShot('q=1,0,0,0', 'identity');
  for (const [name, rgb] of Object.entries(RING)) assert.ok(count(rgb) > 400, `ring ${name}: ${count(rgb)} px`);
  assert.ok(count(ROTATION_AXIS) < 50, `no rotation axis for the identity: ${count(ROTATION_AXIS)} px`);
});
