// gfobench studio's page: plain JavaScript over the studio's JSON API (studio/README.md).
// The state the page shows is kept in window.studio, which the browser test reads.
"use strict";

const studio = {
  session: null,
  problems: null,
  solvers: [],
  search: { runs: { a: null, b: null }, landscape: null, step: 0, steps: 0, timer: null },
  robot: { state: null, shownRound: null },
};
window.studio = studio;

const PLOT_CONFIG = { displayModeBar: false, responsive: true };
const $ = (id) => document.getElementById(id);
// Six significant digits, without trailing zeros.
const fmt = (v) => (v === null || v === undefined ? "–" : String(Number(Number(v).toPrecision(6))));

function say(text, kind = "") {
  const m = $("message");
  m.textContent = text;
  m.className = "message " + kind;
}

async function api(path, body) {
  const init = body === undefined ? {} : {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  };
  const response = await fetch("/api/" + path, init);
  const data = await response.json();
  if (!response.ok) throw new Error(data.error || "HTTP " + response.status);
  return data;
}

// Queues a run and waits for its result (the server runs it off the request thread).
async function job(path, body) {
  const queued = await api(path, body);
  for (let wait = 50; ; wait = Math.min(wait * 1.5, 500)) {
    const status = await api(`sessions/${studio.session}/jobs/${queued.job}`);
    if (status.status === "done") return status.result;
    if (status.status === "failed") throw new Error(status.error);
    await new Promise((resolve) => setTimeout(resolve, wait));
  }
}

// ---- Solver options: a table of inputs from the solver's option docs; only changed ones sent.

function fillSolvers(select, preferred, only) {
  select.innerHTML = "";
  for (const s of studio.solvers) {
    if (only && !only.includes(s.id)) continue;
    const o = document.createElement("option");
    o.value = s.id;
    o.textContent = `${s.id} (${s.family})`;
    select.appendChild(o);
  }
  select.value = preferred;
}

function fillOptions(table, solverId) {
  const solver = studio.solvers.find((s) => s.id === solverId);
  table.innerHTML = "";
  for (const option of solver.options) {
    const row = table.insertRow();
    row.insertCell().textContent = option.name;
    const input = document.createElement("input");
    input.value = option.default;
    input.dataset.option = option.name;
    input.dataset.default = option.default;
    input.title = option.description;
    row.insertCell().appendChild(input);
    const rule = row.insertCell();
    rule.className = "rule";
    rule.textContent = `${option.rule}: ${option.description}`;
  }
}

function readOptions(table) {
  const options = {};
  for (const input of table.querySelectorAll("input[data-option]"))
    if (input.value.trim() !== input.dataset.default) options[input.dataset.option] = input.value.trim();
  return options;
}

function whole(id) {
  const value = Number($(id).value);
  if (!Number.isInteger(value)) throw new Error(`${id} is '${$(id).value}'; expected a whole number`);
  return value;
}

// ---- Part 1: watch a search.

async function loadLandscape() {
  const problem = $("problem").value;
  if (studio.search.landscape && studio.search.landscape.problem === problem) return;
  studio.search.landscape = await api(`landscape?problem=${encodeURIComponent(problem)}&resolution=121`);
  for (const side of ["a", "b"]) studio.search.runs[side] = null;
  studio.search.steps = 0;
  setStep(0);
}

function contourTrace() {
  const land = studio.search.landscape;
  let z = land.z;
  let title = "f";
  if ($("log-colours").checked) {
    let min = Infinity;
    for (const row of z) for (const v of row) if (v !== null && v < min) min = v;
    z = z.map((row) => row.map((v) => (v === null ? null : Math.log10(1 + v - min))));
    title = "log10(1 + f − min)";
  }
  return {
    type: "contour", x: land.x, y: land.y, z, ncontours: 25, colorscale: "Viridis",
    reversescale: true, contours: { coloring: "heatmap" }, line: { width: 0.5, color: "#fff" },
    colorbar: { title: { text: title, side: "right" }, thickness: 10 }, hoverinfo: "skip",
    name: "landscape",
  };
}

// The traces of one panel at step k: earlier steps' points, this step's, the best so far.
function stepTraces(run, k) {
  const earlier = { x: [], y: [] };
  const steps = run ? run.steps : [];
  const last = Math.min(k, steps.length - 1);
  for (let i = 0; i < last; ++i)
    for (const p of steps[i].x) { earlier.x.push(p[0]); earlier.y.push(p[1]); }
  const current = last >= 0 ? steps[last] : { x: [], f: [] };
  let best = null;
  for (let i = 0; i <= last; ++i)
    steps[i].x.forEach((p, j) => {
      const f = steps[i].f[j];
      if (f !== null && (best === null || f < best.f)) best = { x: p, f };
    });
  return [
    { type: "scatter", mode: "markers", name: "earlier steps", x: earlier.x, y: earlier.y,
      marker: { size: 4, color: "rgba(255,255,255,0.75)", line: { width: 0.5, color: "#333" } },
      hoverinfo: "skip" },
    { type: "scatter", mode: "markers", name: "this step", x: current.x.map((p) => p[0]),
      y: current.x.map((p) => p[1]), text: current.f.map((f) => "f = " + fmt(f)),
      marker: { size: 8, color: "#e8112d", line: { width: 1, color: "#fff" } } },
    { type: "scatter", mode: "markers", name: "best so far", x: best ? [best.x[0]] : [],
      y: best ? [best.x[1]] : [], text: best ? ["best f = " + fmt(best.f)] : [],
      marker: { size: 16, symbol: "star", color: "#ffd400", line: { width: 1.5, color: "#000" } } },
  ];
}

function drawPanel(side) {
  const run = studio.search.runs[side];
  const land = studio.search.landscape;
  if (!land) return;
  const k = studio.search.step;
  const layout = {
    margin: { l: 45, r: 10, t: 30, b: 75 }, showlegend: true,
    legend: { orientation: "h", x: 0, y: -0.28 }, uirevision: land.problem,
    title: { text: run ? `${run.result.solver} on ${land.problem}` : land.problem, font: { size: 13 } },
    xaxis: { range: [land.lower[0], land.upper[0]], title: "x1" },
    yaxis: { range: [land.lower[1], land.upper[1]], title: "x2" },
  };
  Plotly.react(`landscape-${side}`, [contourTrace(), ...stepTraces(run, k)], layout,
    PLOT_CONFIG);
  drawCurve(side);
  const summary = $(`summary-${side}`);
  if (!run) { summary.textContent = ""; return; }
  const steps = run.steps;
  const s = steps[Math.min(k, steps.length - 1)];
  const kind = s && s.batch ? "a batch (generation)" : `a group of up to ${run.points_per_step} single evaluations`;
  summary.textContent = `${steps.length} steps; step ${Math.min(k, steps.length - 1) + 1}: ` +
    `${s ? s.x.length : 0} points, ${kind}, evaluations ${s ? s.first_evaluation : 0}–` +
    `${s ? s.first_evaluation + s.x.length - 1 : 0}. Run: best f ${fmt(run.result.best_f)} after ` +
    `${run.result.evaluations} evaluations (${run.result.termination}).`;
}

function drawCurve(side) {
  const run = studio.search.runs[side];
  const land = studio.search.landscape;
  const target = land && land.best_known ? land.best_known.value : null;
  const div = `curve-${side}`;
  if (!run) { Plotly.react(div, [], { margin: { t: 30 }, title: { text: "best so far", font: { size: 13 } } }); return; }
  const trace = run.result.trace;
  const xs = [], ys = [];
  trace.forEach(([e, f], i) => {
    const next = i + 1 < trace.length ? trace[i + 1][0] : run.result.evaluations;
    const y = target === null ? f : Math.max(f - target, 1e-16);
    xs.push(e, next); ys.push(y, y);
  });
  const steps = run.steps;
  const s = steps[Math.min(studio.search.step, steps.length - 1)];
  const at = s ? s.first_evaluation + s.x.length - 1 : 0;
  Plotly.react(div, [{ type: "scatter", mode: "lines", x: xs, y: ys, name: "best so far",
    line: { color: "#1f4fa0", width: 2 } }], {
    margin: { l: 55, r: 10, t: 30, b: 40 }, showlegend: false,
    title: { text: target === null ? "best f so far" : "best f − f* so far", font: { size: 13 } },
    xaxis: { title: "evaluations", range: [0, run.result.evaluations] },
    yaxis: { type: target === null ? "linear" : "log" },
    shapes: [{ type: "line", x0: at, x1: at, yref: "paper", y0: 0, y1: 1, line: { color: "#e8112d", dash: "dot" } }],
  }, PLOT_CONFIG);
}

function setStep(k) {
  const n = studio.search.steps;
  studio.search.step = Math.max(0, Math.min(k, Math.max(n - 1, 0)));
  $("step-slider").max = Math.max(n - 1, 0);
  $("step-slider").value = studio.search.step;
  $("step-label").textContent = n ? `step ${studio.search.step + 1} of ${n}` : "no run yet";
  drawPanel("a");
  drawPanel("b");
}

function stopPlaying() {
  if (studio.search.timer) clearInterval(studio.search.timer);
  studio.search.timer = null;
  $("play").textContent = "Play";
}

function play() {
  if (studio.search.timer) { stopPlaying(); return; }
  if (studio.search.step >= studio.search.steps - 1) setStep(0);
  $("play").textContent = "Pause";
  studio.search.timer = setInterval(() => {
    if (studio.search.step >= studio.search.steps - 1) { stopPlaying(); return; }
    setStep(studio.search.step + 1);
  }, 350);
}

async function runSearch() {
  stopPlaying();
  const common = { problem: $("problem").value, seed: whole("seed"), budget: whole("budget"),
    points_per_step: whole("per-step") };
  say("running…", "busy");
  const [a, b] = await Promise.all(["a", "b"].map((side) => job(`sessions/${studio.session}/runs`, {
    ...common, solver: $(`solver-${side}`).value, options: readOptions($(`options-${side}`)) })));
  studio.search.runs = { a, b };
  studio.search.steps = Math.max(a.steps.length, b.steps.length);
  say(`ran ${a.result.solver} and ${b.result.solver} on ${common.problem} with seed ${common.seed}`);
  setStep(0);
}

// ---- Part 2: the robot's interval reduction.

function robotCase() { return Number($("robot-case").value); }

function readIntervals() {
  const lower = [], upper = [];
  for (const row of $("intervals").tBodies[0].rows) {
    lower.push(Number(row.querySelector(".interval-min").value));
    upper.push(Number(row.querySelector(".interval-max").value));
  }
  return { lower, upper };
}

function drawIntervalTable(intervals) {
  const state = studio.robot.state;
  const body = $("intervals").tBodies[0];
  body.innerHTML = "";
  const best = state.best_designs.length ? state.best_designs[0].x : null;
  state.variables.forEach((v, i) => {
    const row = body.insertRow();
    row.dataset.variable = v.name;
    const name = row.insertCell();
    name.className = "name";
    name.textContent = `${v.name} [${v.unit}]`;
    row.insertCell().textContent = `${fmt(state.table1.lower[i])} … ${fmt(state.table1.upper[i])}`;
    for (const [cls, value] of [["interval-min", intervals.lower[i]], ["interval-max", intervals.upper[i]]]) {
      const input = document.createElement("input");
      input.className = cls;
      input.type = "number";
      input.step = "any";
      input.value = String(value);
      input.addEventListener("change", markNarrowed);
      row.insertCell().appendChild(input);
    }
    row.insertCell().textContent = best ? fmt(best[i]) : "–";
    const cell = row.insertCell();
    const narrow = document.createElement("button");
    narrow.textContent = "narrow";
    narrow.title = "halve the interval around the best design (within Table 1's box)";
    narrow.disabled = !best;
    narrow.addEventListener("click", () => {
      const lo = row.querySelector(".interval-min"), hi = row.querySelector(".interval-max");
      const half = (Number(hi.value) - Number(lo.value)) / 4;
      // Ends rounded outwards to three digits of the new width, so that ids stay readable.
      const step = half > 0 ? 10 ** (Math.floor(Math.log10(2 * half)) - 2) : 0;
      const clean = (v) => Number(v.toPrecision(12));
      const down = step ? clean(Math.floor((best[i] - half) / step) * step) : best[i];
      const up = step ? clean(Math.ceil((best[i] + half) / step) * step) : best[i];
      lo.value = String(Math.max(state.table1.lower[i], down));
      hi.value = String(Math.min(state.table1.upper[i], up));
      markNarrowed();
    });
    cell.appendChild(narrow);
  });
  markNarrowed();
}

function markNarrowed() {
  const state = studio.robot.state;
  const { lower, upper } = readIntervals();
  [...$("intervals").tBodies[0].rows].forEach((row, i) => {
    row.classList.toggle("narrowed", lower[i] !== state.table1.lower[i] || upper[i] !== state.table1.upper[i]);
  });
  drawIntervalPlot();
}

// GOOD's display: per variable, Table 1's box, the current interval and the best designs'
// values, on a scale from the box's lower end (0) to its upper end (1).
function drawIntervalPlot() {
  const state = studio.robot.state;
  const { lower, upper } = readIntervals();
  const names = state.variables.map((v) => v.name);
  const scale = (i, value) => (value - state.table1.lower[i]) / (state.table1.upper[i] - state.table1.lower[i]);
  const box = { x: [], y: [] }, current = { x: [], y: [], text: [] };
  names.forEach((name, i) => {
    box.x.push(0, 1, null); box.y.push(name, name, null);
    current.x.push(scale(i, lower[i]), scale(i, upper[i]), null);
    current.y.push(name, name, null);
    current.text.push(`${name} min ${fmt(lower[i])}`, `${name} max ${fmt(upper[i])}`, "");
  });
  const traces = [
    { type: "scatter", mode: "lines", name: "Table 1", x: box.x, y: box.y, hoverinfo: "skip",
      line: { width: 14, color: "#e3e6ef" } },
    { type: "scatter", mode: "lines", name: "current interval", x: current.x, y: current.y,
      text: current.text, hoverinfo: "text", line: { width: 8, color: "#8fb0e8" } },
  ];
  const designs = state.best_designs;
  if (designs.length) {
    const d = { x: [], y: [], text: [], color: [] };
    designs.forEach((design, rank) => names.forEach((name, i) => {
      d.x.push(scale(i, design.x[i])); d.y.push(name);
      d.text.push(`#${rank + 1} (round ${design.round}): ${name} = ${fmt(design.x[i])}, fav ${fmt(design.fav)} N`);
      d.color.push(rank);
    }));
    traces.push({ type: "scatter", mode: "markers", name: "best designs so far", x: d.x, y: d.y,
      text: d.text, hoverinfo: "text",
      marker: { size: 9, color: d.color, colorscale: [[0, "#08306b"], [1, "#c6dbef"]],
        line: { width: 0.5, color: "#000" } } });
  }
  Plotly.react("intervals-plot", traces, {
    margin: { l: 55, r: 10, t: 30, b: 40 }, showlegend: true, legend: { orientation: "h", y: -0.15 },
    title: { text: "search intervals and the best designs (0: Table 1's lower end, 1: upper)", font: { size: 13 } },
    xaxis: { range: [-0.03, 1.03], zeroline: false },
    yaxis: { autorange: "reversed", type: "category" },
  }, PLOT_CONFIG);
}

function drawForce(round) {
  const div = "force-plot";
  if (!round || !round.force_field) {
    Plotly.react(div, [], { title: { text: "force at the gripper (run a round)", font: { size: 13 } } });
    return;
  }
  const f = round.force_field;
  let max = 0;
  f.fx_n.forEach((fx, i) => { max = Math.max(max, Math.hypot(fx, f.fy_n[i])); });
  const xs = [...new Set(f.x_m)].sort((a, b) => a - b);
  const spacing = xs.length > 1 ? xs[1] - xs[0] : 0.01;
  const s = max > 0 ? (0.9 * spacing) / max : 0;
  const lines = { x: [], y: [] }, heads = { x: [], y: [], angle: [], color: [], text: [] };
  f.x_m.forEach((x, i) => {
    const y = f.y_m[i], fx = f.fx_n[i], fy = f.fy_n[i];
    lines.x.push(x, x + s * fx, null); lines.y.push(y, y + s * fy, null);
    heads.x.push(x + s * fx); heads.y.push(y + s * fy);
    heads.angle.push(90 - (Math.atan2(fy, fx) * 180) / Math.PI);
    heads.color.push(Math.hypot(fx, fy));
    heads.text.push(`C = (${fmt(x)}, ${fmt(y)}) m: F = (${fmt(fx)}, ${fmt(fy)}) N`);
  });
  Plotly.react(div, [
    { type: "scatter", mode: "lines", x: lines.x, y: lines.y, hoverinfo: "skip", showlegend: false,
      line: { width: 1, color: "#555" } },
    { type: "scatter", mode: "markers", x: heads.x, y: heads.y, text: heads.text, hoverinfo: "text",
      showlegend: false, marker: { symbol: "arrow", size: 7, angle: heads.angle, color: heads.color,
        colorscale: "Portland", colorbar: { title: { text: "|F| [N]", side: "right" }, thickness: 10 } } },
  ], {
    margin: { l: 55, r: 10, t: 30, b: 40 },
    title: { text: `force at C over the working area, round ${round.round}: fav = ${fmt(round.fav)} N ` +
      `(longest arrow ${fmt(max)} N)`, font: { size: 13 } },
    xaxis: { title: "x of C [m]" }, yaxis: { title: "y of C [m]", scaleanchor: "x" },
  }, PLOT_CONFIG);
}

function drawFav() {
  const rounds = studio.robot.state.rounds;
  const table2 = studio.robot.state.table2.fav;
  const traces = [{ type: "scatter", mode: "lines+markers", name: "fav of the round",
    x: rounds.map((r) => r.round), y: rounds.map((r) => r.fav), line: { color: "#1f4fa0" } }];
  if (table2 !== null)
    traces.push({ type: "scatter", mode: "lines", name: "Table 2 (the paper)", x: [1, Math.max(rounds.length, 1)],
      y: [table2, table2], line: { dash: "dash", color: "#e8112d" } });
  Plotly.react("fav-plot", traces, {
    margin: { l: 55, r: 10, t: 30, b: 40 }, legend: { orientation: "h", y: -0.25 },
    title: { text: "fav per round", font: { size: 13 } },
    xaxis: { title: "round", dtick: 1 }, yaxis: { title: "fav [N]", type: "log", dtick: 1 },
  }, PLOT_CONFIG);
}

function drawRounds() {
  const body = $("rounds").tBodies[0];
  body.innerHTML = "";
  for (const r of studio.robot.state.rounds) {
    const row = body.insertRow();
    row.dataset.round = r.round;
    row.dataset.fav = r.fav;
    const cells = [r.round, r.solver, r.budget, r.seed, r.evaluations, fmt(r.fav), r.problem];
    cells.forEach((text, i) => {
      const cell = row.insertCell();
      cell.textContent = text;
      cell.className = ["round", "solver", "budget", "seed", "evaluations", "fav", "problem"][i];
    });
    const show = document.createElement("button");
    show.textContent = "force field";
    show.addEventListener("click", () => { studio.robot.shownRound = r.round; drawForce(r); });
    row.insertCell().appendChild(show);
  }
}

function drawRobot(intervals) {
  const state = studio.robot.state;
  drawIntervalTable(intervals || state.intervals);
  const rounds = state.rounds;
  drawForce(rounds.length ? rounds[rounds.length - 1] : null);
  drawFav();
  drawRounds();
  const base = `/api/sessions/${studio.session}/robot/${state.case}/`;
  for (const [id, file] of [["export-toml", "export.toml"], ["export-json", "export.json"]]) {
    const a = $(id);
    a.href = base + file;
    a.download = `studio-robot-apr20-case${state.case}.${file.split(".")[1]}`;
    a.classList.toggle("disabled", rounds.length === 0);
  }
}

async function loadRobot() {
  studio.robot.state = await api(`sessions/${studio.session}/robot/${robotCase()}`);
  drawRobot();
}

async function runRound() {
  const { lower, upper } = readIntervals();
  say("running a round…", "busy");
  const round = await job(`sessions/${studio.session}/robot/${robotCase()}/rounds`, {
    solver: $("robot-solver").value, options: readOptions($("robot-options")),
    budget: whole("robot-budget"), seed: whole("robot-seed"), lower, upper });
  studio.robot.state = await api(`sessions/${studio.session}/robot/${robotCase()}`);
  drawRobot();
  say(`round ${round.round}: ${round.solver}, fav = ${fmt(round.fav)} N after ${round.evaluations} evaluations`);
}

// ---- Start.

function guard(action) {
  return async (...args) => {
    try { await action(...args); } catch (error) { stopPlaying(); say(error.message, "error"); }
  };
}

async function start() {
  studio.session = (await api("sessions", {})).session;
  $("session").textContent = studio.session;
  [studio.problems, studio.solvers] = await Promise.all([api("problems"), api("solvers")]);
  for (const p of studio.problems.search) {
    const o = document.createElement("option");
    o.value = p.id;
    o.textContent = p.id;
    o.title = p.description;
    $("problem").appendChild(o);
  }
  $("problem").value = "branin";
  for (const r of studio.problems.robot) {
    const o = document.createElement("option");
    o.value = r.case;
    o.textContent = `case ${r.case} (${r.dimension} variables)`;
    o.title = r.description;
    $("robot-case").appendChild(o);
  }
  fillSolvers($("solver-a"), "ga");
  fillSolvers($("solver-b"), "nlopt-direct");
  fillSolvers($("robot-solver"), "ga");
  for (const side of ["a", "b"]) {
    fillOptions($(`options-${side}`), $(`solver-${side}`).value);
    $(`solver-${side}`).addEventListener("change", () => fillOptions($(`options-${side}`), $(`solver-${side}`).value));
  }
  fillOptions($("robot-options"), "ga");
  $("robot-solver").addEventListener("change", () => fillOptions($("robot-options"), $("robot-solver").value));
  $("problem").addEventListener("change", guard(loadLandscape));
  $("log-colours").addEventListener("change", () => setStep(studio.search.step));
  $("run").addEventListener("click", guard(runSearch));
  $("play").addEventListener("click", play);
  $("step-back").addEventListener("click", () => { stopPlaying(); setStep(studio.search.step - 1); });
  $("step-forward").addEventListener("click", () => { stopPlaying(); setStep(studio.search.step + 1); });
  $("step-slider").addEventListener("input", (e) => { stopPlaying(); setStep(Number(e.target.value)); });
  $("robot-case").addEventListener("change", guard(loadRobot));
  $("robot-run").addEventListener("click", guard(runRound));
  $("robot-reset").addEventListener("click", () => drawRobot(studio.robot.state.table1));
  await loadLandscape();
  await loadRobot();
  document.body.dataset.ready = "true";
  say("ready");
}

guard(start)();
