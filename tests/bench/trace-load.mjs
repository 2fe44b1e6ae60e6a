// A Chrome trace of one cold load of URL (docs/perf.md, "What stands between the WebGPU build and
// the goals"): the page's main thread, V8's compile threads and the GPU process, from navigation
// to `rotlab.ready`, written to OUT for Perfetto or chrome://tracing. Prints the ready time, the
// loader's marks and eframe's CPU time of the first frame (`rotlab.frameTimesMs()[0]`).
//
//   node tests/bench/trace-load.mjs URL OUT.json
import fs from 'node:fs';
import { launch } from '../e2e/harness.mjs';
import { coldPage, recordReady } from './cold.mjs';

const [url, out] = process.argv.slice(2);
const CATEGORIES = [
  'devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink.user_timing', 'v8', 'v8.wasm',
  'disabled-by-default-v8.compile', 'gpu', 'toplevel', 'loading',
];
const MARKS = ['rotlab-build-picked', 'rotlab-wasm', 'rotlab-started', 'rotlab-first-frame'];

const browser = await launch();
try {
  const { context, page } = await coldPage(browser);
  await page.addInitScript(recordReady);
  await browser.startTracing(page, { categories: CATEGORIES });
  await page.goto(url);
  await page.waitForFunction(() => window.__benchReadyMs !== undefined, null, { timeout: 60000 });
  const marks = await page.evaluate((names) => [window.__benchReadyMs,
    ...names.map((m) => performance.getEntriesByName(m)[0]?.startTime),
    window.rotlab.frameTimesMs()[0]], MARKS);
  fs.writeFileSync(out, await browser.stopTracing());
  console.log(`ready ${marks[0].toFixed(0)} ms; ${MARKS.map((m, i) => `${m.replace('rotlab-', '')} ${marks[i + 1]?.toFixed(0)}`).join(', ')}; first frame CPU (eframe) ${marks[5]?.toFixed(1)} ms`);
  await context.close();
} finally {
  await browser.close();
}
