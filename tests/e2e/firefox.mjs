// Firefox for the browser tests: Debian's firefox-esr driven by puppeteer-core over WebDriver BiDi
// (Playwright's Firefox is a patched build that cannot be installed here), behind the small part
// of Playwright's API the tests use: contexts with a viewport, init scripts and routes; pages with
// evaluate, waitForFunction, mouse, keyboard, click, screenshot, reload, frames and events.
//
// Firefox has no WebGL without an X display, even headless, so each test process starts its own
// Xvfb (unless DISPLAY is set); WebGL2 then renders with Mesa's llvmpipe.
import puppeteer from 'puppeteer-core';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

let display = null;

/// The X display Firefox draws on: $DISPLAY, or an Xvfb started for this process.
function xDisplay() {
  if (process.env.DISPLAY) return Promise.resolve(process.env.DISPLAY);
  display ??= new Promise((resolve, reject) => {
    // -displayfd: Xvfb picks a free display number and writes it to fd 3 once it accepts clients.
    const xvfb = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1920x1080x24', '-nolisten', 'tcp'], {
      stdio: ['ignore', 'ignore', 'ignore', 'pipe'],
    });
    let out = '';
    xvfb.stdio[3].on('data', (d) => {
      out += d;
      if (out.includes('\n')) resolve(`:${out.trim()}`);
    });
    xvfb.on('error', (e) => reject(new Error(`cannot start Xvfb (apt-get install xvfb): ${e.message}`)));
    xvfb.on('exit', (code) => reject(new Error(`Xvfb exited (${code})`)));
    xvfb.unref();
    process.on('exit', () => xvfb.kill());
  });
  return display;
}

/// Firefox ESR; `gpu: false` turns WebGL and WebGPU off (the fallback message test).
export async function launchFirefox({ gpu = true } = {}) {
  const env = { ...process.env, DISPLAY: await xDisplay() };
  const prefs = gpu ? {} : { 'webgl.disabled': true, 'dom.webgpu.enabled': false };
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: process.env.FIREFOX || '/usr/bin/firefox-esr',
    headless: true,
    env,
    extraPrefsFirefox: prefs,
  });
  return new Browser(browser);
}

class Browser {
  constructor(browser) { this.browser = browser; }

  async newContext({ viewport = { width: 1280, height: 720 }, deviceScaleFactor = 1, hasTouch, isMobile } = {}) {
    if (hasTouch || isMobile) throw new Error('touch contexts are Chromium-only in this suite');
    return new Context(await this.browser.createBrowserContext(), { ...viewport, deviceScaleFactor });
  }

  async close() { await this.browser.close(); }
}

/// Playwright's glob: `**` any characters, `*` any but `/`.
function globToRegExp(glob) {
  const escaped = glob.replace(/[.+?^${}()|[\]\\]/g, '\\$&');
  return new RegExp(`^${escaped.replace(/\*\*/g, '\u0000').replace(/\*/g, '[^/]*').replace(/\u0000/g, '.*')}$`);
}

class Context {
  constructor(context, viewport) {
    this.context = context;
    this.viewport = viewport;
    this.initScripts = [];
    this.routes = [];
  }

  async addInitScript(fn) { this.initScripts.push(fn); }

  /// A route's handler gets `fetch()` (the real response, fetched by Node) and `fulfill({ response, body })`.
  async route(glob, handler) { this.routes.push({ pattern: globToRegExp(glob), handler }); }

  async newPage() {
    const page = await this.context.newPage();
    await page.setViewport(this.viewport);
    for (const script of this.initScripts) await page.evaluateOnNewDocument(script);
    if (this.routes.length) {
      await page.setRequestInterception(true);
      page.on('request', (request) => {
        const route = this.routes.find((r) => r.pattern.test(request.url()));
        if (!route) { request.continue(); return; }
        route.handler({
          fetch: async () => fetch(request.url()),
          // Node's fetch has decoded the body: its length and encoding headers no longer apply.
          fulfill: async ({ response, body, status, headers }) => request.respond({
            status: status ?? response?.status ?? 200,
            headers: headers ?? Object.fromEntries([...(response?.headers ?? [])]
              .filter(([name]) => !['content-encoding', 'content-length'].includes(name))),
            body,
          }),
        }).catch((e) => { console.error(`route ${request.url()}: ${e}`); request.abort(); });
      });
    }
    return new Page(page);
  }

  async newCDPSession() { throw new Error('the DevTools protocol is Chromium-only'); }

  async close() { await this.context.close(); }
}

/// Playwright's key names with `+` for chords ("Control+Shift+z") become puppeteer's down/press/up.
async function pressChord(keyboard, chord) {
  const keys = chord.split('+');
  const key = keys.pop();
  for (const modifier of keys) await keyboard.down(modifier);
  await keyboard.press(key);
  for (const modifier of keys.reverse()) await keyboard.up(modifier);
}

/// `text=…` (Playwright) is `::-p-text(…)` in puppeteer.
const selector = (s) => (s.startsWith('text=') ? `::-p-text(${s.slice(5)})` : s);

class Frame {
  constructor(frame) { this.frame = frame; }
  url() { return this.frame.url(); }
  evaluate(fn, ...arg) { return this.frame.evaluate(fn, ...arg); }
}

class Page {
  constructor(page) {
    this.page = page;
    this.mouse = {
      move: (x, y, options = {}) => page.mouse.move(x, y, { steps: options.steps }),
      down: () => page.mouse.down(),
      up: () => page.mouse.up(),
      click: (x, y) => page.mouse.click(x, y),
    };
    this.keyboard = { press: (chord) => pressChord(page.keyboard, chord) };
  }

  on(event, handler) { this.page.on(event, handler); }
  goto(url) { return this.page.goto(url); }
  reload() { return this.page.reload(); }
  evaluate(fn, ...arg) { return this.page.evaluate(fn, ...arg); }
  waitForTimeout(ms) { return new Promise((r) => setTimeout(r, ms)); }
  click(s) { return this.page.click(selector(s)); }
  textContent(s) { return this.page.$eval(selector(s), (e) => e.textContent); }
  frames() { return this.page.frames().map((f) => new Frame(f)); }

  /// Playwright's (fn, arg, { timeout, polling }); puppeteer awaits a promise the predicate returns.
  waitForFunction(fn, arg, { timeout = 30000, polling = 'raf' } = {}) {
    return this.page.waitForFunction(fn, { timeout, polling }, arg);
  }

  async screenshot({ path: file } = {}) {
    return Buffer.from(await this.page.screenshot(file ? { path: file } : {}));
  }

  /// 'load', or 'download': puppeteer has no download event over BiDi, so the page's next
  /// `<a download>` click is caught (before the browser would save it) and its bytes read.
  async waitForEvent(event, { timeout = 30000 } = {}) {
    if (event === 'load') return new Promise((r) => this.page.once('load', r));
    if (event !== 'download') throw new Error(`no ${event} event in the Firefox adapter`);
    await this.page.evaluate(() => {
      window.__download = null;
      // The page's CSP keeps fetch() off blob: URLs, so the blobs are kept as they get their URLs.
      const blobs = new Map();
      const createObjectURL = URL.createObjectURL;
      URL.createObjectURL = (blob) => { const url = createObjectURL(blob); blobs.set(url, blob); return url; };
      const click = HTMLAnchorElement.prototype.click;
      HTMLAnchorElement.prototype.click = function () {
        if (!this.hasAttribute('download')) { click.call(this); return; }
        HTMLAnchorElement.prototype.click = click;
        URL.createObjectURL = createObjectURL;
        const name = this.download;
        const blob = blobs.get(this.href);
        if (!blob) { window.__download = { name, error: `${this.href} is not a blob this page made` }; return; }
        blob.arrayBuffer().then((bytes) => {
          window.__download = { name, bytes: Array.from(new Uint8Array(bytes)) };
        }, (e) => { window.__download = { name, error: String(e) }; });
      };
    });
    await this.page.waitForFunction(() => window.__download !== null, { timeout, polling: 100 });
    const { name, bytes, error } = await this.page.evaluate(() => window.__download);
    if (error) throw new Error(`download of ${name}: ${error}`);
    const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'rotlab-download-')), name);
    fs.writeFileSync(file, Buffer.from(bytes));
    return { suggestedFilename: () => name, path: async () => file };
  }
}
