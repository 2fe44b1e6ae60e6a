// Cold loads of one or more served copies of dist/, interleaved, to compare ways of loading the
// wasm (docs/perf.md, "The first frame"): for each URL, the median and min–max ms from navigation
// to `rotlab.ready` and the loader's marks on the way.
//
//   node tests/bench/first-frame.mjs URL…      (each URL with its ?backend=…)
//   BENCH_LOADS cold loads per URL (default 10)   BENCH_NETWORK=RTT,MBIT an emulated network
import { launch } from '../e2e/harness.mjs';
import { coldPage, recordReady } from './cold.mjs';

const LOADS = Number(process.env.BENCH_LOADS || 10);
const MARKS = ['rotlab-build-picked', 'rotlab-wasm', 'rotlab-started', 'rotlab-first-frame'];

async function coldLoad(browser, url) {
  const { context, page } = await coldPage(browser);
  try {
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.addInitScript(recordReady);
    await page.goto(url);
    await page.waitForFunction(() => window.__benchReadyMs !== undefined, null, { timeout: 60000 });
    if (errors.length) throw new Error(`${url}: ${errors.join('; ')}`);
    return page.evaluate((marks) => [window.__benchReadyMs, ...marks.map((m) => performance.getEntriesByName(m)[0]?.startTime)], MARKS);
  } finally {
    await context.close();
  }
}

const median = (v) => { const s = [...v].sort((a, b) => a - b); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const urls = process.argv.slice(2);
const runs = urls.map(() => []);
const browser = await launch();
try {
  for (let i = 0; i < LOADS; i++) {
    for (const [k, url] of urls.entries()) runs[k].push(await coldLoad(browser, url));
  }
} finally {
  await browser.close();
}
for (const [k, url] of urls.entries()) {
  const col = (j) => runs[k].map((r) => r[j]).filter((t) => t !== undefined);
  const ready = col(0);
  const marks = MARKS.map((m, j) => `${m.replace('rotlab-', '')} ${col(j + 1).length ? median(col(j + 1)).toFixed(0) : '?'}`);
  console.log(`${url}: ready ${median(ready).toFixed(0)} (${Math.min(...ready).toFixed(0)}–${Math.max(...ready).toFixed(0)}) ms; ${marks.join(', ')}`);
}
