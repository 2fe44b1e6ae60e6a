// Loads the wasm app and exposes the JS API on `window.rotlab` (documented in the README):
//   rotlab.ready              Promise, resolves once the first frame has been drawn
//   rotlab.state()            plain object with every view of the current rotation
//   rotlab.set(fragment)      applies the URL-fragment grammar; null on success, else an error string
//   rotlab.on("change", f)    calls f(state) after every change of the state; returns an unsubscribe function
//   rotlab.handles()          [{ id, x, y }]: a point (CSS pixels) on every grabbable handle shown now
//   rotlab.identify(n, e)     every reading of the pasted numbers n reproducing what was expected e, best first
//   rotlab.project([x,y,z])   [x, y] CSS pixels of a world point in the main scene (null if behind the camera)
//   rotlab.loadSeries(t, o)   reads a recorded orientation series into the series lab; null, else an error string
// The live region #rotlab_live says `rotlab.state().describe` to screen readers (throttled, below).
// A parent page (rotlab in an iframe) uses the same API through postMessage; see README "Embedding".
//
// Two builds of one app (README "Two builds"): a lean one with wgpu's WebGPU backend only, and one
// that can also draw with WebGL2. The page asks for a WebGPU adapter (for at most
// ADAPTER_TIMEOUT_MS) and imports one build; `?backend=webgl2` or `?backend=webgpu` picks one.
const BUILDS = {
  webgpu: { glue: './pkg/rotlab.js', wasm: './pkg/rotlab_bg.wasm' },
  webgl2: { glue: './pkg/webgl/rotlab_webgl.js', wasm: './pkg/webgl/rotlab_webgl_bg.wasm' },
};
const ADAPTER_TIMEOUT_MS = 1500;
// rotlab.loadSeries hands its text to the wasm in parts of at least this many characters (cut
// after a line end): small enough that the wasm memory never holds a long text whole, large
// enough that a 10⁶-row text is a few calls. The app reads parts cut anywhere alike.
const SERIES_PART_CHARS = 4 * 1024 * 1024;

const status = document.getElementById('rotlab_status');
let canvas = document.getElementById('rotlab_canvas');
let handle = null;
let wasm = null;
let running = null; // the build that started: 'webgpu' or 'webgl2'
let resolveReady;
let rejectReady;

const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
ready.catch(() => {}); // a failed start is shown on the page; don't also report it as unhandled

// The fragment of `url` (default: the address bar), without '#'; the core percent-decodes.
function fragment(url = window.location.href) {
  const hash = url.indexOf('#');
  return hash < 0 ? '' : url.slice(hash + 1);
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

// Whether the browser hands out a WebGPU adapter within ADAPTER_TIMEOUT_MS.
async function webGpuAdapter() {
  if (!navigator.gpu) return false;
  const timeout = new Promise((resolve) => { setTimeout(() => resolve(null), ADAPTER_TIMEOUT_MS); });
  try {
    return !!(await Promise.race([navigator.gpu.requestAdapter(), timeout]));
  } catch {
    return false;
  }
}

// Imports `build`'s glue, fetches and instantiates its wasm, and starts the app on the canvas.
async function startBuild(build) {
  // The wasm's download starts beside the glue's, not after it; the glue compiles it while it
  // streams in (`WebAssembly.instantiateStreaming`, as the server says `application/wasm`).
  const response = fetch(new URL(BUILDS[build].wasm, import.meta.url));
  response.catch(() => {}); // a failed fetch is reported by the glue below
  const glue = await import(BUILDS[build].glue);
  wasm = await glue.default({ module_or_path: response });
  performance.mark('rotlab-wasm');
  handle = new glue.WebHandle();
  await handle.start(canvas, build, fragment());
  running = build;
  performance.mark('rotlab-started');
}

// A canvas that has had one kind of context cannot get another: the fallback needs a fresh one.
function freshCanvas() {
  const fresh = canvas.cloneNode(false);
  canvas.replaceWith(fresh);
  canvas = fresh;
}

// The service worker caches the build this page runs (and only that one): it may not have
// controlled the page yet when the build was fetched.
function keepBuildOffline(build) {
  if (!('serviceWorker' in navigator) || window.location.protocol === 'file:') return;
  navigator.serviceWorker.ready
    .then((registration) => registration.active?.postMessage({ rotlab: 1, method: 'cache-build', build }))
    .catch(() => {});
}

async function hasWebGpuOrWebGl2() {
  if (await webGpuAdapter()) return true;
  try {
    return !!document.createElement('canvas').getContext('webgl2');
  } catch {
    return false;
  }
}

const listeners = new Set();
const subscribers = new Map(); // window -> origin, for postMessage "change" events

// Called by the app (web.rs) whenever the state's fragment changed. The app is busy drawing its
// frame at that moment, so the state is read (once, for a burst of changes) right after it.
let changePending = false;
window.__rotlab_changed = () => {
  scheduleAnnouncement();
  if (changePending || (listeners.size === 0 && subscribers.size === 0)) return;
  changePending = true;
  setTimeout(notifyChange, 0);
};

// Screen readers: the page's polite live region (#rotlab_live, outside the canvas) says the
// rotation in the app's own words (`describe` of rotlab.state()) once a change has settled:
// LIVE_SETTLE_MS after the last change, and at least LIVE_MIN_GAP_MS after the previous
// announcement, so a drag is told once when it stops, not on every frame.
const live = document.getElementById('rotlab_live');
const LIVE_SETTLE_MS = 600;
const LIVE_MIN_GAP_MS = 2000;
let liveTimer = null;
let liveSaidAt = -Infinity;

function scheduleAnnouncement() {
  if (!live) return;
  clearTimeout(liveTimer);
  const wait = Math.max(LIVE_SETTLE_MS, liveSaidAt + LIVE_MIN_GAP_MS - performance.now());
  liveTimer = setTimeout(announce, wait);
}

function announce() {
  liveTimer = null;
  const words = window.rotlab.state()?.describe;
  if (!words || words === live.textContent) return;
  live.textContent = words;
  liveSaidAt = performance.now();
}

function notifyChange() {
  changePending = false;
  const state = window.rotlab.state();
  if (!state) return;
  for (const f of listeners) {
    try { f(state); } catch (e) { console.warn('rotlab change listener failed:', e); }
  }
  for (const [target, origin] of subscribers) {
    target.postMessage({ rotlab: 1, event: 'change', state }, origin);
  }
}

window.rotlab = Object.freeze({
  ready,
  on(event, callback) {
    if (event !== 'change' || typeof callback !== 'function') {
      throw new TypeError('rotlab.on expects ("change", function)');
    }
    listeners.add(callback);
    return () => listeners.delete(callback);
  },
  state() {
    const json = handle && handle.state_json();
    return json ? JSON.parse(json) : null;
  },
  frames() {
    return handle ? handle.frames() : 0;
  },
  wasmMemoryBytes() {
    return wasm ? wasm.memory.buffer.byteLength : 0;
  },
  frameTimesMs() {
    return handle ? Array.from(handle.frame_times_ms()) : [];
  },
  handles() {
    const json = handle && handle.handles_json();
    return json ? JSON.parse(json) : [];
  },
  project(point) {
    if (!handle || !Array.isArray(point) || point.length !== 3) return null;
    const xy = handle.project(Number(point[0]), Number(point[1]), Number(point[2]));
    return xy ? Array.from(xy) : null;
  },
  identify(numbers, expected) {
    if (!handle) return 'rotlab is not running yet (wait for rotlab.ready)';
    if (typeof numbers !== 'string' || typeof expected !== 'string') {
      return 'rotlab.identify expects two strings, e.g. ("0 0 0.7071 0.7071", "0, 0, 90")';
    }
    const json = handle.identify_json(numbers, expected);
    const result = JSON.parse(json);
    return Array.isArray(result) ? result : result.error;
  },
  loadSeries(text, options) {
    if (!handle) return 'rotlab is not running yet (wait for rotlab.ready)';
    if (typeof text !== 'string') return 'rotlab.loadSeries expects the text of a recording (CSV, TSV, columns or JSON lines)';
    if (options !== undefined && options !== null && (typeof options !== 'object' || Array.isArray(options))) {
      return "rotlab.loadSeries expects options as an object, e.g. { quaternion: 'xyzw' }";
    }
    // Handed over in parts cut after a line end, so that the wasm memory never holds a long
    // text whole (a 10⁶-row recording is ~66 MB of text beside its 40 MB series).
    if (!handle.load_series_begin(options == null ? '' : JSON.stringify(options), text.length)) {
      return 'rotlab is not running yet (wait for rotlab.ready)';
    }
    for (let at = 0; at < text.length;) {
      const cut = text.indexOf('\n', at + SERIES_PART_CHARS);
      const end = cut < 0 ? text.length : cut + 1;
      handle.load_series_part(text.slice(at, end));
      at = end;
    }
    return handle.load_series_end() ?? null;
  },
  set(text) {
    if (!handle) return 'rotlab is not running yet (wait for rotlab.ready)';
    if (typeof text !== 'string') return 'rotlab.set expects a string such as "euler=xyz,30,0,0"';
    return handle.set(text) ?? null;
  },
});

// postMessage API for embedding pages. Only messages of exactly this shape are acted on:
//   { rotlab: 1, id?: string|number, method: "set", args: [fragment] }  -> reply { rotlab: 1, id, result }
//   { rotlab: 1, id?, method: "state" }                                  -> reply { rotlab: 1, id, result: state }
//   { rotlab: 1, id?, method: "subscribe" | "unsubscribe" }              -> "change" events { rotlab: 1, event: "change", state }
// Anything else is ignored silently (other libraries share the channel).
const METHODS = new Set(['set', 'state', 'subscribe', 'unsubscribe']);

function validMessage(data) {
  if (data === null || typeof data !== 'object' || Array.isArray(data)) return false;
  if (data.rotlab !== 1 || !METHODS.has(data.method)) return false;
  if ('id' in data && typeof data.id !== 'string' && typeof data.id !== 'number') return false;
  if (data.method === 'set') {
    return Array.isArray(data.args) && data.args.length === 1 && typeof data.args[0] === 'string';
  }
  return !('args' in data) || (Array.isArray(data.args) && data.args.length === 0);
}

window.addEventListener('message', async (event) => {
  const data = event.data;
  if (!validMessage(data) || !event.source) return;
  await ready;
  const reply = (result) => event.source.postMessage({ rotlab: 1, id: data.id ?? null, result }, event.origin);
  switch (data.method) {
    case 'set': reply(window.rotlab.set(data.args[0])); break;
    case 'state': reply(window.rotlab.state()); break;
    case 'subscribe': subscribers.set(event.source, event.origin); reply(null); break;
    case 'unsubscribe': subscribers.delete(event.source); reply(null); break;
    default: break;
  }
});

function waitForFirstFrame() {
  if (handle.frames() >= 1) {
    performance.mark('rotlab-first-frame');
    // One more animation frame so the first frame is on screen, not just submitted.
    requestAnimationFrame(() => { status.className = 'hidden'; resolveReady(); scheduleAnnouncement(); });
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
  const backend = new URLSearchParams(window.location.search).get('backend') || 'auto';
  const forced = backend === 'webgpu' || backend === 'webgl2';
  const build = forced ? backend : (await webGpuAdapter()) ? 'webgpu' : 'webgl2';
  performance.mark('rotlab-build-picked');
  try {
    try {
      await startBuild(build);
    } catch (e) {
      // An adapter but no device or surface: on automatic, the WebGL2 build gets its chance.
      if (forced || build === 'webgl2') throw e;
      console.warn('rotlab: WebGPU did not start, falling back to WebGL2:', e);
      handle = null;
      freshCanvas();
      await startBuild('webgl2');
    }
  } catch (e) {
    // Only now ask why: probing WebGL2 up front would cost every visitor a context it never uses.
    if (!(await hasWebGpuOrWebGl2())) {
      showMessage('rotlab needs WebGPU or WebGL2, and this browser offers neither. ' +
        'Try a current Chrome, Edge, Firefox or Safari, or enable hardware acceleration.', false);
      rejectReady(new Error('no WebGPU or WebGL2'));
    } else {
      showMessage(`rotlab could not start its graphics: ${e}`, true);
      rejectReady(e);
    }
    return;
  }
  // The event's own newURL, not location.hash: hashchange is queued, and a frame that runs
  // before it may already have written the previous state back into the address bar.
  window.addEventListener('hashchange', (event) => handle.hash_changed(fragment(event.newURL)));
  waitForFirstFrame();
  watchForPanic();
  ready.then(() => keepBuildOffline(running));
}

// Offline: once visited, the service worker serves the page without a network.
if ('serviceWorker' in navigator && window.location.protocol !== 'file:') {
  navigator.serviceWorker.register('sw.js').catch((e) => console.warn('no offline support:', e));
}

main();
