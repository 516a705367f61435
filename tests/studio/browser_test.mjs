// The studio's page in a real browser: Debian's chromium, headless, driven by puppeteer-core.
//
//   node browser_test.mjs --gfobench build/cli/gfobench --modules DIR --out DIR
//
// Starts `gfobench studio --port 0`, opens the page, and checks what it draws against the API's
// own data, fetched by this script in a session of its own (runs are deterministic):
// - a ga run on branin, played: the points drawn for each generation are those of the API's
//   step, and the points drawn as earlier steps are all the API's points before it;
// - two robot rounds with narrowed intervals: the intervals and fav the page shows are those the
//   API returns for the page's session, and the campaign export names the narrowed box.
// Screenshots go to the --out folder. Exit status 0 passed, 1 failed, 77 skipped (no chromium).
import { spawn } from "node:child_process";
import { existsSync, mkdirSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, word, i, all) => (word.startsWith("--") ? [...pairs, [word.slice(2), all[i + 1]]] : pairs), []));
for (const name of ["gfobench", "modules", "out"])
  if (!args[name]) { console.error(`missing --${name}`); process.exit(2); }
const browserPath = process.env.GFO_CHROMIUM || ["/usr/bin/chromium", "/usr/bin/chromium-browser"].find(existsSync);
if (!browserPath) {
  console.log("SKIP: chromium is not installed (GFO_WITH_BROWSER=1 scripts/install-deps.sh installs it)");
  process.exit(77);
}
const require = createRequire(path.join(path.resolve(args.modules), "package.json"));
const puppeteer = require("puppeteer-core");
mkdirSync(args.out, { recursive: true });

let failures = 0;
function check(condition, what) {
  if (condition) { console.log(`ok: ${what}`); return; }
  console.log(`FAILED: ${what}`);
  failures += 1;
}
const close = (a, b) => Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b));
const samePoints = (xs, ys, points) =>
  xs.length === points.length && points.every((p, i) => close(xs[i], p[0]) && close(ys[i], p[1]));

// ---- The server.
const server = spawn(args.gfobench, ["studio", "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
const url = await new Promise((resolve, reject) => {
  let text = "";
  server.stdout.on("data", (chunk) => {
    text += chunk;
    const found = text.match(/open (http:\/\/\S+)/);
    if (found) resolve(found[1]);
  });
  server.on("exit", (code) => reject(new Error(`gfobench studio exited with ${code}`)));
  setTimeout(() => reject(new Error("gfobench studio did not start in 20 s")), 20000);
});
console.log(`server: ${url}`);

async function api(route, body) {
  const response = await fetch(new URL("api/" + route, url), body === undefined ? {} : {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const data = await response.json();
  if (!response.ok) throw new Error(`${route}: ${data.error}`);
  return data;
}
async function job(session, route, body) {
  const { job: id } = await api(`sessions/${session}/${route}`, body);
  for (;;) {
    const status = await api(`sessions/${session}/jobs/${id}`);
    if (status.status === "done") return status.result;
    if (status.status === "failed") throw new Error(status.error);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}

const browser = await puppeteer.launch({
  executablePath: browserPath, headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1000 });
  page.on("pageerror", (error) => { console.log(`page error: ${error.message}`); failures += 1; });
  await page.goto(url, { waitUntil: "load" });
  await page.waitForSelector("body[data-ready=true]", { timeout: 30000 });
  check(await page.$eval("#message", (m) => m.textContent) === "ready", "the page starts without an error");

  // ---- Part 1: a ga run on branin, played.
  const request = { problem: "branin", solver: "ga", seed: 7, budget: 400, points_per_step: 10,
    options: { population: 20 } };
  check(await page.$eval("#problem", (select) => select.value) === "branin", "branin is the problem shown first");
  await page.select("#solver-a", "ga");
  const setValue = async (selector, value) => page.$eval(selector, (input, v) => {
    input.value = v;
    input.dispatchEvent(new Event("change"));
  }, String(value));
  await setValue("#seed", request.seed);
  await setValue("#budget", request.budget);
  await setValue("#options-a input[data-option=population]", 20);
  await page.click("#run");
  await page.waitForFunction(() => window.studio.search.runs.a !== null, { timeout: 60000 });
  const session = await page.evaluate(() => window.studio.session);
  const mine = (await api("sessions", {})).session;
  const expected = await job(mine, "runs", request);
  check(expected.steps.length > 5 && expected.steps.every((s) => s.batch),
    `the API's ga run has ${expected.steps.length} steps, each a batch (a generation)`);
  const drawn = () => page.evaluate(() => {
    const data = document.getElementById("landscape-a").data;
    const trace = (name) => data.find((t) => t.name === name);
    return { step: window.studio.search.step, now: { x: trace("this step").x, y: trace("this step").y },
      earlier: { x: trace("earlier steps").x, y: trace("earlier steps").y } };
  });
  await page.click("#play");
  await page.screenshot({ path: path.join(args.out, "studio-playing.png") });
  await page.waitForFunction(
    () => window.studio.search.timer === null && window.studio.search.step === window.studio.search.steps - 1,
    { timeout: 60000 });
  // Both panels step together; a panel with fewer steps than the other stays on its last.
  const last = expected.steps.length - 1;
  const pageLast = await page.evaluate(() => window.studio.search.steps - 1);
  let shown = await drawn();
  check(shown.step === pageLast && pageLast >= last,
    `play ends on the last step (${shown.step + 1} of ${pageLast + 1}; the ga has ${last + 1} generations)`);
  // Every step, from the last back to the first.
  let allMatch = true;
  for (let k = pageLast; k >= 0; --k) {
    shown = await drawn();
    const g = Math.min(k, last);
    const before = expected.steps.slice(0, g).flatMap((s) => s.x);
    const ok = shown.step === k && samePoints(shown.now.x, shown.now.y, expected.steps[g].x) &&
      samePoints(shown.earlier.x, shown.earlier.y, before);
    if (!ok) console.log(`  step ${k + 1}: drawn ${shown.now.x.length} points, the API's generation ${g + 1} has ${expected.steps[g].x.length}`);
    allMatch = allMatch && ok;
    if (k > 0) await page.click("#step-back");
  }
  check(allMatch, `the points drawn for each of the ${last + 1} generations are the API's`);
  const pageRun = await page.evaluate(() => window.studio.search.runs.a.result);
  check(pageRun.best_f === expected.result.best_f && pageRun.evaluations === expected.result.evaluations,
    `the page's run is the API's (best f ${expected.result.best_f}, ${expected.result.evaluations} evaluations)`);
  await page.click("#step-forward");
  await page.click("#step-forward");
  await page.click("#step-forward");
  await (await page.$("#search")).screenshot({ path: path.join(args.out, "studio-search.png") });

  // ---- Part 2: two robot rounds with narrowed intervals.
  await page.select("#robot-case", "1");
  await page.select("#robot-solver", "ga");
  await setValue("#robot-budget", 20000);
  await setValue("#robot-seed", 1);
  await setValue("#intervals tr[data-variable=k1] .interval-max", 2000000);
  await page.click("#robot-run");
  await page.waitForFunction(() => document.querySelectorAll("#rounds tbody tr").length === 1, { timeout: 120000 });
  // Second round: every interval halved around the best design, another seed.
  for (const button of await page.$$("#intervals tbody button")) await button.click();
  await setValue("#robot-seed", 2);
  await page.click("#robot-run");
  await page.waitForFunction(() => document.querySelectorAll("#rounds tbody tr").length === 2, { timeout: 120000 });
  const state = await api(`sessions/${session}/robot/1`);
  check(state.rounds.length === 2, "the API has the page's two rounds");
  check(state.rounds[0].upper[0] === 2000000 && state.rounds[0].problem.includes("k1_max=2e+06"),
    `round 1 ran in the narrowed box (${state.rounds[0].problem})`);
  // "narrow" halves an interval around the best design, its ends rounded outwards.
  check(state.rounds[1].upper[1] - state.rounds[1].lower[1] <= 0.6 * (0.4 - 0.15) &&
    state.rounds[1].upper[0] - state.rounds[1].lower[0] <= 0.6 * 2000000,
    `round 2 ran with l01 narrowed to [${state.rounds[1].lower[1]}, ${state.rounds[1].upper[1]}], ` +
    `k1 to [${state.rounds[1].lower[0]}, ${state.rounds[1].upper[0]}]`);
  const rows = await page.$$eval("#rounds tbody tr", (trs) => trs.map((tr) => ({
    fav: Number(tr.querySelector(".fav").textContent), exact: Number(tr.dataset.fav),
    problem: tr.querySelector(".problem").textContent })));
  rows.forEach((row, i) => {
    const fav = state.rounds[i].fav;
    check(row.exact === fav && Math.abs(row.fav - fav) <= 5e-6 * fav && row.problem === state.rounds[i].problem,
      `round ${i + 1}: the page shows fav ${row.fav} N, the API's ${fav} N, in box ${row.problem}`);
  });
  const inputs = await page.$$eval("#intervals tbody tr", (trs) => trs.map((tr) => [
    Number(tr.querySelector(".interval-min").value), Number(tr.querySelector(".interval-max").value)]));
  check(inputs.every(([lo, hi], i) => lo === state.intervals.lower[i] && hi === state.intervals.upper[i]),
    "the intervals shown are the API's intervals of the last round");
  const bars = await page.evaluate(() => document.getElementById("intervals-plot").data
    .find((t) => t.name === "current interval").x);
  const scaled = state.intervals.lower.flatMap((lo, i) => {
    const a = state.table1.lower[i], w = state.table1.upper[i] - a;
    return [(lo - a) / w, (state.intervals.upper[i] - a) / w, null];
  });
  check(bars.length === scaled.length && bars.every((v, i) => (v === null ? scaled[i] === null : close(v, scaled[i]))),
    "the intervals drawn are the API's");
  const favPlot = await page.evaluate(() => document.getElementById("fav-plot").data[0].y);
  check(favPlot.length === 2 && favPlot.every((v, i) => v === state.rounds[i].fav), "the fav drawn per round is the API's");
  const forceTitle = await page.evaluate(() => document.getElementById("force-plot").layout.title.text);
  check(forceTitle.includes("round 2"), `the force field shown is the last round's (${forceTitle})`);
  const toml = await (await fetch(new URL(`api/sessions/${session}/robot/1/export.toml`, url))).text();
  writeFileSync(path.join(args.out, "studio-robot-apr20-case1.toml"), toml);
  check(toml.includes(state.rounds[1].problem), "the campaign export names the narrowed box of round 2");
  const other = await fetch(new URL(`api/sessions/${mine}/robot/1/export.json`, url));
  check(other.status === 400, "another session has no rounds to export (sessions are apart)");

  await (await page.$("#robot")).screenshot({ path: path.join(args.out, "studio-robot.png") });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.join(args.out, "studio.png"), fullPage: true });
} finally {
  await browser.close();
  server.kill("SIGTERM");
}
console.log(failures === 0 ? "PASSED" : `${failures} check(s) FAILED`);
process.exit(failures === 0 ? 0 : 1);
