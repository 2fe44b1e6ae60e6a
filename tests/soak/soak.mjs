// Long run: the spline lab's animation plays for ROTLAB_SOAK_MINUTES (default 10) in headless
// Chromium; wasm memory and the JS heap are sampled every 30 s. Prints a table and one line
// `soak: minutes=N frames=N wasm_mb_start=N wasm_mb_end=N js_heap_mb_start=N js_heap_mb_end=N
// console_errors=N fps=N`, then the first console errors. Run with `cargo xtask soak [--minutes N]`.
// It prints figures and asserts nothing about speed; it fails only on console errors.
import { launch, open } from '../e2e/harness.mjs';

const minutes = Number(process.env.ROTLAB_SOAK_MINUTES || 10);
const browser = await launch();
const { page, errors } = await open(browser, { fragment: 'lab=spline' });
await page.mouse.click(650, 400); // the scene, left of the lab panel
await page.waitForTimeout(1000); // let the repaints of the click itself pass
const framesIn = async (ms) => {
  const f0 = await page.evaluate(() => window.rotlab.frames());
  await page.waitForTimeout(ms);
  return (await page.evaluate(() => window.rotlab.frames())) - f0;
};
// Space plays the open lab (a software GPU under load may draw only a few frames a second).
if ((await framesIn(3000)) === 0) await page.keyboard.press('Space');
let playing = false;
for (let i = 0; i < 10 && !playing; i++) playing = (await framesIn(2000)) > 0;
if (!playing) {
  console.error('soak: the spline animation does not play');
  process.exit(1);
}
const sample = () => page.evaluate(() => ({
  frames: window.rotlab.frames(),
  wasm: window.rotlab.wasmMemoryBytes() / 1048576,
  heap: (performance.memory ? performance.memory.usedJSHeapSize : 0) / 1048576,
}));
const rows = [];
const started = Date.now();
rows.push({ s: 0, ...(await sample()) });
while (Date.now() - started < minutes * 60000) {
  await page.waitForTimeout(Math.min(30000, minutes * 60000 - (Date.now() - started)));
  rows.push({ s: Math.round((Date.now() - started) / 1000), ...(await sample()) });
}
console.log('   time s     frames    wasm MiB   JS heap MiB');
for (const r of rows) {
  console.log(`${String(r.s).padStart(9)} ${String(r.frames).padStart(10)} ${r.wasm.toFixed(2).padStart(11)} ${r.heap.toFixed(2).padStart(13)}`);
}
const [first, last] = [rows[0], rows[rows.length - 1]];
console.log(`soak: minutes=${minutes} frames=${last.frames - first.frames} wasm_mb_start=${first.wasm.toFixed(2)} `
  + `wasm_mb_end=${last.wasm.toFixed(2)} js_heap_mb_start=${first.heap.toFixed(2)} js_heap_mb_end=${last.heap.toFixed(2)} `
  + `console_errors=${errors.length} fps=${((last.frames - first.frames) / Math.max(1, last.s)).toFixed(1)}`);
for (const e of errors.slice(0, 5)) console.log(`soak: console error: ${e}`);
await browser.close();
if (errors.length) process.exit(1);
