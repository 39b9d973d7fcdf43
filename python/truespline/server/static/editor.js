// truespline editor: drag the ends and tangent handles, every solution from
// POST /api/solve drawn live. One request in flight at a time; while it runs,
// only the latest state is kept (a fast drag never queues work).
"use strict";

const NS = "http://www.w3.org/2000/svg";
const COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"];
const HANDLE = 0.6; // tangent handle distance from its end point (world units)
const $ = (id) => document.getElementById(id);

const state = { x0: -1, y0: 0, t0: 60, x1: 1, y1: 0, t1: -60, model: "tension", sigma: 2, length: 3, periods: 1, compare: false };
// Model names and limits come from the server (GET /api/health), which takes them from the core.
let MODELS = [];
let LIMITS = { max_periods: 1 };
const FAMILY_COLORS = ["#888888", "#AA7744", "#7744AA"];
let result = null;
let selected = 0;
let inflight = false;
let pending = false;

function readHash() {
  const q = new URLSearchParams(location.hash.slice(1));
  for (const k of ["x0", "y0", "t0", "x1", "y1", "t1", "sigma", "length", "periods"]) {
    const v = Number(q.get(k));
    if (q.has(k) && Number.isFinite(v)) state[k] = v;
  }
  if (MODELS.includes(q.get("model"))) state.model = q.get("model");
  state.compare = q.get("compare") === "true";
}

function writeHash() {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(state)) q.set(k, typeof v === "number" ? +v.toPrecision(10) : v);
  history.replaceState(null, "", "#" + q.toString());
}

const rad = (d) => (d * Math.PI) / 180;

function problem() {
  const p = {
    start: { x: state.x0, y: state.y0, theta: rad(state.t0) },
    end: { x: state.x1, y: state.y1, theta: rad(state.t1) },
    model: state.model,
    periods: state.periods,
    samples: 200,
    compare: state.compare,
  };
  if (state.model === "tension") p.sigma = state.sigma;
  if (state.model === "length") p.length = state.length;
  return p;
}

function syncFields() {
  for (const k of ["x0", "y0", "t0", "x1", "y1", "t1", "sigma", "length", "periods"]) {
    const el = $(k);
    if (document.activeElement !== el) el.value = +Number(state[k]).toPrecision(8);
  }
  $("sigma-slider").value = Math.min(state.sigma, 100);
  $("length-slider").value = Math.min(state.length, 12);
  for (const el of document.querySelectorAll(".length-only")) el.style.display = state.model === "length" ? "" : "none";
  $("model").value = state.model;
  $("compare").checked = state.compare;
  for (const el of document.querySelectorAll(".tension-only")) el.style.display = state.model === "tension" ? "" : "none";
}

function setAttrs(el, attrs) {
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  return el;
}

function drawHandles() {
  const ends = [[state.x0, state.y0, state.t0], [state.x1, state.y1, state.t1]];
  ends.forEach(([x, y, t], i) => {
    const hx = x + HANDLE * Math.cos(rad(t));
    const hy = y + HANDLE * Math.sin(rad(t));
    setAttrs($("end" + i), { cx: x, cy: y });
    setAttrs($("dir" + i), { cx: hx, cy: hy });
    setAttrs($("tan" + i), { x1: x, y1: y, x2: hx, y2: hy });
  });
}

function drawGrid() {
  const g = $("grid");
  for (let x = -3; x <= 3; x += 0.5) g.appendChild(setAttrs(document.createElementNS(NS, "line"), { x1: x, y1: -2, x2: x, y2: 2, class: x === 0 ? "gridline axis" : "gridline" }));
  for (let y = -2; y <= 2; y += 0.5) g.appendChild(setAttrs(document.createElementNS(NS, "line"), { x1: -3, y1: y, x2: 3, y2: y, class: y === 0 ? "gridline axis" : "gridline" }));
}

function fmt(v) {
  return typeof v === "number" ? (Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(3) : v.toFixed(4)) : "—";
}

// The drawn curve: the polyline through the samples (uniform in arc length).
function polyline(s) {
  const { x, y } = s.samples;
  return "M " + x.map((v, i) => `${v} ${y[i]}`).join(" L ");
}

function render() {
  const curves = $("curves");
  curves.replaceChildren();
  const body = $("solutions").querySelector("tbody");
  body.replaceChildren();
  const msg = $("message");
  if (!result) return;
  msg.textContent = result.message;
  msg.className = result.status === "ok" ? "" : "error";
  const sols = result.solutions;
  if (selected >= sols.length) selected = 0;
  sols.forEach((s, i) => {
    const path = setAttrs(document.createElementNS(NS, "path"), { d: polyline(s), stroke: COLORS[i % COLORS.length], "data-index": i });
    path.classList.add("solution");
    if (s.minimizer) path.classList.add("minimizer");
    if (s.stable === false) path.classList.add("unstable");
    if (s.stable === null) path.classList.add("undecided");
    if (sols.length > 1 && i !== selected) path.classList.add("faded");
    path.addEventListener("click", () => select(i));
    curves.appendChild(path);
    const tr = document.createElement("tr");
    if (i === selected) tr.className = "selected";
    const cells = [s.length, s.bending_energy, s.total_energy, s.scale_invariant_energy];
    tr.innerHTML = `<td><span class="swatch" style="background:${COLORS[i % COLORS.length]}"></span>${i}${s.minimizer ? "*" : ""}</td>` +
      cells.map((v) => `<td>${fmt(v)}</td>`).join("") + `<td>${s.inflectional ? "yes" : "no"}</td><td>${s.stable === undefined ? "—" : s.stable === null ? "undecided" : s.stable ? "yes" : "no"}</td>`;
    tr.addEventListener("click", () => select(i));
    body.appendChild(tr);
  });
  drawComb(sols[selected]);
  drawComparison(result.comparison || []);
  document.body.dataset.rev = String(Number(document.body.dataset.rev) + 1);
}

// The comparison families (biarc, clothoid, cubic) with their energies.
function drawComparison(rows) {
  const g = $("comparison");
  g.replaceChildren();
  const list = $("comparison-list");
  list.replaceChildren();
  rows.forEach((r, i) => {
    const li = document.createElement("li");
    li.style.color = FAMILY_COLORS[i % FAMILY_COLORS.length];
    if (r.status === "ok") {
      const d = "M " + r.x.map((v, j) => `${v} ${r.y[j]}`).join(" L ");
      g.appendChild(setAttrs(document.createElementNS(NS, "path"), { d, class: "family", stroke: FAMILY_COLORS[i % FAMILY_COLORS.length] }));
      li.textContent = `${r.family}: ∫κ² = ${fmt(r.energy)}, length ${fmt(r.length)}`;
    } else {
      li.textContent = `${r.family}: none (${r.status})`;
    }
    list.appendChild(li);
  });
}

function select(i) {
  selected = i;
  render();
}

// Curvature comb: at each sample a tooth along the normal, length ∝ κ, and
// the line through the teeth' ends; plus the κ(s) plot.
function drawComb(s) {
  const comb = $("comb");
  comb.replaceChildren();
  const plot = $("kplot");
  plot.replaceChildren();
  $("kplot-range").textContent = "";
  if (!s) return;
  const { x, y, theta, kappa } = s.samples;
  const kmax = Math.max(...kappa.map(Math.abs), 1e-12);
  const chord = Math.hypot(state.x1 - state.x0, state.y1 - state.y0);
  const scale = (0.25 * chord) / kmax;
  const tips = [];
  for (let i = 0; i < x.length; i += 2) {
    const tx = x[i] - scale * kappa[i] * -Math.sin(theta[i]);
    const ty = y[i] - scale * kappa[i] * Math.cos(theta[i]);
    comb.appendChild(setAttrs(document.createElementNS(NS, "line"), { x1: x[i], y1: y[i], x2: tx, y2: ty, class: "comb" }));
    tips.push(`${tx},${ty}`);
  }
  comb.appendChild(setAttrs(document.createElementNS(NS, "polyline"), { points: tips.join(" "), class: "combline" }));
  const smax = s.samples.s[s.samples.s.length - 1] || 1;
  const pts = s.samples.s.map((v, i) => `${(600 * v) / smax},${70 - (60 * kappa[i]) / kmax}`).join(" ");
  plot.appendChild(setAttrs(document.createElementNS(NS, "line"), { x1: 0, y1: 70, x2: 600, y2: 70, stroke: "#ccc" }));
  plot.appendChild(setAttrs(document.createElementNS(NS, "polyline"), { points: pts, fill: "none", stroke: COLORS[selected % COLORS.length], "stroke-width": 2 }));
  // The plot is stretched to its box, so its range is written beside it.
  $("kplot-range").textContent = `κ in [${fmt(Math.min(...kappa))}, ${fmt(Math.max(...kappa))}], s in [0, ${fmt(smax)}]`;
}

async function solve() {
  if (inflight) {
    pending = true;
    return;
  }
  inflight = true;
  try {
    const r = await fetch("/api/solve", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(problem()) });
    const data = await r.json();
    if (r.ok) {
      result = data;
    } else {
      result = { status: "error", message: data.error || `server answered ${r.status}`, solutions: [] };
    }
  } catch (e) {
    result = { status: "error", message: `no answer from the server: ${e}`, solutions: [] };
  } finally {
    inflight = false;
  }
  render();
  if (pending) {
    pending = false;
    solve();
  }
}

function changed() {
  writeHash();
  syncFields();
  drawHandles();
  solve();
}

function worldPoint(ev) {
  const m = $("world").getScreenCTM().inverse();
  const p = new DOMPoint(ev.clientX, ev.clientY).matrixTransform(m);
  return [p.x, p.y];
}

function makeDraggable(id, move) {
  const el = $(id);
  el.addEventListener("pointerdown", (ev) => {
    ev.preventDefault();
    el.setPointerCapture(ev.pointerId);
    const onMove = (e) => {
      move(...worldPoint(e));
      changed();
    };
    const onUp = () => {
      el.removeEventListener("pointermove", onMove);
      el.removeEventListener("pointerup", onUp);
      el.removeEventListener("pointercancel", onUp);
    };
    el.addEventListener("pointermove", onMove);
    el.addEventListener("pointerup", onUp);
    el.addEventListener("pointercancel", onUp);
  });
}

const deg = (r) => (r * 180) / Math.PI;

async function init() {
  const health = await (await fetch("/api/health")).json();
  MODELS = health.models;
  LIMITS = health.limits;
  $("periods").max = String(LIMITS.max_periods);
  readHash();
  drawGrid();
  makeDraggable("end0", (x, y) => Object.assign(state, { x0: x, y0: y }));
  makeDraggable("end1", (x, y) => Object.assign(state, { x1: x, y1: y }));
  makeDraggable("dir0", (x, y) => (state.t0 = deg(Math.atan2(y - state.y0, x - state.x0))));
  makeDraggable("dir1", (x, y) => (state.t1 = deg(Math.atan2(y - state.y1, x - state.x1))));
  for (const k of ["x0", "y0", "t0", "x1", "y1", "t1", "sigma", "length", "periods"]) {
    $(k).addEventListener("input", () => {
      const v = Number($(k).value);
      if ($(k).value !== "" && Number.isFinite(v)) {
        state[k] = k === "periods" ? Math.max(1, Math.min(LIMITS.max_periods, Math.round(v))) : v;
        changed();
      }
    });
  }
  $("sigma-slider").addEventListener("input", () => {
    state.sigma = Number($("sigma-slider").value);
    changed();
  });
  $("length-slider").addEventListener("input", () => {
    state.length = Number($("length-slider").value);
    changed();
  });
  $("model").addEventListener("change", () => {
    state.model = $("model").value;
    changed();
  });
  $("compare").addEventListener("change", () => {
    state.compare = $("compare").checked;
    changed();
  });
  $("export-svg").addEventListener("click", exportSvg);
  $("export-json").addEventListener("click", exportJson);
  $("share").addEventListener("click", () => navigator.clipboard && navigator.clipboard.writeText(location.href));
  changed();
}

function download(name, text, type) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

// Export: the same problem again with a Bézier fit of every solution within
// 1e-6 of the chord; the selected one is written.
async function exportSvg() {
  if (!result || !result.solutions[selected]) return;
  const r = await fetch("/api/solve", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ ...problem(), bezier_tol: 1e-6 }) });
  const data = await r.json();
  const s = r.ok && data.solutions[selected];
  if (!s) {
    $("message").textContent = data.error || "the curve changed during export; try again";
    return;
  }
  const xs = s.samples.x;
  const ys = s.samples.y;
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const pad = 0.05 * Math.max(x1 - x0, y1 - y0, 1e-9);
  const vb = `${x0 - pad} ${-y1 - pad} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`;
  const svg = `<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="${NS}" viewBox="${vb}" width="800" height="${Math.round((800 * (y1 - y0 + 2 * pad)) / (x1 - x0 + 2 * pad))}">` +
    `<g transform="scale(1,-1)"><path d="${s.path}" fill="none" stroke="black" stroke-width="2" vector-effect="non-scaling-stroke"/></g></svg>\n`;
  download("truespline-curve.svg", svg, "image/svg+xml");
}

function exportJson() {
  const s = result && result.solutions[selected];
  if (!s) return;
  download("truespline-curve.json", JSON.stringify({ problem: result.problem, solution: s }, null, 2), "application/json");
}

init();
