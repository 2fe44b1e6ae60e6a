// A slide that drives an embedded rotlab through its postMessage API (see README "Embedding").
const frame = document.getElementById('rotlab');
const readout = document.getElementById('readout');
const origin = window.location.origin;
let nextId = 1;
const pending = new Map();

function call(method, args) {
  const id = nextId++;
  return new Promise((resolve) => {
    pending.set(id, resolve);
    frame.contentWindow.postMessage(args ? { rotlab: 1, id, method, args } : { rotlab: 1, id, method }, origin);
  });
}

function show(state) {
  const [a, b, c] = state.euler.degrees.map((d) => d.toFixed(1));
  const lock = state.gimbal_lock.locked ? ' — gimbal lock!' : '';
  readout.textContent = `${state.euler.seq} (${a}°, ${b}°, ${c}°)${lock}`;
}

window.addEventListener('message', (event) => {
  const data = event.data;
  if (event.origin !== origin || !data || data.rotlab !== 1) return;
  if (data.event === 'change') show(data.state);
  else if (pending.has(data.id)) { pending.get(data.id)(data.result); pending.delete(data.id); }
});

frame.addEventListener('load', async () => {
  await call('subscribe');
  show(await call('state'));
});

for (const button of document.querySelectorAll('button[data-fragment]')) {
  button.addEventListener('click', async () => {
    const error = await call('set', [button.dataset.fragment]);
    if (error) readout.textContent = `error: ${error}`;
  });
}
