// The baseline page's loader. It gives `window.rotlab` the same `ready` (first frame on screen)
// and `frames()` as rotlab's loader, so `cargo xtask bench` times both pages with one script.
import init, { HelloHandle } from './pkg/hello.js';

let handle = null;
let resolveReady;
let rejectReady;
const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
ready.catch(() => {});

window.rotlab = Object.freeze({
  ready,
  frames() { return handle ? handle.frames() : 0; },
  frameTimesMs() { return []; },
  state() { return null; },
});

function waitForFirstFrame() {
  if (handle.frames() >= 1) {
    requestAnimationFrame(() => resolveReady());
  } else {
    requestAnimationFrame(waitForFirstFrame);
  }
}

async function main() {
  const backend = new URLSearchParams(window.location.search).get('backend') || 'auto';
  try {
    await init();
    handle = new HelloHandle();
    await handle.start(document.getElementById('hello_canvas'), backend);
  } catch (e) {
    rejectReady(e);
    return;
  }
  waitForFirstFrame();
}

main();
