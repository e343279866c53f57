// bendrt studio's page: the edit stacks' controls are made from the operators' registry rows
// (GET /api/state), every change is sent whole (PUT /api/edits) and the preview follows the
// server-sent events. No framework; nothing is fetched but the studio's own API.
'use strict';

const token = new URLSearchParams(location.search).get('token') || '';
const $ = (id) => document.getElementById(id);
const url = (path, params = {}) => {
  const q = new URLSearchParams({ ...params, token });
  return `${path}?${q}`;
};
const studio = { state: null, stacks: {}, latencies: [], changeAt: 0, changeGeneration: 0, lastGeneration: 0 };
window.studio = studio;  // read by the browser tests

async function api(method, path, params = {}, body = undefined, type = 'application/json') {
  const init = { method, headers: { 'X-Bendrt-Token': token } };
  if (body !== undefined) {
    init.body = type === 'application/json' ? JSON.stringify(body) : body;
    init.headers['Content-Type'] = type;
  }
  const res = await fetch(url(path, params), init);
  const text = await res.text();
  let data;
  try { data = JSON.parse(text); } catch { data = { error: text }; }
  if (!res.ok) throw Object.assign(new Error(data.error || res.statusText), { status: res.status, data });
  return data;
}

function status(text, bad = false) {
  const s = $('status');
  s.textContent = text;
  s.classList.toggle('error', bad);
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children) e.append(c);
  return e;
}

// ---- the edit stacks ------------------------------------------------------------------------

function specsOf(op) {
  const row = studio.state.operators.find((o) => o.name === op);
  return (row ? row.params : []).concat(studio.state.common_params);
}

function valueOf(edit, name) {
  const p = edit.params.find((q) => q.name === name);
  return p ? p.values : null;
}

function setValue(edit, spec, values) {
  edit.params = edit.params.filter((q) => q.name !== spec.name);
  if (values !== null && values.length) edit.params.push({ type: spec.type, name: spec.name, values });
}

function choicesFor(spec, texture) {
  if (spec.name === 'group') return texture.groups.map((g) => g.name);
  if (spec.name === 'mask') return studio.state.masks;
  return spec.choices;
}

function paramControl(texture, edit, index, spec) {
  const current = valueOf(edit, spec.name);
  const changed = (values) => { setValue(edit, spec, values); sendStack(texture.name); };
  const id = `p-${texture.name}-${index}-${spec.name}`;
  const control = el('div', { class: 'control' });
  const choices = choicesFor(spec, texture);
  if (spec.type === 'string' && (choices.length || spec.name === 'mask')) {
    const sel = el('select', { id, onchange: () => changed(sel.value ? [sel.value] : null) }, el('option', { value: '' }, '—'));
    for (const c of choices) sel.append(el('option', { value: c, selected: current && current[0] === c }, c));
    control.append(sel);
  } else if (spec.type === 'string') {
    const inp = el('input', { id, value: current ? current[0] : '', placeholder: spec.value || '' });
    inp.addEventListener('change', () => changed(inp.value ? [inp.value] : null));
    control.append(inp);
  } else if (spec.count === 1 && spec.min < spec.max) {
    const v = current ? current[0] : '';
    const step = spec.type === 'integer' ? 1 : (spec.max - spec.min) / 200;
    const range = el('input', { id, type: 'range', min: spec.min, max: spec.max, step, value: v === '' ? spec.value || spec.min : v });
    const num = el('input', { type: 'number', step: 'any', value: v, placeholder: spec.value || '' });
    range.addEventListener('input', () => { num.value = range.value; changed([Number(range.value)]); });
    num.addEventListener('change', () => {
      if (num.value === '') changed(null);
      else { range.value = num.value; changed([Number(num.value)]); }
    });
    control.append(range, num);
  } else {
    // pairs and lists: numbers separated by spaces
    const inp = el('input', { id, value: current ? current.join(' ') : '', placeholder: spec.count === 2 ? 'lo hi' : 'values' });
    inp.addEventListener('change', () => {
      const t = inp.value.trim();
      changed(t ? t.split(/[\s,]+/).map(Number) : null);
    });
    control.append(inp);
  }
  return el('div', { class: 'param', 'data-param': spec.name, title: spec.meaning },
    el('label', { for: id }, `${spec.type} ${spec.name}`), control);
}

function renderTextures() {
  const box = $('textures');
  box.replaceChildren();
  for (const t of studio.state.textures) {
    const stack = studio.stacks[t.name];
    const card = el('div', { class: 'texture', 'data-texture': t.name });
    const ab = el('button', { class: 'small', 'data-role': 'ab',
      onclick: async () => {
        t.unedited = !t.unedited;
        ab.textContent = t.unedited ? 'B: show edited' : 'A: show unedited';
        const r = await api('PUT', '/api/unedited', { texture: t.name }, { unedited: t.unedited });
        markChange(r.generation);
      } }, t.unedited ? 'B: show edited' : 'A: show unedited');
    card.append(el('div', { class: 'row' }, el('b', {}, t.name),
      el('span', { class: 'meta' }, `${t.kind} ${t.size[0]}×${t.size[1]}, groups ${t.groups.map((g) => g.name).join(' ')}`), ab));
    stack.forEach((edit, i) => {
      const e = el('div', { class: 'edit' + (edit.enabled ? '' : ' disabled'), 'data-edit': i });
      const move = (d) => () => {
        const j = i + d;
        if (j < 0 || j >= stack.length) return;
        [stack[i], stack[j]] = [stack[j], stack[i]];
        renderTextures();
        sendStack(t.name);
      };
      const enabled = el('input', { type: 'checkbox', checked: edit.enabled, title: 'enabled',
        onchange: () => { edit.enabled = enabled.checked; renderTextures(); sendStack(t.name); } });
      e.append(el('div', { class: 'title' }, enabled, el('b', {}, `${i + 1}. ${edit.op}`),
        el('button', { class: 'small', title: 'up', onclick: move(-1) }, '↑'),
        el('button', { class: 'small', title: 'down', onclick: move(1) }, '↓'),
        el('button', { class: 'small', title: 'delete', 'data-role': 'delete',
          onclick: () => { stack.splice(i, 1); renderTextures(); sendStack(t.name); } }, '✕')));
      for (const spec of specsOf(edit.op)) e.append(paramControl(t, edit, i, spec));
      const row = studio.state.operators.find((o) => o.name === edit.op);
      if (edit.explain) e.append(el('details', { 'data-role': 'explain' }, el('summary', {}, 'how it resolves'), el('pre', {}, edit.explain)));
      if (row) e.append(el('details', {}, el('summary', {}, `${edit.op}: documentation`), el('pre', {}, row.doc)));
      card.append(e);
    });
    const ops = el('select', { 'data-role': 'new-op' });
    for (const o of studio.state.operators) ops.append(el('option', { value: o.name }, o.name));
    card.append(el('div', { class: 'row' }, ops, el('button', { 'data-role': 'add',
      onclick: () => {
        const specs = specsOf(ops.value).filter((s) => s.value !== '');
        stack.push({ op: ops.value, enabled: true,
          params: specs.map((s) => ({ type: s.type, name: s.name,
            values: s.type === 'string' ? [s.value] : s.value.split(' ').map(Number) })) });
        renderTextures();
        sendStack(t.name);
      } }, 'Add edit')));
    card.append(el('div', { class: 'error', 'data-role': 'error' }));
    box.append(card);
  }
}

// One request in flight per texture; changes made meanwhile go in the next (only the latest).
const sending = {};
async function sendStack(texture) {
  studio.changeAt = performance.now();
  if (sending[texture]) { sending[texture].again = true; return; }
  sending[texture] = { again: false };
  try {
    do {
      sending[texture].again = false;
      const card = document.querySelector(`[data-texture="${CSS.escape(texture)}"]`);
      const box = card && card.querySelector('[data-role=error]');
      card && card.querySelectorAll('.param.bad').forEach((p) => p.classList.remove('bad'));
      try {
        const sent = studio.stacks[texture];
        const r = await api('PUT', '/api/edits', { texture }, { edits: sent.map(({ explain, ...e }) => e) });
        if (box) box.textContent = '';
        markChange(r.generation);
        // The answer's explanations, where the stack is still the one sent (no later change).
        if (!sending[texture].again && r.edits.length === sent.length) {
          r.edits.forEach((e, k) => { sent[k].explain = e.explain; });
          const shown = document.querySelectorAll(`[data-texture="${CSS.escape(texture)}"] [data-edit]`);
          shown.forEach((node, k) => {
            const pre = node.querySelector('[data-role=explain] pre');
            if (pre && r.edits[k]) pre.textContent = r.edits[k].explain;
          });
        }
      } catch (err) {
        if (box) box.textContent = err.message;
        const d = err.data || {};
        if (card && d.edit >= 0 && d.parameter) {
          const p = card.querySelector(`[data-edit="${d.edit}"] [data-param="${CSS.escape(d.parameter)}"]`);
          if (p) p.classList.add('bad');
        }
        status('edit refused', true);
      }
    } while (sending[texture].again);
  } finally {
    delete sending[texture];
  }
}

function markChange(generation) {
  studio.changeGeneration = Math.max(studio.changeGeneration, generation);
  status('rendering…');
}

// ---- the preview ------------------------------------------------------------------------------

let loadingFrame = false, pendingFrame = null;
function showFrame(f) {
  if (loadingFrame) { pendingFrame = f; return; }
  loadingFrame = true;
  const img = new Image();
  img.onload = img.onerror = () => {
    const p = $('preview');
    p.src = img.src;
    p.dataset.frameId = f.id;
    p.dataset.generation = f.generation;
    p.dataset.spp = f.spp;
    $('spp').textContent = `${f.spp}/${f.target} spp · ${f.seconds.toFixed(2)} s`;
    if (studio.changeGeneration && f.generation >= studio.changeGeneration && studio.lastGeneration < studio.changeGeneration) {
      studio.latencies.push(performance.now() - studio.changeAt);
    }
    studio.lastGeneration = f.generation;
    if (f.spp >= f.target) status('converged');
    loadingFrame = false;
    if (pendingFrame) { const n = pendingFrame; pendingFrame = null; showFrame(n); }
  };
  img.src = url('/api/frame.png', { id: f.id });
}

// ---- jobs -------------------------------------------------------------------------------------

// Each job's latest event is kept: a job can end (a cached mask does at once) before the answer
// that names it has reached the page and its handler is registered.
const jobHandlers = {}, jobEvents = {};
function onJob(j) {
  jobEvents[j.id] = j;
  const h = jobHandlers[j.id];
  if (h) h(j);
}

function watchJob(id, box, done) {
  const handler = (j) => {
    box.textContent = j.state === 'failed' ? `failed: ${j.error}` : `${j.state}: ${j.stage}`;
    box.classList.toggle('error', j.state === 'failed');
    if (j.state !== 'running') {
      delete jobHandlers[id];
      if (j.state === 'done') done(j.result);
    }
  };
  jobHandlers[id] = handler;
  if (jobEvents[id]) handler(jobEvents[id]);
}

$('full-render').addEventListener('click', async () => {
  try {
    const { job } = await api('POST', '/api/render');
    watchJob(job, $('full-status'), (r) => {
      $('full').hidden = false;
      $('full-image').src = url('/api/file', { path: r.png, v: job });
      $('full-status').textContent = `${r.width}×${r.height}, ${r.spp} spp, ${r.seconds.toFixed(2)} s → ${r.exr}`;
    });
  } catch (err) { $('full-status').textContent = err.message; }
});

$('save').addEventListener('click', async () => {
  try {
    const r = await api('POST', '/api/save', {}, { path: $('save-name').value });
    $('save-status').textContent = 'wrote ' + r.files.join(', ');
    $('save-status').className = '';
  } catch (err) {
    $('save-status').textContent = err.message;
    $('save-status').className = 'error';
  }
});

// ---- strokes ----------------------------------------------------------------------------------

const strokeCanvas = $('stroke-canvas'), textureCanvas = $('texture-canvas');
let painting = false, last = null;
function brushColour() {
  const b = document.querySelector('input[name=brush]:checked').value;
  return b === 'fg' ? 'rgb(255,0,0)' : b === 'bg' ? 'rgb(0,0,255)' : null;
}
function canvasPoint(e) {
  const r = strokeCanvas.getBoundingClientRect();
  return [(e.clientX - r.left) * strokeCanvas.width / r.width, (e.clientY - r.top) * strokeCanvas.height / r.height];
}
function paintTo(p) {
  const g = strokeCanvas.getContext('2d');
  const colour = brushColour();
  g.globalCompositeOperation = colour ? 'source-over' : 'destination-out';
  g.strokeStyle = colour || 'rgba(0,0,0,1)';
  g.lineWidth = Number($('brush-size').value) || 4;
  g.lineCap = 'round';
  g.beginPath();
  g.moveTo(...(last || p));
  g.lineTo(...p);
  g.stroke();
  last = p;
}
strokeCanvas.addEventListener('pointerdown', (e) => { painting = true; last = null; paintTo(canvasPoint(e)); strokeCanvas.setPointerCapture(e.pointerId); });
strokeCanvas.addEventListener('pointermove', (e) => { if (painting) paintTo(canvasPoint(e)); });
strokeCanvas.addEventListener('pointerup', () => { painting = false; last = null; });
$('clear-strokes').addEventListener('click', () => strokeCanvas.getContext('2d').clearRect(0, 0, strokeCanvas.width, strokeCanvas.height));
$('show-mask').addEventListener('change', () => { $('mask-overlay').hidden = !$('show-mask').checked || !$('mask-overlay').dataset.mask; });

// The mask (grey alpha from /api/mask.png) as a yellow tint over the texture: alpha 0.6 at α = 1.
async function drawMask(name, version) {
  const img = new Image();
  await new Promise((ok, fail) => { img.onload = ok; img.onerror = fail; img.src = url('/api/mask.png', { name, v: version }); });
  const o = $('mask-overlay');
  o.width = img.naturalWidth;
  o.height = img.naturalHeight;
  const g = o.getContext('2d');
  g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, o.width, o.height);
  for (let i = 0; i < d.data.length; i += 4) {
    const a = d.data[i];
    d.data[i] = 255; d.data[i + 1] = 210; d.data[i + 2] = 0; d.data[i + 3] = Math.round(a * 0.6);
  }
  g.putImageData(d, 0, 0);
  o.dataset.mask = name;
  o.hidden = !$('show-mask').checked;
}

function loadStrokeTexture() {
  const name = $('stroke-texture').value;
  const t = studio.state.textures.find((x) => x.name === name);
  if (!t) return;
  for (const c of [textureCanvas, strokeCanvas]) { c.width = t.size[0]; c.height = t.size[1]; }
  const img = new Image();
  img.onload = () => textureCanvas.getContext('2d').drawImage(img, 0, 0);
  img.src = url('/api/texture.png', { texture: name });
  $('mask-overlay').hidden = true;
  delete $('mask-overlay').dataset.mask;
}
$('stroke-texture').addEventListener('change', loadStrokeTexture);

$('compute-mask').addEventListener('click', async () => {
  const box = $('mask-status');
  try {
    // Paint is fully opaque or absent: antialiased edges below half alpha are no paint.
    const blob = await new Promise((ok) => strokeCanvas.toBlob(ok, 'image/png'));
    const name = $('mask-name').value;
    const params = { texture: $('stroke-texture').value, method: $('mask-method').value, name };
    if ($('mask-fallback').checked) params.fallback = 'svm';
    const { job } = await api('POST', '/api/mask', params, blob, 'image/png');
    box.textContent = 'started';
    box.classList.remove('error');
    watchJob(job, box, async (r) => {
      await drawMask(name, job);
      box.textContent = `mask "${name}" ${r.width}×${r.height} in ${r.seconds.toFixed(2)} s${r.cached ? ' (cached)' : ''}` +
        (r.warnings.length ? '\n' + r.warnings.join('\n') : '');
      await refreshState();
    });
  } catch (err) { box.textContent = err.message; box.classList.add('error'); }
});

// ---- judge ------------------------------------------------------------------------------------

let flipbook = null;
$('run-judge').addEventListener('click', async () => {
  const box = $('judge-status');
  try {
    const { job } = await api('POST', '/api/judge', {}, { texture: $('judge-texture').value });
    watchJob(job, box, (r) => {
      $('judge-result').hidden = false;
      for (const k of ['a', 'b', 'c', 'ssim']) $('judge-' + k).src = url('/api/file', { path: r[k] });
      const row = (name, m) => el('tr', {}, el('th', {}, name), el('td', {}, String(m.pixels)), el('td', {}, m.ssim.toFixed(4)),
        el('td', {}, m.psnr === null ? '∞' : m.psnr.toFixed(2) + ' dB'));
      $('judge-metrics').replaceChildren(el('tr', {}, el('th', {}, r.edit), el('th', {}, 'pixels'), el('th', {}, 'SSIM'), el('th', {}, 'PSNR')),
        row('all', r.all), row('frontal', r.frontal), row('grazing', r.grazing));
      let i = 0;
      clearInterval(flipbook);
      const frames = r.frames.map((f) => url('/api/file', { path: f }));
      flipbook = setInterval(() => { $('turntable').src = frames[i++ % frames.length]; }, 250);
      box.textContent = `SSIM ${r.all.ssim.toFixed(4)} over ${r.all.pixels} pixels; image-space edit: ${r.image_edit}`;
    });
  } catch (err) { box.textContent = err.message; box.classList.add('error'); }
});

// ---- start ------------------------------------------------------------------------------------

async function refreshState() {
  studio.state = await api('GET', '/api/state');
  for (const t of studio.state.textures) if (!(t.name in studio.stacks)) studio.stacks[t.name] = t.edits;
  renderTextures();
}

async function start() {
  if (!token) { status('open the URL bendrt studio printed (it holds the token)', true); return; }
  try {
    await refreshState();
  } catch (err) { status(err.message, true); return; }
  $('scene-name').textContent = `${studio.state.scene} · ${studio.state.resolution.join('×')} · preview ${studio.state.preview.join('×')}`;
  for (const sel of [$('stroke-texture'), $('judge-texture')])
    for (const t of studio.state.textures) sel.append(el('option', { value: t.name }, t.name));
  for (const m of studio.state.mask_methods) $('mask-method').append(el('option', { value: m }, m));
  loadStrokeTexture();
  const events = new EventSource(url('/api/events'));
  events.addEventListener('frame', (e) => showFrame(JSON.parse(e.data)));
  events.addEventListener('job', (e) => onJob(JSON.parse(e.data)));
  events.addEventListener('error', (e) => { if (e.data) status(JSON.parse(e.data).message, true); });
  events.onopen = () => status('connected');
  studio.ready = true;
}
start();
