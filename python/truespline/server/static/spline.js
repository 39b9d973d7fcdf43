// truespline spline editor. Click the drawing to add a knot, click the curve
// to insert one between its neighbours, drag knots (and a G1 knot's tangent
// handle), Delete or double-click removes the selected knot; undo/redo;
// wheel zooms, Shift+drag (or the middle button) pans. Every change is
// solved by POST /api/spline; one request in flight at a time, and while it
// runs only the latest state is kept.
"use strict";

const NS = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);
// A knot: {x, y, type: "smooth" (G2) | "g1" (given tangent theta) | "corner"}.
const state = { knots: [], closed: false, energy: "tension", sigma: 1, totalLength: 8 };
const history = { undo: [], redo: [] };
const HISTORY_LIMIT = 200;
const HANDLE = 0.5; // length of a G1 knot's tangent handle, world units
let inflight = false;
let pending = false;
let drag = null; // {kind: "knot" | "tangent" | "pan", index, from}
let selected = -1;
let view = { x: -3, y: -2, w: 6, h: 4 };
window.lastSpline = null;

// ---- history -------------------------------------------------------------

function snapshot() {
  return JSON.stringify({ knots: state.knots, closed: state.closed });
}

function restore(text) {
  const s = JSON.parse(text);
  state.knots = s.knots;
  state.closed = s.closed;
  $("closed").checked = s.closed;
  selected = Math.min(selected, state.knots.length - 1);
}

// Record the state before a change (call, then change).
function remember() {
  history.undo.push(snapshot());
  if (history.undo.length > HISTORY_LIMIT) history.undo.shift();
  history.redo = [];
  updateButtons();
}

function undo() {
  if (!history.undo.length) return;
  history.redo.push(snapshot());
  restore(history.undo.pop());
  updateButtons();
  solve();
}

function redo() {
  if (!history.redo.length) return;
  history.undo.push(snapshot());
  restore(history.redo.pop());
  updateButtons();
  solve();
}

function updateButtons() {
  $("undo").disabled = !history.undo.length;
  $("redo").disabled = !history.redo.length;
  $("knot-type").disabled = selected < 0;
  if (selected >= 0) $("knot-type").value = state.knots[selected].type;
}

// ---- view: zoom and pan ---------------------------------------------------

function setView(v) {
  view = v;
  // The y axis points up: world y maps to -y in the SVG.
  $("canvas").setAttribute("viewBox", `${v.x} ${v.y} ${v.w} ${v.h}`);
  $("background").setAttribute("x", v.x);
  $("background").setAttribute("y", v.y);
  $("background").setAttribute("width", v.w);
  $("background").setAttribute("height", v.h);
}

function world(evt) {
  const pt = $("canvas").createSVGPoint();
  pt.x = evt.clientX;
  pt.y = evt.clientY;
  const p = pt.matrixTransform($("world").getScreenCTM().inverse());
  return [p.x, p.y];
}

function screenToView(evt) {
  const pt = $("canvas").createSVGPoint();
  pt.x = evt.clientX;
  pt.y = evt.clientY;
  const p = pt.matrixTransform($("canvas").getScreenCTM().inverse());
  return [p.x, p.y];
}

// The bounding box [xmin, ymin, xmax, ymax] (world) of the drawn curve and the knots.
function extent() {
  const xs = state.knots.map((k) => k.x);
  const ys = state.knots.map((k) => k.y);
  for (const seg of (window.lastSpline && window.lastSpline.segments) || []) {
    xs.push(...seg.samples.x);
    ys.push(...seg.samples.y);
  }
  if (!xs.length) return null;
  return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
}

function fit() {
  const b = extent();
  if (!b) return setView({ x: -3, y: -2, w: 6, h: 4 });
  const pad = 0.1 * Math.max(b[2] - b[0], b[3] - b[1], 1e-3);
  setView({ x: b[0] - pad, y: -b[3] - pad, w: b[2] - b[0] + 2 * pad, h: b[3] - b[1] + 2 * pad });
}

$("canvas").addEventListener(
  "wheel",
  (e) => {
    e.preventDefault();
    const [px, py] = screenToView(e);
    const f = Math.exp(0.0015 * e.deltaY);
    setView({ x: px - (px - view.x) * f, y: py - (py - view.y) * f, w: view.w * f, h: view.h * f });
    drawKnots();
  },
  { passive: false }
);

// ---- the request ----------------------------------------------------------

function problem() {
  const body = {
    points: state.knots.map((k) => ({ x: k.x, y: k.y })),
    closed: state.closed,
    energy: state.energy,
  };
  if (state.knots.some((k) => k.type === "g1")) body.tangents = state.knots.map((k) => (k.type === "g1" ? k.theta : null));
  const corners = state.knots.map((k, i) => (k.type === "corner" ? i : -1)).filter((i) => i >= 0);
  if (corners.length) body.corners = corners;
  if (state.energy === "tension") body.sigma = state.sigma;
  if (state.energy === "length") body.total_length = state.totalLength;
  return body;
}

// The previous answer, for the server to follow its minimum when one knot moved.
function follow() {
  const res = window.lastSpline;
  if (!res || res.status !== "ok" || !res.segments.length) return {};
  const segments = res.segments.map(({ samples, ...seg }) => seg);
  return { follow: { problem: res.problem, segments, sigma: res.sigma } };
}

function post(path, extra) {
  return fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ ...problem(), ...extra }),
  });
}

// ---- drawing --------------------------------------------------------------

function el(tag, attrs, parent) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  parent.appendChild(e);
  return e;
}

function drawKnots() {
  const g = $("knots");
  g.replaceChildren();
  const r = 0.012 * Math.max(view.w, view.h);
  state.knots.forEach((k, i) => {
    if (k.type === "g1") {
      const hx = k.x + HANDLE * Math.cos(k.theta);
      const hy = k.y + HANDLE * Math.sin(k.theta);
      el("line", { x1: k.x, y1: k.y, x2: hx, y2: hy, class: "tangent" }, g);
      const h = el("circle", { cx: hx, cy: hy, r: 0.7 * r, class: "handle tangent-handle", "data-index": i }, g);
      h.addEventListener("pointerdown", (e) => {
        if (e.button !== 0 || e.shiftKey) return;
        remember();
        drag = { kind: "tangent", index: i };
        e.stopPropagation();
        h.setPointerCapture(e.pointerId);
      });
    }
    const attrs = { cx: k.x, cy: k.y, r, class: `handle knot ${k.type}${i === selected ? " selected" : ""}`, "data-index": i };
    const c = k.type === "corner"
      ? el("rect", { x: k.x - r, y: k.y - r, width: 2 * r, height: 2 * r, class: attrs.class, "data-index": i }, g)
      : el("circle", attrs, g);
    c.addEventListener("pointerdown", (e) => {
      if (e.button !== 0 || e.shiftKey) return;
      selected = i;
      updateButtons();
      remember();
      drag = { kind: "knot", index: i, moved: false };
      e.stopPropagation();
      c.setPointerCapture(e.pointerId);
      // Mark it without redrawing: the element must live on for a double-click.
      for (const other of $("knots").querySelectorAll(".knot")) other.classList.toggle("selected", other === c);
    });
    c.addEventListener("dblclick", (e) => {
      e.stopPropagation();
      selected = i;
      removeSelected();
    });
  });
}

function clearCurve() {
  $("curves").replaceChildren();
  $("comb").replaceChildren();
}

function showMessage(text, error) {
  $("message").textContent = text;
  $("message").classList.toggle("error", Boolean(error));
}

function draw(res) {
  window.lastSpline = res;
  clearCurve();
  const curves = $("curves");
  const comb = $("comb");
  let kmax = 0;
  for (const seg of res.segments) for (const k of seg.samples.kappa) kmax = Math.max(kmax, Math.abs(k));
  const scale = kmax > 0 ? (0.1 * Math.max(view.w, view.h)) / kmax : 0;
  res.segments.forEach((seg, i) => {
    const s = seg.samples;
    const d = "M " + s.x.map((x, j) => `${x} ${s.y[j]}`).join(" L ");
    const p = el("path", { d, class: "solution minimizer", fill: "none", stroke: "#0072B2", "data-segment": i }, curves);
    // A click on the curve inserts a knot between this segment's knots.
    p.addEventListener("pointerdown", (e) => {
      if (e.button !== 0 || e.shiftKey) return;
      e.stopPropagation();
      const [x, y] = world(e);
      remember();
      state.knots.splice(i + 1, 0, { x, y, type: "smooth" });
      selected = i + 1;
      updateButtons();
      solve();
    });
    if ($("show-comb").checked) {
      const tips = s.x.map((x, j) => [x - Math.sin(s.theta[j]) * s.kappa[j] * scale, s.y[j] + Math.cos(s.theta[j]) * s.kappa[j] * scale]);
      for (let j = 0; j < tips.length; j += 2) el("line", { x1: s.x[j], y1: s.y[j], x2: tips[j][0], y2: tips[j][1], class: "comb" }, comb);
      el("path", { d: "M " + tips.map((t) => `${t[0]} ${t[1]}`).join(" L "), class: "combline" }, comb);
    }
  });
  const switched = res.switched ? " (the minimum followed ceased to exist: switched to another)" : "";
  showMessage(`${res.status}: ${res.message}${switched}`, res.status !== "ok");
  const rows = [
    ["length", res.length],
    ["∫κ²", res.bending_energy],
    ["∫(κ²+σ)", res.total_energy],
    ["σ", res.sigma],
    ["stable", res.stable],
    ["max |κ jump|", Math.max(0, ...res.knots.map((k) => Math.abs(k.kappa_jump)))],
  ];
  $("summary").tBodies[0].replaceChildren(
    ...rows.map(([k, v]) => {
      const tr = document.createElement("tr");
      tr.innerHTML = `<th>${k}</th><td>${typeof v === "number" ? v.toPrecision(8) : String(v)}</td>`;
      return tr;
    })
  );
}

function bump() {
  document.body.dataset.rev = String(Number(document.body.dataset.rev) + 1);
}

async function solve() {
  drawKnots();
  updateButtons();
  if (state.knots.length < (state.closed ? 3 : 2)) {
    clearCurve();
    window.lastSpline = null;
    bump();
    return;
  }
  if (inflight) {
    pending = true;
    return;
  }
  inflight = true;
  try {
    const r = await post("/api/spline", { samples: 40, ...follow() });
    const res = await r.json();
    if (r.ok) draw(res);
    else {
      // The previous curve would belong to other knots: cleared.
      window.lastSpline = null;
      clearCurve();
      showMessage(`error: ${res.error}`, true);
    }
  } catch (e) {
    window.lastSpline = null;
    clearCurve();
    showMessage(`error: ${e}`, true);
  } finally {
    inflight = false;
    bump();
    if (pending) {
      pending = false;
      solve();
    }
  }
}

// ---- editing --------------------------------------------------------------

function removeSelected() {
  if (selected < 0 || selected >= state.knots.length) return;
  remember();
  state.knots.splice(selected, 1);
  selected = Math.min(selected, state.knots.length - 1);
  solve();
}

function setType(type) {
  if (selected < 0) return;
  const k = state.knots[selected];
  if (k.type === type) return;
  remember();
  k.type = type;
  if (type === "g1") {
    // Start from the spline's own tangent there, so the curve does not jump.
    const res = window.lastSpline;
    k.theta = res && res.knots[selected] ? res.knots[selected].theta : 0;
  } else delete k.theta;
  solve();
}

$("background").addEventListener("pointerdown", (e) => {
  if (e.button === 1 || e.shiftKey) {
    drag = { kind: "pan", from: [e.clientX, e.clientY], view: { ...view } };
    $("background").setPointerCapture(e.pointerId);
    e.preventDefault();
  }
});
$("background").addEventListener("click", (e) => {
  if (e.shiftKey || e.button !== 0) return;
  const [x, y] = world(e);
  remember();
  state.knots.push({ x, y, type: "smooth" });
  selected = state.knots.length - 1;
  solve();
});
$("canvas").addEventListener("pointermove", (e) => {
  if (!drag) return;
  if (drag.kind === "pan") {
    const m = $("canvas").getScreenCTM();
    const dx = (e.clientX - drag.from[0]) / m.a;
    const dy = (e.clientY - drag.from[1]) / m.d;
    setView({ ...drag.view, x: drag.view.x - dx, y: drag.view.y - dy });
    drawKnots();
    return;
  }
  const [x, y] = world(e);
  const k = state.knots[drag.index];
  if (drag.kind === "tangent") k.theta = Math.atan2(y - k.y, x - k.x);
  else {
    k.x = x;
    k.y = y;
  }
  drag.moved = true;
  solve();
});
$("canvas").addEventListener("pointerup", () => {
  // A press on a knot that did not move it changes nothing: drop its history entry.
  if (drag && drag.kind === "knot" && !drag.moved) history.undo.pop();
  drag = null;
  updateButtons();
});
document.addEventListener("keydown", (e) => {
  if (e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
  const mod = e.ctrlKey || e.metaKey;
  if (mod && e.key.toLowerCase() === "z" && !e.shiftKey) undo();
  else if (mod && (e.key.toLowerCase() === "y" || (e.key.toLowerCase() === "z" && e.shiftKey))) redo();
  else if (e.key === "Delete" || e.key === "Backspace") removeSelected();
  else return;
  e.preventDefault();
});
$("undo").addEventListener("click", undo);
$("redo").addEventListener("click", redo);
$("fit").addEventListener("click", () => {
  fit();
  drawKnots();
  if (window.lastSpline) draw(window.lastSpline);
});
$("knot-type").addEventListener("change", (e) => setType(e.target.value));
$("closed").addEventListener("change", (e) => {
  remember();
  state.closed = e.target.checked;
  solve();
});
$("energy").addEventListener("change", (e) => {
  state.energy = e.target.value;
  solve();
});
$("sigma").addEventListener("change", (e) => {
  state.sigma = Number(e.target.value);
  solve();
});
$("total-length").addEventListener("change", (e) => {
  state.totalLength = Number(e.target.value);
  solve();
});
$("show-comb").addEventListener("change", () => window.lastSpline && draw(window.lastSpline));
$("clear").addEventListener("click", () => {
  remember();
  state.knots = [];
  selected = -1;
  showMessage("click in the drawing to add knots", false);
  solve();
});

// ---- import ---------------------------------------------------------------

// The nodes of SVG path data (absolute and relative M L H V C S Q T A Z):
// the end point of every command; whether it closes. Written here: the page
// is served offline, without libraries.
function pathNodes(d) {
  const tokens = d.match(/[a-zA-Z]|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/g) || [];
  const arity = { M: 2, L: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, T: 2, A: 7, Z: 0 };
  const nodes = [];
  let closed = false;
  let cmd = null;
  let x = 0;
  let y = 0;
  let i = 0;
  while (i < tokens.length) {
    if (/[a-zA-Z]/.test(tokens[i])) {
      cmd = tokens[i++];
      if (cmd.toUpperCase() === "Z") {
        closed = true;
        continue;
      }
    }
    if (cmd === null || !(cmd.toUpperCase() in arity)) throw new Error(`path data: unknown command ${tokens[i]}`);
    const n = arity[cmd.toUpperCase()];
    const a = tokens.slice(i, i + n).map(Number);
    if (a.length < n || a.some((v) => !Number.isFinite(v))) throw new Error("path data: a command lacks numbers");
    i += n;
    const rel = cmd === cmd.toLowerCase();
    const U = cmd.toUpperCase();
    if (U === "H") x = rel ? x + a[0] : a[0];
    else if (U === "V") y = rel ? y + a[0] : a[0];
    else {
      x = rel ? x + a[n - 2] : a[n - 2];
      y = rel ? y + a[n - 1] : a[n - 1];
    }
    nodes.push([x, y]);
    if (U === "M") cmd = rel ? "l" : "L";
  }
  if (closed && nodes.length > 1) {
    const [a, b] = [nodes[0], nodes[nodes.length - 1]];
    if (Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-12 * (1 + Math.hypot(...a))) nodes.pop();
  }
  return { nodes, closed };
}

// Knots from a file's text: CSV (x,y per line), SVG (its first path; y
// flipped: SVG's axis points down) or JSON (a spline problem: {"points": [...]}).
function importKnots(name, text) {
  const lower = name.toLowerCase();
  if (lower.endsWith(".json")) {
    const p = JSON.parse(text);
    const pts = (p.problem || p).points;
    if (!Array.isArray(pts)) throw new Error("JSON: expected a spline problem with a points list");
    const corners = new Set((p.problem || p).corners || []);
    const tangents = (p.problem || p).tangents || [];
    return {
      closed: Boolean((p.problem || p).closed),
      knots: pts.map((q, i) =>
        tangents[i] != null ? { x: q.x, y: q.y, type: "g1", theta: tangents[i] } : { x: q.x, y: q.y, type: corners.has(i) ? "corner" : "smooth" }
      ),
    };
  }
  if (lower.endsWith(".svg")) {
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    const path = doc.querySelector("path[d]");
    if (!path) throw new Error("SVG: no path with path data");
    const { nodes, closed } = pathNodes(path.getAttribute("d"));
    return { closed, knots: nodes.map(([x, y]) => ({ x, y: -y, type: "smooth" })) };
  }
  const knots = [];
  text.split(/\r?\n/).forEach((line, n) => {
    const t = line.trim();
    if (!t || t.startsWith("#")) return;
    const v = t.split(/[,;\s]+/).map(Number);
    if (v.length < 2 || !Number.isFinite(v[0]) || !Number.isFinite(v[1])) {
      if (knots.length === 0 && n === 0) return; // a header line
      throw new Error(`CSV line ${n + 1}: expected x,y, got ${JSON.stringify(t)}`);
    }
    knots.push({ x: v[0], y: v[1], type: "smooth" });
  });
  return { closed: false, knots };
}

$("import").addEventListener("change", async (e) => {
  const file = e.target.files[0];
  if (!file) return;
  try {
    const found = importKnots(file.name, await file.text());
    if (!found.knots.length) throw new Error(`${file.name}: no knots`);
    remember();
    state.knots = found.knots;
    state.closed = found.closed;
    $("closed").checked = found.closed;
    selected = -1;
    window.lastSpline = null;
    await solve();
    fit();
    drawKnots();
    if (window.lastSpline) draw(window.lastSpline);
  } catch (err) {
    showMessage(`error: ${err.message}`, true);
    bump();
  }
  e.target.value = "";
});

// ---- export ---------------------------------------------------------------

function download(name, type, text) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
}

$("export-svg").addEventListener("click", async () => {
  const r = await post("/api/spline", { bezier_tol: 1e-6, samples: 200 });
  const res = await r.json();
  if (!r.ok || !res.path) return showMessage(`error: ${res.error || res.message}`, true);
  // The curve's own box (its dense samples and knots), so nothing is clipped.
  const xs = res.knots.map((k) => k.x);
  const ys = res.knots.map((k) => k.y);
  for (const seg of res.segments) {
    xs.push(...seg.samples.x);
    ys.push(...seg.samples.y);
  }
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const pad = 0.05 * Math.max(x1 - x0, y1 - y0);
  const sw = 0.004 * Math.max(x1 - x0, y1 - y0);
  const box = `${x0 - pad} ${-y1 - pad} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`;
  const svg = `<svg xmlns="${NS}" viewBox="${box}"><g transform="scale(1,-1)"><path d="${res.path}" fill="none" stroke="black" stroke-width="${sw}"/></g></svg>\n`;
  download("spline.svg", "image/svg+xml", svg);
});
$("export-json").addEventListener("click", async () => {
  const r = await post("/api/spline", {});
  const res = await r.json();
  if (!r.ok) return showMessage(`error: ${res.error}`, true);
  download("spline.json", "application/json", JSON.stringify(res, null, 1) + "\n");
});
$("export-dxf").addEventListener("click", async () => {
  const r = await post("/api/spline.dxf", {});
  if (!r.ok) return showMessage(`error: ${(await r.json()).error}`, true);
  download("spline.dxf", "application/dxf", await r.text());
});

setView(view);
updateButtons();
