// What the bench scripts share: a cold page (a fresh context, the HTTP cache disabled, optionally
// an emulated network) and the init script that notes when `rotlab.ready` resolves.

/// `BENCH_NETWORK=RTT,MBIT` (e.g. 100,10) as [latency ms, Mbit/s], or null for loopback.
export const NETWORK = process.env.BENCH_NETWORK ? process.env.BENCH_NETWORK.split(',').map(Number) : null;

/// A page in a fresh context (empty cache, no service worker) with the cache disabled too, over
/// NETWORK when it is set. Close `context` when done.
export async function coldPage(browser, viewport = { width: 1280, height: 720 }) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  if (NETWORK) {
    const [latency, mbit] = NETWORK;
    const bytes = (mbit * 1e6) / 8;
    await cdp.send('Network.emulateNetworkConditions', { offline: false, latency, downloadThroughput: bytes, uploadThroughput: bytes });
  }
  return { context, page };
}

/// An init script (`page.addInitScript(recordReady)`): notes `performance.now()` (ms since
/// navigation start) in `window.__benchReadyMs` the moment `rotlab.ready` resolves, whenever the
/// loader assigns `window.rotlab`.
export function recordReady() {
  let api;
  Object.defineProperty(window, 'rotlab', {
    configurable: true,
    get() { return api; },
    set(value) {
      api = value;
      value.ready.then(() => { window.__benchReadyMs = performance.now(); }, () => {});
    },
  });
}
