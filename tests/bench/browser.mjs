// `cargo xtask bench`'s browser half: times the built pages in headless Chromium (the flags of the
// browser tests) and prints `key=value` lines for the xtask to tabulate. Figures only, no asserts.
//
//   ROTLAB_URL  rotlab's dist/ served on loopback     HELLO_URL  the bare eframe + wgpu page
//   HELLO_WEBGPU_URL  that page built with wgpu's WebGPU backend only (hello without `webgl`)
//   BENCH_LOADS cold loads per page (default 10)      BENCH_BACKEND  ?backend=… (default: auto)
//   BENCH_ONLY=series  only the 10⁶-row series load   BENCH_ONLY=loads  only the cold loads
//   BENCH_ONLY=drag  only the drags and the idle count (to compare two builds' frame times)
//   BENCH_NETWORK=RTT,MBIT  the cold loads over an emulated network (DevTools), e.g. 100,10
// rotlab is loaded cold as a browser with WebGPU loads it (its WebGPU-only build on automatic) and
// with `?backend=webgl2` (the WebGL2 build); the drag, idle and series figures are of the first.
import { launch } from '../e2e/harness.mjs';
import { coldPage, recordReady } from './cold.mjs';

const ROTLAB_URL = process.env.ROTLAB_URL || 'http://127.0.0.1:8080/';
const HELLO_URL = process.env.HELLO_URL;
const HELLO_WEBGPU_URL = process.env.HELLO_WEBGPU_URL;
const LOADS = Number(process.env.BENCH_LOADS || 10);
const BACKEND = process.env.BENCH_BACKEND || '';
const VIEWPORT = { width: 1280, height: 720 };
const DRAG_FRAMES = 300;
const TRACED_FRAMES = 150;
const IDLE_MS = 5000;

// The loader's performance marks on the way to the first frame (web/rotlab.js), in order.
const MARKS = [
  ['picked', 'rotlab-build-picked'],
  ['wasm', 'rotlab-wasm'],
  ['started', 'rotlab-started'],
  ['first_frame', 'rotlab-first-frame'],
];

/// Waits for `rotlab.ready`, failing (instead of hanging) on a page error or after 60 s.
async function ready(page, errors) {
  await page.evaluate(() => Promise.race([
    window.rotlab.ready,
    new Promise((_, reject) => setTimeout(() => reject(new Error('not ready after 60 s')), 60_000)),
  ])).catch((e) => { throw new Error(`${page.url()}: ${e.message}; page errors: ${errors.join(' | ')}`); });
}

function watch(page) {
  const errors = [];
  page.on('pageerror', (err) => errors.push(String(err)));
  return errors;
}

/// rotlab's page in a fresh context, once `rotlab.ready` has resolved. Close `context` when done.
async function openReady(browser) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = watch(page);
  await page.goto(url(ROTLAB_URL));
  await ready(page, errors);
  return { context, page };
}

function url(base, backend = BACKEND) {
  return backend ? `${base}?backend=${backend}` : base;
}

/// One cold load: a fresh context (empty cache, no service worker) with the cache disabled too.
/// Returns the ms from navigation to `rotlab.ready` and to each of the loader's marks, and the
/// wasm files the page fetched.
async function coldLoad(browser, base, backend) {
  const { context, page } = await coldPage(browser, VIEWPORT);
  try {
    const errors = watch(page);
    const wasm = new Set();
    context.on('request', (r) => { if (r.url().endsWith('.wasm')) wasm.add(new URL(r.url()).pathname.split('/').pop()); });
    await page.addInitScript(recordReady);
    await page.goto(url(base, backend));
    await ready(page, errors);
    const marks = await page.evaluate((names) => Object.fromEntries(names.map(([key, name]) => [key, performance.getEntriesByName(name)[0]?.startTime])), MARKS);
    return { ready: await page.evaluate(() => window.__benchReadyMs), marks, wasm: [...wasm] };
  } finally {
    await context.close();
  }
}

function quantile(sorted, q) {
  if (!sorted.length) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1));
  return sorted[i];
}

function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

async function loads(browser, base, key, backend = BACKEND) {
  const runs = [];
  for (let i = 0; i < LOADS; i++) runs.push(await coldLoad(browser, base, backend));
  const times = runs.map((r) => r.ready);
  console.error(`bench: ${key} loads (ms): ${times.map((t) => t.toFixed(0)).join(' ')}; wasm fetched: ${[...new Set(runs.flatMap((r) => r.wasm))].join(', ')}`);
  console.log(`${key}_ms=${median(times).toFixed(0)}`);
  console.log(`${key}_min_ms=${Math.min(...times).toFixed(0)}`);
  console.log(`${key}_max_ms=${Math.max(...times).toFixed(0)}`);
  console.log(`${key}_wasm=${[...new Set(runs.flatMap((r) => r.wasm))].join(',')}`);
  for (const [mark] of MARKS) {
    const at = runs.map((r) => r.marks[mark]).filter((t) => t !== undefined);
    if (at.length) console.log(`${key}_${mark}_ms=${median(at).toFixed(0)}`);
  }
}

/// Drags the body (orbit on the scene, right of the panel) until ≥ DRAG_FRAMES frames were drawn,
/// then reads the app's own per-frame CPU times; then counts frames drawn in IDLE_MS of idle.
async function dragAndIdle(browser) {
  const { context, page } = await openReady(browser);
  try {
    const backend = await page.evaluate(() => window.rotlab.state()?.backend ?? 'unknown');
    console.log(`backend=${backend}`);
    const frames = () => page.evaluate(() => window.rotlab.frames());
    const [x0, y0] = [800, 360];
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    const before = await frames();
    const dragStart = Date.now();
    // Software rendering on a busy 2-core machine can draw only a few frames a second.
    const deadline = Date.now() + 240_000;
    let step = 0;
    while ((await frames()) - before < DRAG_FRAMES && Date.now() < deadline) {
      for (let i = 0; i < 20; i++, step++) {
        // A slow circle: small moves, every one an input event that egui answers with a frame.
        const a = step * 0.05;
        await page.mouse.move(x0 + 120 * Math.sin(a), y0 + 60 * Math.sin(2 * a));
      }
    }
    const dragged = (await frames()) - before;
    const dragSeconds = (Date.now() - dragStart) / 1000;
    await page.mouse.up();
    const times = await page.evaluate(() => window.rotlab.frameTimesMs());
    const drag = times.slice(-Math.min(dragged, times.length)).sort((a, b) => a - b);
    console.log(`drag_frames=${drag.length}`);
    console.log(`frame_ms_p50=${quantile(drag, 0.5).toFixed(2)}`);
    console.log(`frame_ms_p95=${quantile(drag, 0.95).toFixed(2)}`);
    // How smooth the drag looks: frames drawn per second of dragging (on a software renderer
    // this is bound by the GPU process, not by the page's own frame time).
    console.log(`drag_fps=${(dragged / dragSeconds).toFixed(1)}`);
    // The same drag again for TRACED_FRAMES frames under a Chrome trace: the main thread's own
    // CPU time in each animation-frame task (the trace's thread time), beside its wall time. On a
    // software renderer the emulated GPU competes for the same two cores, so the wall time above
    // is the CPU time plus the time the page waited for a core.
    const cdp = await context.newCDPSession(page);
    const orbitMove = () => {
      const a = step * 0.05;
      step += 1;
      return [x0 + 120 * Math.sin(a), y0 + 60 * Math.sin(2 * a)];
    };
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    const orbitTrace = await traced(page, cdp, frames, orbitMove, deadline + 120_000);
    await page.mouse.up();
    printTrace('', orbitTrace);
    // The body turned continuously: the α slider of the Euler view dragged to and fro, so the
    // rotation (and with it every view, the scene's overlays and the fragment) changes every
    // frame. The slider's place at 1280×720 with the default state; the rotation is checked to
    // move.
    const [sx, sy] = [89, 295];
    const turnMove = () => [sx + 50 * Math.sin(0.05 * step++), sy];
    const startRotation = await page.evaluate(() => window.rotlab.state().quaternion.join());
    await page.mouse.move(sx, sy);
    await page.mouse.down();
    const turnBefore = await frames();
    const turnStart = Date.now();
    while ((await frames()) - turnBefore < DRAG_FRAMES && Date.now() < deadline + 360_000) {
      for (let i = 0; i < 20; i++) await page.mouse.move(...turnMove());
    }
    const turned = await page.evaluate(() => window.rotlab.state().quaternion.join());
    const turnFrames = (await frames()) - turnBefore;
    console.log(`turn_fps=${(turnFrames / ((Date.now() - turnStart) / 1000)).toFixed(1)}`);
    const turnTimes = (await page.evaluate(() => window.rotlab.frameTimesMs()))
      .slice(-turnFrames).sort((a, b) => a - b);
    console.log(`turn_frames=${turned === startRotation ? 0 : turnTimes.length}`);
    console.log(`turn_ms_p50=${quantile(turnTimes, 0.5).toFixed(2)}`);
    console.log(`turn_ms_p95=${quantile(turnTimes, 0.95).toFixed(2)}`);
    // Still holding the slider: the same turn under a trace.
    const turnTrace = await traced(page, cdp, frames, turnMove, deadline + 480_000);
    await page.mouse.up();
    printTrace('turn_', turnTrace);
    // Let the release settle, then count. After the last input egui finishes its short hover
    // animations; on a software rasteriser each frame takes ~0.3 s and egui clamps the frame
    // step, so that can take a second or more. Idle starts once no frame came for 1 s.
    await page.mouse.move(5, 5);
    const settleStart = Date.now();
    let settled = await frames();
    let quietSince = Date.now();
    while (Date.now() - quietSince < 1000 && Date.now() - settleStart < 15_000) {
      await page.waitForTimeout(100);
      const now = await frames();
      if (now !== settled) { settled = now; quietSince = Date.now(); }
    }
    console.log(`settle_ms=${Date.now() - settleStart}`);
    const idleStart = await frames();
    await page.waitForTimeout(IDLE_MS);
    console.log(`idle_frames=${(await frames()) - idleStart}`);
  } finally {
    await context.close();
  }
}

/// Moves the (pressed) mouse to `move()`'s points under a Chrome trace until TRACED_FRAMES
/// frames were drawn (or `until`); returns the animation-frame tasks' thread (CPU) and wall times
/// in ms.
async function traced(page, cdp, frames, move, until) {
  const tasks = [];
  const collect = (e) => {
    for (const event of e.value) if (event.name === 'FireAnimationFrame' && event.ph === 'X') tasks.push(event);
  };
  cdp.on('Tracing.dataCollected', collect);
  const complete = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
  await cdp.send('Tracing.start', { traceConfig: { includedCategories: ['devtools.timeline'] }, transferMode: 'ReportEvents' });
  const before = await frames();
  while ((await frames()) - before < TRACED_FRAMES && Date.now() < until) {
    for (let i = 0; i < 20; i++) await page.mouse.move(...move());
  }
  await cdp.send('Tracing.end');
  await complete;
  cdp.off('Tracing.dataCollected', collect);
  return {
    cpu: tasks.filter((t) => t.tdur !== undefined).map((t) => t.tdur / 1000).sort((a, b) => a - b),
    wall: tasks.map((t) => t.dur / 1000).sort((a, b) => a - b),
  };
}

/// Prints a trace's figures, keys prefixed with `prefix`.
function printTrace(prefix, { cpu, wall }) {
  console.log(`${prefix}traced_frames=${cpu.length}`);
  console.log(`${prefix}frame_cpu_ms_p50=${quantile(cpu, 0.5).toFixed(2)}`);
  console.log(`${prefix}frame_cpu_ms_p95=${quantile(cpu, 0.95).toFixed(2)}`);
  console.log(`${prefix}frame_wall_ms_p50=${quantile(wall, 0.5).toFixed(2)}`);
}

/// Loads a 10⁶-row recording (t,w,x,y,z: a turn about a tilted axis, 100 Hz) in a fresh page,
/// `how`: 'paste' with rotlab.loadSeries (one synchronous call), or 'drop' as a File dropped on
/// the canvas (read in slices, a part per frame); then waits until the series lab has drawn
/// twice: the time of each and the wasm memory before and after (it only grows, so the after is
/// the peak). Prints `series_…` (paste) or `series_drop_…` figures.
async function seriesLoad(browser, how) {
  const { context, page } = await openReady(browser);
  let crashed = false;
  page.on('crash', () => { crashed = true; });
  try {
    const r = await page.evaluate(async (how) => {
      const rows = 1_000_000;
      const lines = ['t,w,x,y,z'];
      for (let k = 0; k < rows; k++) {
        const h = 0.005 * k;
        const s = Math.sin(h);
        lines.push(`${k / 100},${Math.cos(h)},${0.6 * s},${0},${0.8 * s}`);
      }
      const text = lines.join('\n');
      const twoFrames = () => new Promise((done) => {
        const frames = window.rotlab.frames();
        const wait = () => (window.rotlab.frames() > frames + 1 ? done() : requestAnimationFrame(wait));
        requestAnimationFrame(wait);
      });
      const before = window.rotlab.wasmMemoryBytes();
      const t0 = performance.now();
      let error = null;
      if (how === 'paste') {
        error = window.rotlab.loadSeries(text);
      } else {
        const data = new DataTransfer();
        data.items.add(new File([text], 'bench.csv', { type: 'text/csv' }));
        const canvas = document.getElementById('rotlab_canvas');
        for (const type of ['dragenter', 'dragover', 'drop']) {
          canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
        }
        await new Promise((done) => {
          const wait = () => (window.rotlab.state().series?.rows === rows ? done() : setTimeout(wait, 20));
          wait();
        });
      }
      const t1 = performance.now();
      await twoFrames();
      const t2 = performance.now();
      return {
        error, bytes: text.length, load: t1 - t0, draw: t2 - t1, before,
        after: window.rotlab.wasmMemoryBytes(), rows: window.rotlab.state().series?.rows,
      };
    }, how).catch((e) => { throw new Error(`the series ${how} page ${crashed ? 'crashed' : 'failed'}: ${e.message}`); });
    if (r.error) throw new Error(`loadSeries: ${r.error}`);
    const p = how === 'paste' ? 'series_' : 'series_drop_';
    console.log(`${p}rows=${r.rows}`);
    console.log(`${p}mib=${(r.bytes / 1048576).toFixed(1)}`);
    console.log(`${p}load_ms=${r.load.toFixed(0)}`);
    console.log(`${p}first_frames_ms=${r.draw.toFixed(0)}`);
    console.log(`${p}wasm_mib_before=${(r.before / 1048576).toFixed(1)}`);
    console.log(`${p}wasm_mib_after=${(r.after / 1048576).toFixed(1)}`);
  } finally {
    await context.close();
  }
}

const browser = await launch();
try {
  if (process.env.BENCH_ONLY === 'series') {
    await seriesLoad(browser, 'paste');
    await seriesLoad(browser, 'drop');
  } else if (process.env.BENCH_ONLY === 'drag') {
    await dragAndIdle(browser);
  } else if (process.env.BENCH_ONLY === 'loads') {
    await loads(browser, ROTLAB_URL, 'ready');
    await loads(browser, ROTLAB_URL, 'webgl_ready', 'webgl2');
  } else {
    await loads(browser, ROTLAB_URL, 'ready');
    // The WebGL2 build, as a browser without WebGPU loads it.
    await loads(browser, ROTLAB_URL, 'webgl_ready', 'webgl2');
    if (HELLO_URL) await loads(browser, HELLO_URL, 'hello_ready');
    if (HELLO_WEBGPU_URL) await loads(browser, HELLO_WEBGPU_URL, 'hello_webgpu_ready');
    await dragAndIdle(browser);
    await seriesLoad(browser, 'paste');
    await seriesLoad(browser, 'drop');
  }
} finally {
  await browser.close();
}
