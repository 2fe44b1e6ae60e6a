// Shared setup for the browser tests: Debian's Chromium with software WebGL2/WebGPU (the default)
// or Firefox ESR on WebGL2 (ROTLAB_BROWSER=firefox, through the adapter in firefox.mjs), a page
// that fails the test on any console error, and helpers to screenshot and read the canvas.
import { chromium } from 'playwright-core';
import { launchFirefox } from './firefox.mjs';
import { spawnSync } from 'node:child_process';
import { PNG } from 'pngjs';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const BASE_URL = process.env.ROTLAB_URL || 'http://127.0.0.1:8080/';
/// The graphics backend the suite runs on: `cargo xtask test` runs it on webgl2 and again on webgpu.
export const BACKEND = process.env.ROTLAB_BACKEND || 'webgl2';
/// The browser: `chromium` (Debian's, through playwright-core) or `firefox` (Debian's firefox-esr,
/// through puppeteer-core over WebDriver BiDi).
export const BROWSER = process.env.ROTLAB_BROWSER || 'chromium';
export const FIREFOX = BROWSER === 'firefox';

/// A test's `skip` option: false in Chromium; in Firefox, why the test needs Chromium.
export function chromiumOnly(reason) {
  return FIREFOX && `Chromium only: ${reason}`;
}
const here = path.dirname(fileURLToPath(import.meta.url));
/// Where screenshots go: $ROTLAB_SCREENSHOTS (`cargo xtask test` gives each pass its own), or target/screenshots.
export const SCREENSHOTS = path.resolve(process.env.ROTLAB_SCREENSHOTS || path.join(here, '../../target/screenshots'));

// Chromium keeps only the last `--disable-features`, so this one repeats the features Playwright
// turns off (its own switch comes first) and adds the omnibox popup: headless Chromium 156 loads
// that WebUI (chrome://omnibox-popup.top-chrome) into a renderer of its own for every new window,
// i.e. for every browser context, about 0.3 s of CPU competing with the page under test on two
// cores. A user's browser opens it once with its window, not with each page.
const DISABLED_FEATURES = [
  'WebUIOmniboxPopup', 'WebUIOmniboxAimPopup',
  // Playwright's list (playwright-core 1.66), minus the Windows / Edge-only entries.
  'AvoidUnnecessaryBeforeUnloadCheckSync', 'DestroyProfileOnBrowserClose', 'HttpsUpgrades',
  'HttpsFirstBalancedModeAutoEnable', 'LensOverlay', 'MediaRouter', 'PaintHolding',
  'SuppressFullscreenFromUnfocusedView', 'ThirdPartyStoragePartitioning',
  'AvoidCorsURLLoaderRestartOnRedirect', 'OptimizationHints', 'NetworkTimeServiceQuerying',
  'AimEnabled', 'PreconnectToSearch',
];

// Every browser the tests launch: no sandbox (root), nothing from the network, a quiet profile.
const BASE_FLAGS = [
  '--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage',
  `--disable-features=${DISABLED_FEATURES.join(',')}`,
];

const FLAGS = [
  ...BASE_FLAGS,
  // Software rendering: WebGL2 through ANGLE/SwiftShader, WebGPU through SwiftShader's Vulkan.
  '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader',
  '--use-webgpu-adapter=swiftshader',
];

// Where a test file's time goes: browser launches and page loads (a new context and page up to
// rotlab.ready), printed
// once as the file's process exits.
const spent = { launches: 0, launchMs: 0, opens: 0, openMs: 0 };
process.on('exit', () => {
  if (spent.launches + spent.opens === 0) return;
  const s = (ms) => (ms / 1000).toFixed(1);
  console.log(`harness: ${spent.launches} browser launch(es) in ${s(spent.launchMs)} s, `
    + `${spent.opens} page load(s) in ${s(spent.openMs)} s (${BROWSER}, ${BACKEND})`);
});

export async function launch({ flags = FLAGS } = {}) {
  const started = Date.now();
  let browser;
  if (FIREFOX) {
    if (flags !== FLAGS) throw new Error('Chromium flags given to Firefox');
    browser = await launchFirefox();
  } else {
    browser = await chromium.launch({
      executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
      headless: true,
      args: flags,
    });
  }
  spent.launches += 1;
  spent.launchMs += Date.now() - started;
  return boundedClose(browser);
}

/// A browser whose close() gives up after 30 s: then it kills the browsers this process started
/// (by their process ids) and fails, so a hung close fails the file instead of hanging the suite.
/// (Playwright's Chromium close has hung once here, with no page left open.)
function boundedClose(browser) {
  const close = browser.close.bind(browser);
  browser.close = async () => {
    let timer;
    const hung = new Promise((resolve) => { timer = setTimeout(resolve, 30000, 'hung'); });
    const outcome = await Promise.race([close().then(() => 'closed'), hung]);
    clearTimeout(timer);
    if (outcome === 'hung') {
      const children = spawnSync('pgrep', ['-P', String(process.pid)], { encoding: 'utf8' }).stdout
        .split('\n').filter(Boolean).map(Number);
      for (const pid of children) { try { process.kill(pid, 'SIGKILL'); } catch { /* gone */ } }
      throw new Error(`browser.close() did not finish in 30 s (${BROWSER}); killed ${children.join(', ')}`);
    }
  };
  return browser;
}

/// A browser whose screens have `factor` device pixels per CSS pixel. A context's
/// `deviceScaleFactor` alone leaves headless Chromium's `devicePixelContentBoxSize` at the CSS
/// size, so eframe would lay a 390×844 phone out 195 points wide; with the flag as well the canvas
/// has 2× the pixels and the layout is a phone's. Every test at a factor other than 1 uses this.
export async function launchScaled(factor) {
  return launch({ flags: [...FLAGS, `--force-device-scale-factor=${factor}`] });
}

/// A browser with neither WebGPU nor WebGL (the fallback message test).
export async function launchWithoutGpu() {
  if (FIREFOX) return launchFirefox({ gpu: false });
  return launch({ flags: [...BASE_FLAGS, '--disable-3d-apis', '--disable-webgl', '--disable-webgpu', '--disable-gpu'] });
}

const openContexts = new Set();

/// Closes every page opened since the last call (use in afterEach: idle pages still cost CPU).
export async function closeAll() {
  for (const context of openContexts) await context.close().catch(() => {});
  openContexts.clear();
}

/// Opens the page with `?backend=…` and an optional fragment; collects console errors.
/// Every test but the first-visit one opens the page as a returning visitor (no welcome card).
export async function open(browser, { backend = BACKEND, fragment = '', viewport = { width: 1280, height: 720 }, firstVisit = false } = {}) {
  const opening = Date.now();
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  openContexts.add(context);
  if (!firstVisit) await context.addInitScript(() => window.localStorage.setItem('rotlab.visited', '1'));
  const page = await context.newPage();
  const errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
  page.on('pageerror', (err) => errors.push(String(err)));
  const url = `${BASE_URL}?backend=${backend}${fragment ? `#${fragment}` : ''}`;
  const started = Date.now();
  await page.goto(url);
  await page.evaluate(() => window.rotlab.ready);
  const readyMs = Date.now() - started;
  spent.opens += 1;
  spent.openMs += Date.now() - opening;
  return { page, context, errors, readyMs };
}

/// Opens the page in a touch-screen phone context (`hasTouch`, `isMobile`) on WebGL2; `touch(type,
/// points)` sends a DevTools touch event with points [[x, y], …]. Collects console errors.
export async function openTouch(browser, { fragment = '', viewport = { width: 390, height: 844 }, deviceScaleFactor = 1 } = {}) {
  const context = await browser.newContext({ viewport, hasTouch: true, isMobile: true, deviceScaleFactor });
  openContexts.add(context);
  await context.addInitScript(() => window.localStorage.setItem('rotlab.visited', '1'));
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${BASE_URL}?backend=webgl2${fragment ? `#${fragment}` : ''}`);
  await page.evaluate(() => window.rotlab.ready);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
  return { page, context, errors, touch };
}

/// `rotlab.state()` of a page.
export const state = (page) => page.evaluate(() => window.rotlab.state());

/// `rotlab.set(fragment)` on a page: `null` or the error message.
export const set = (page, fragment) => page.evaluate((f) => window.rotlab.set(f), fragment);

/// Makes egui repaint (it is reactive) and waits for the frame to be presented.
export async function settle(page) {
  await page.mouse.move(5, 5);
  await page.mouse.move(6, 6);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForTimeout(150);
}

export async function screenshot(page, name) {
  fs.mkdirSync(SCREENSHOTS, { recursive: true });
  const file = path.join(SCREENSHOTS, `${name}.png`);
  const buffer = await page.screenshot({ path: file });
  return PNG.sync.read(buffer);
}

/// Counts pixels in `png` (optionally inside a rect) close to `rgb` (per-channel tolerance).
export function countColour(png, rgb, { tolerance = 40, rect = null } = {}) {
  const [x0, y0, x1, y1] = rect || [0, 0, png.width, png.height];
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      if (Math.abs(png.data[i] - rgb[0]) <= tolerance && Math.abs(png.data[i + 1] - rgb[1]) <= tolerance
        && Math.abs(png.data[i + 2] - rgb[2]) <= tolerance) n++;
    }
  }
  return n;
}

/// Number of distinct colours (quantised) in a rect: a blank canvas has one or two.
export function distinctColours(png, rect) {
  const [x0, y0, x1, y1] = rect;
  const seen = new Set();
  for (let y = y0; y < y1; y += 2) {
    for (let x = x0; x < x1; x += 2) {
      const i = (y * png.width + x) * 4;
      seen.add(((png.data[i] >> 3) << 10) | ((png.data[i + 1] >> 3) << 5) | (png.data[i + 2] >> 3));
    }
  }
  return seen.size;
}

export async function webGpuAvailable(page) {
  return page.evaluate(async () => !!(navigator.gpu && await navigator.gpu.requestAdapter()));
}

const TYPES = {
  html: 'text/html', js: 'text/javascript', wasm: 'application/wasm', css: 'text/css',
  svg: 'image/svg+xml', webmanifest: 'application/manifest+json', obj: 'text/plain',
};

/// A private static server on a free loopback port, for tests that stop the server, change what
/// it serves or read what was asked of it: `dir()` is the directory served now (identity
/// encoding; `headers` go on every response). Returns `{ url, requests, close }`, `requests`
/// being the path of every request, the page's and its service worker's, in order.
export async function serveDir(dir, { headers = {} } = {}) {
  const requests = [];
  const sockets = new Set();
  const server = http.createServer((req, res) => {
    const root = dir();
    const rel = decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/^\/+/, '') || 'index.html';
    requests.push(rel);
    const file = path.join(root, rel);
    if (!file.startsWith(root) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'content-type': TYPES[path.extname(file).slice(1)] || 'application/octet-stream', ...headers });
    res.end(fs.readFileSync(file));
  });
  server.on('connection', (s) => { sockets.add(s); s.on('close', () => sockets.delete(s)); });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const close = () => new Promise((r) => { server.close(r); for (const s of sockets) s.destroy(); });
  return { url: `http://127.0.0.1:${server.address().port}/`, requests, close };
}

/// Each web build's glue and wasm in dist/ (README "Two builds"; the loader's BUILDS), by the
/// backend the loader picks it for.
export const BUILD_FILES = {
  webgpu: { glue: 'pkg/rotlab.js', wasm: 'pkg/rotlab_bg.wasm' },
  webgl2: { glue: 'pkg/webgl/rotlab_webgl.js', wasm: 'pkg/webgl/rotlab_webgl_bg.wasm' },
};

/// The built dist/ the suite runs against (ROTLAB_DIST, default ../../dist).
export const DIST = path.resolve(process.env.ROTLAB_DIST || path.join(here, '../../dist'));
