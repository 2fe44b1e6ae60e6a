// The README's screenshots, taken from the built page: docs/screenshot.png (1280×720) and
// docs/screenshot-phone.png (a 390×844 phone at 2 device pixels per CSS pixel, laid out as a
// phone lays it out, saved at 390×844 CSS pixels' worth of the 780×1688 canvas, halved).
// Run against a server of dist/: ROTLAB_URL=http://127.0.0.1:8080/ node tests/bench/readme-shots.mjs
import { launch, launchScaled, settle } from '../e2e/harness.mjs';
import { BASE_URL } from '../e2e/harness.mjs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const docs = path.join(path.dirname(fileURLToPath(import.meta.url)), '../../docs');
const fragment = 'euler=xyz,30,20,10';

async function take(browser, viewport, file, scale) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: scale });
  await context.addInitScript(() => window.localStorage.setItem('rotlab.visited', '1'));
  const page = await context.newPage();
  await page.goto(`${BASE_URL}?backend=webgl2#${fragment}`);
  await page.evaluate(() => window.rotlab.ready);
  await settle(page);
  await page.waitForTimeout(500);
  await page.screenshot({ path: path.join(docs, file), scale: 'css' });
  await context.close();
}

const desk = await launch();
await take(desk, { width: 1280, height: 720 }, 'screenshot.png', 1);
await desk.close();
const phone = await launchScaled(2);
await take(phone, { width: 390, height: 844 }, 'screenshot-phone.png', 2);
await phone.close();
console.log('readme-shots: docs/screenshot.png, docs/screenshot-phone.png');
