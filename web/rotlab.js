// Loads the wasm app and exposes the JS API on `window.rotlab` (documented in the README):
//   rotlab.ready          Promise, resolves once the first frame has been drawn
//   rotlab.state()        plain object with every view of the current rotation
//   rotlab.set(fragment)  applies the URL-fragment grammar; null on success, else an error string
import init, { WebHandle } from './pkg/rotlab.js';

const status = document.getElementById('rotlab_status');
const canvas = document.getElementById('rotlab_canvas');
let handle = null;
let resolveReady;
let rejectReady;

const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
ready.catch(() => {}); // a failed start is shown on the page; don't also report it as unhandled

function fragment() {
  return window.location.hash.replace(/^#/, ''); // the core percent-decodes
}

// Plain text only: nothing from the URL or the app is ever inserted as HTML.
function showMessage(text, withReload) {
  status.textContent = text;
  status.className = 'error';
  if (withReload) {
    const link = document.createElement('a');
    link.href = window.location.href;
    link.textContent = 'Reload rotlab';
    link.addEventListener('click', (e) => { e.preventDefault(); window.location.reload(); });
    status.appendChild(document.createElement('br'));
    status.appendChild(link);
  }
}

function hasWebGpuOrWebGl2() {
  if (navigator.gpu) return true;
  try {
    return !!document.createElement('canvas').getContext('webgl2');
  } catch {
    return false;
  }
}

window.rotlab = Object.freeze({
  ready,
  state() {
    const json = handle && handle.state_json();
    return json ? JSON.parse(json) : null;
  },
  set(text) {
    if (!handle) return 'rotlab is not running yet (wait for rotlab.ready)';
    if (typeof text !== 'string') return 'rotlab.set expects a string such as "euler=xyz,30,0,0"';
    return handle.set(text) ?? null;
  },
});

function waitForFirstFrame() {
  if (handle.frames() >= 1) {
    // One more animation frame so the first frame is on screen, not just submitted.
    requestAnimationFrame(() => { status.className = 'hidden'; resolveReady(); });
  } else {
    requestAnimationFrame(waitForFirstFrame);
  }
}

function watchForPanic() {
  const message = handle.panic_message();
  if (message) {
    showMessage(`rotlab stopped because of an internal error: ${message}`, true);
  } else {
    setTimeout(watchForPanic, 1000);
  }
}

async function main() {
  if (!hasWebGpuOrWebGl2()) {
    showMessage('rotlab needs WebGPU or WebGL2, and this browser offers neither. ' +
      'Try a current Chrome, Edge, Firefox or Safari, or enable hardware acceleration.', false);
    rejectReady(new Error('no WebGPU or WebGL2'));
    return;
  }
  const backend = new URLSearchParams(window.location.search).get('backend') || 'auto';
  try {
    await init();
    handle = new WebHandle();
    await handle.start(canvas, backend, fragment());
  } catch (e) {
    showMessage(`rotlab could not start its graphics: ${e}`, true);
    rejectReady(e);
    return;
  }
  window.addEventListener('hashchange', () => handle.hash_changed(fragment()));
  waitForFirstFrame();
  watchForPanic();
}

main();
