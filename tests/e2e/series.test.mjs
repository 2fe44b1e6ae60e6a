// The series lab in the real page: a recording loaded by paste (rotlab.loadSeries) and by a file
// dropped on the canvas, rotlab.state().series, scrubbing with rotlab.set("t=…"), and the phone
// path: synthetic deviceorientation events (the DevTools protocol's override) drive the body.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, open, closeAll, settle, screenshot, chromiumOnly, state, set } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const AIRCRAFT = fs.readFileSync(path.resolve(here, '../../assets/series/aircraft-loop.csv'), 'utf8');
const IMU = fs.readFileSync(path.resolve(here, '../../assets/series/imu-record.csv'), 'utf8');

let browser;
/// Drops a file of `text` named `name` on the canvas, as a user dragging it from their desktop.
async function dropFile(page, text, name) {
  await page.evaluate(([text, name]) => {
    const canvas = document.getElementById('rotlab_canvas');
    const data = new DataTransfer();
    data.items.add(new File([text], name, { type: 'text/csv' }));
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
    }
  }, [text, name]);
}

before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });


test('loadSeries by paste, state().series, t= scrubbing', async () => {
  const { page, errors } = await open(browser);
  assert.equal((await state(page)).series, null);
  assert.equal(await set(page, 't=1'), 't: no recording is loaded (rotlab.loadSeries, or drop a file on the page)');
  const bad = await page.evaluate(() => window.rotlab.loadSeries('1 2\n3 4\n'));
  assert.equal(bad, 'each row needs at least 3 numbers (angles, a quaternion, a matrix…); got 2');
  assert.equal(typeof await page.evaluate(() => window.rotlab.loadSeries('0,1,0,0,0', { kind: 'x' })), 'string');
  const ok = await page.evaluate((t) => window.rotlab.loadSeries(t), AIRCRAFT);
  assert.equal(ok, null);
  let s = await state(page);
  assert.equal(s.lab, 'series');
  assert.deepEqual(s.series, { rows: 801, duration_s: 16, t: 0 });
  assert.equal(await set(page, 't=4'), null);
  s = await state(page);
  assert.equal(s.series.t, 4);
  assert.equal(s.quaternion[0], 1, 'the main rotation is not the series (it has its own view)');
  await settle(page);
  await screenshot(page, 'series-aircraft-lock');
  assert.equal(await set(page, 't=-1'), "t: expected a time in seconds (a number ≥ 0), got '-1'");
  assert.equal((await state(page)).series.t, 4);
  const xyzw = await page.evaluate(() => window.rotlab.loadSeries('0,0,0,0.6,0.8\n1,0,0,0,1\n', { quaternion: 'xyzw', time: 's' }));
  assert.equal(xyzw, null);
  assert.deepEqual((await state(page)).series, { rows: 2, duration_s: 1, t: 0 });
  assert.deepEqual(errors, []);
});

test('a file dropped on the canvas is read into the series lab', async () => {
  const { page, errors } = await open(browser);
  await dropFile(page, IMU, 'imu-record.csv');
  await page.waitForFunction(() => window.rotlab.state().series !== null, null, { timeout: 10000 });
  const s = await state(page);
  assert.equal(s.lab, 'series');
  assert.equal(s.series.rows, 2920);
  assert.ok(Math.abs(s.series.duration_s - 29.99) < 1e-9, String(s.series.duration_s));
  assert.equal(await set(page, 't=20.4'), null, 'inside the gap');
  await settle(page);
  await screenshot(page, 'series-imu-dropped');
  assert.deepEqual(errors, []);
});

// A long recording reaches the wasm in parts (loadSeries: 4 Mi characters; a dropped file:
// 2 MiB slices of the File): no row may be lost or read twice where a part ends.
const LONG_ROWS = 90000;
/// `rows` rows of a turn about x: without a header as t,x,y,z,w; with one (and a comment with
/// characters of two bytes in UTF-8) as t,w,x,y,z.
function longText(rows, header) {
  const lines = header ? ['# a long recording: °, α, β in a comment', 't,w,x,y,z'] : [];
  for (let k = 0; k < rows; k++) {
    const [t, s, c] = [(k * 0.01).toFixed(2), Math.sin(k * 1e-4), Math.cos(k * 1e-4)];
    lines.push(header ? `${t},${c},${s},0,0` : `${t},${s},0,0,${c}`);
  }
  return `${lines.join('\n')}\n`;
}

test('a long text and a long dropped file are read in parts, every row once', async () => {
  const { page, errors } = await open(browser);
  const plain = longText(LONG_ROWS, false);
  assert.ok(plain.length > 4 * 1024 * 1024, `${plain.length} characters: more than one part`);
  const ok = await page.evaluate((t) => window.rotlab.loadSeries(t, { quaternion: 'xyzw', time: 's' }), plain);
  assert.equal(ok, null);
  let s = await state(page);
  assert.equal(s.series.rows, LONG_ROWS);
  assert.ok(Math.abs(s.series.duration_s - (LONG_ROWS - 1) * 0.01) < 1e-6, String(s.series.duration_s));
  const rows = LONG_ROWS + 7;
  const file = longText(rows, true);
  assert.ok(file.length > 2 * 1024 * 1024, `${file.length} bytes: more than one slice`);
  await dropFile(page, file, 'long.csv');
  await page.waitForFunction((n) => window.rotlab.state().series?.rows === n, rows, { timeout: 60000 });
  s = await state(page);
  assert.ok(Math.abs(s.series.duration_s - (rows - 1) * 0.01) < 1e-6, String(s.series.duration_s));
  await settle(page);
  await screenshot(page, 'series-long-dropped');
  assert.deepEqual(errors, []);
});

/// The centre of the pixels of `rgb` (±8) in `rect`, or null.
function find(png, rgb, [x0, y0, x1, y1]) {
  let n = 0; let sx = 0; let sy = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      if (Math.abs(png.data[i] - rgb[0]) <= 8 && Math.abs(png.data[i + 1] - rgb[1]) <= 8
        && Math.abs(png.data[i + 2] - rgb[2]) <= 8) { n++; sx += x; sy += y; }
    }
  }
  return n > 40 ? { x: sx / n, y: sy / n } : null;
}

test('the phone: synthetic device orientation drives the body, upright is the lock of ZXY', { skip: chromiumOnly('the DevTools protocol\'s DeviceOrientation override') }, async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=series' });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('DeviceOrientation.setDeviceOrientationOverride', { alpha: 30, beta: 0, gamma: 0 });
  await settle(page);
  const shot = await screenshot(page, 'series-device-off');
  // The "use this device" button, filled with the gimbal warning's amber, in the lab panel.
  const button = find(shot, [230, 160, 30], [shot.width - 420, 0, shot.width, shot.height]);
  assert.ok(button, 'the device button is shown where DeviceOrientationEvent exists');
  await page.mouse.click(button.x, button.y);
  await page.waitForFunction(() => Math.abs(window.rotlab.state().quaternion[0] - Math.cos(Math.PI / 12)) < 1e-9,
    null, { timeout: 10000 });
  let s = await state(page);
  // alpha = 30°: a turn of 30° about the vertical (rotlab's z).
  assert.ok(Math.abs(s.quaternion[3] - Math.sin(Math.PI / 12)) < 1e-9, JSON.stringify(s.quaternion));
  await cdp.send('DeviceOrientation.setDeviceOrientationOverride', { alpha: 0, beta: 90, gamma: 0 });
  await page.waitForFunction(() => Math.abs(window.rotlab.state().quaternion[1] - Math.SQRT1_2) < 1e-9,
    null, { timeout: 10000 });
  assert.equal(await set(page, 'conv=ZXY'), null);
  s = await state(page);
  assert.equal(s.gimbal_lock.locked, true, 'upright is the lock of W3C\'s Z-X′-Y″');
  await settle(page);
  await screenshot(page, 'series-device-upright');
  assert.deepEqual(errors, []);
});
