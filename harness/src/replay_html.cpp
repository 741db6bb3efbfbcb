// The self-contained replay page: the replay as JSON in a <script type="application/json">
// block, and a small canvas player written inline (no network, no library), so the one file
// opens anywhere, offline, years later.
#include <fmt/format.h>

#include "mapfbench/harness/replay.hpp"
#include "mapfbench/json.hpp"

namespace mapfbench {

namespace {

std::string hex(Rgb c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

Json replay_json(const Replay& r) {
  const Grid& g = *r.grid;
  Json j = Json::object();
  j["title"] = r.title;
  j["width"] = g.width();
  j["height"] = g.height();
  std::string cells(size_t(g.size()), '.');
  for (int32_t c = 0; c < g.size(); ++c)
    if (!g.passable(c)) cells[size_t(c)] = '@';
  j["cells"] = cells;  // row-major, '@' blocked
  j["agents"] = r.num_agents();
  j["configs"] = r.configs;
  Json goals = Json::array();
  for (const GoalChange& c : r.goals) goals.push_back({c.t, c.agent, c.cell});
  j["goals"] = goals;
  Json colours = Json::array();
  for (int i = 0; i < r.num_agents(); ++i) colours.push_back(hex(agent_colour(i)));
  j["colours"] = colours;
  if (r.violation) {
    const Violation& v = *r.violation;
    Json agents = Json::array();
    for (int a : {v.agent, v.other})
      if (a >= 0) agents.push_back(a);
    j["violation"] = {{"kind", to_string(v.kind)},
                      {"timestep", v.timestep},
                      {"agents", agents},
                      {"message", v.message}};
  } else {
    j["violation"] = nullptr;
  }
  j["verdict"] = r.verdict;
  return j;
}

// The player. Layout: the canvas at the page's top-left corner (so `#cell=PX` makes every
// cell's pixel position known: tests screenshot it), the controls below.
constexpr const char* kPage = R"PAGE(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>%TITLE%</title>
<style>
  html, body { margin: 0; padding: 0; background: #ffffff; font: 14px sans-serif; color: #222; }
  canvas { display: block; }
  #bar { padding: 6px 8px; display: flex; gap: 6px; align-items: center; flex-wrap: wrap; }
  #bar button { min-width: 2.4em; }
  #slider { flex: 1 1 240px; }
  #verdict { padding: 2px 8px; }
  #verdict.bad { color: #b00000; font-weight: bold; }
  #verdict.bad button { margin-left: 8px; }
  #hover { padding: 2px 8px; color: #555; min-height: 1.2em; }
</style>
</head>
<body>
<canvas id="view"></canvas>
<div id="bar">
  <button id="first" title="first timestep (Home)">|&lt;</button>
  <button id="prev" title="previous timestep (Left)">&lt;</button>
  <button id="play" title="play / pause (Space)">play</button>
  <button id="next" title="next timestep (Right)">&gt;</button>
  <button id="last" title="last timestep (End)">&gt;|</button>
  <input id="slider" type="range" min="0" max="0" step="1" value="0">
  <span id="clock">t = 0</span>
  <label>speed <select id="speed">
    <option value="1">1</option><option value="2">2</option><option value="4" selected>4</option>
    <option value="8">8</option><option value="16">16</option><option value="32">32</option>
  </select> steps/s</label>
</div>
<div id="verdict"></div>
<div id="hover"></div>
<script type="application/json" id="mapfbench-data">%DATA%</script>
<script>
(function () {
  "use strict";
  const D = JSON.parse(document.getElementById("mapfbench-data").textContent);
  const W = D.width, H = D.height, N = D.agents, T = Math.max(0, D.configs.length - 1);
  const canvas = document.getElementById("view"), ctx = canvas.getContext("2d");
  const slider = document.getElementById("slider"), clock = document.getElementById("clock");
  const playButton = document.getElementById("play"), speed = document.getElementById("speed");
  const verdict = document.getElementById("verdict"), hover = document.getElementById("hover");
  const FLOOR = "#f6f6f6", WALL = "#3c3c3c", LINE = "#dedede", BAD = "#e60000";
  let cell = 8, fixedCell = false, time = 0, playing = false, last = null;
  slider.max = String(T);

  // Goal changes sorted by time: agent a's goal at t is its last change at or before t.
  const goalChanges = D.goals.slice().sort((a, b) => a[0] - b[0]);
  function goalsAt(t) {
    const g = new Int32Array(N).fill(-1);
    for (const [gt, a, c] of goalChanges) { if (gt > t) break; if (a >= 0 && a < N) g[a] = c; }
    return g;
  }

  function readHash() {
    const p = new URLSearchParams(location.hash.replace(/^#/, ""));
    if (p.has("cell")) { cell = Math.max(1, parseInt(p.get("cell"), 10) || 8); fixedCell = true; }
    if (p.has("t")) time = clampTime(parseFloat(p.get("t")) || 0);
    if (p.has("play")) setPlaying(p.get("play") !== "0");
  }
  function fit() {
    if (!fixedCell) {
      const byW = Math.floor((window.innerWidth - 4) / W);
      const byH = Math.floor((window.innerHeight - 110) / H);
      cell = Math.max(2, Math.min(40, Math.min(byW, byH)));
    }
    canvas.width = W * cell;
    canvas.height = H * cell;
    canvas.style.width = canvas.width + "px";
    canvas.style.height = canvas.height + "px";
    background = null;
  }
  function clampTime(t) { return Math.min(T, Math.max(0, t)); }

  // The map is drawn once per cell size into an offscreen canvas.
  let background = null;
  function drawBackground() {
    background = document.createElement("canvas");
    background.width = canvas.width;
    background.height = canvas.height;
    const b = background.getContext("2d");
    b.fillStyle = FLOOR;
    b.fillRect(0, 0, background.width, background.height);
    for (let y = 0; y < H; ++y)
      for (let x = 0; x < W; ++x) {
        if (D.cells[y * W + x] === "@") {
          b.fillStyle = WALL;
          b.fillRect(x * cell, y * cell, cell, cell);
        } else if (cell >= 8) {
          b.fillStyle = LINE;
          b.fillRect(x * cell, y * cell, cell, 1);
          b.fillRect(x * cell, y * cell, 1, cell);
        }
      }
  }

  function draw() {
    if (!background) drawBackground();
    ctx.drawImage(background, 0, 0);
    const ti = Math.floor(time), f = time - ti, tn = Math.min(T, ti + 1);
    const goals = goalsAt(ti), frame = Math.max(1, Math.floor(cell / 8));
    const inset = cell >= 6 ? 1 : 0;
    for (let i = 0; i < N; ++i) {
      if (goals[i] < 0) continue;
      const gx = goals[i] % W, gy = Math.floor(goals[i] / W);
      ctx.fillStyle = D.colours[i];
      const x0 = gx * cell + inset, y0 = gy * cell + inset, s = cell - 2 * inset;
      ctx.fillRect(x0, y0, s, frame);
      ctx.fillRect(x0, y0 + s - frame, s, frame);
      ctx.fillRect(x0, y0, frame, s);
      ctx.fillRect(x0 + s - frame, y0, frame, s);
    }
    if (D.configs.length === 0) return;
    const a = D.configs[ti], b = D.configs[tn];
    for (let i = 0; i < N; ++i) {
      const ax = a[i] % W, ay = Math.floor(a[i] / W), bx = b[i] % W, by = Math.floor(b[i] / W);
      const x = (ax + (bx - ax) * f + 0.5) * cell, y = (ay + (by - ay) * f + 0.5) * cell;
      ctx.fillStyle = D.colours[i];
      ctx.beginPath();
      ctx.arc(x, y, 0.38 * cell, 0, 2 * Math.PI);
      ctx.fill();
    }
    const v = D.violation;
    if (v && v.timestep >= 0 && f === 0 && ti === v.timestep) {
      ctx.strokeStyle = BAD;
      ctx.lineWidth = Math.max(2, frame + 1);
      for (const i of v.agents) {
        const c = D.configs[ti][i];
        ctx.beginPath();
        ctx.arc((c % W + 0.5) * cell, (Math.floor(c / W) + 0.5) * cell, 0.46 * cell, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
    const shown = f === 0 ? String(ti) : time.toFixed(2);
    clock.textContent = "t = " + shown + " / " + T;
    slider.value = String(ti);
  }

  function setTime(t) { time = clampTime(t); draw(); }
  function setPlaying(on) {
    playing = on && time < T;
    playButton.textContent = playing ? "pause" : "play";
    last = null;
    if (playing) requestAnimationFrame(tick);
  }
  function tick(now) {
    if (!playing) return;
    if (last !== null) time = clampTime(time + (now - last) / 1000 * parseFloat(speed.value));
    last = now;
    if (time >= T) { time = T; setPlaying(false); }
    draw();
    if (playing) requestAnimationFrame(tick);
  }
  function step(d) { setPlaying(false); setTime(Math.round(time) + d); }

  document.getElementById("first").onclick = () => { setPlaying(false); setTime(0); };
  document.getElementById("last").onclick = () => { setPlaying(false); setTime(T); };
  document.getElementById("prev").onclick = () => step(-1);
  document.getElementById("next").onclick = () => step(1);
  playButton.onclick = () => { if (time >= T) time = 0; setPlaying(!playing); };
  slider.oninput = () => { setPlaying(false); setTime(parseInt(slider.value, 10)); };
  window.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); playButton.onclick(); }
    else if (e.key === "ArrowLeft") step(-1);
    else if (e.key === "ArrowRight") step(1);
    else if (e.key === "Home") { setPlaying(false); setTime(0); }
    else if (e.key === "End") { setPlaying(false); setTime(T); }
  });
  canvas.addEventListener("mousemove", (e) => {
    const r = canvas.getBoundingClientRect();
    const x = Math.floor((e.clientX - r.left) / cell), y = Math.floor((e.clientY - r.top) / cell);
    const c = y * W + x, ti = Math.round(time), goals = goalsAt(ti);
    let text = "(" + x + "," + y + ")";
    if (D.configs.length)
      for (let i = 0; i < N; ++i)
        if (D.configs[ti][i] === c) {
          text += ": agent " + i;
          if (goals[i] >= 0) text += ", goal (" + goals[i] % W + "," + Math.floor(goals[i] / W) + ")";
        }
    hover.textContent = text;
  });
  window.addEventListener("resize", () => { fit(); draw(); });
  window.addEventListener("hashchange", () => { readHash(); fit(); draw(); });

  if (D.violation) {
    const v = D.violation;
    verdict.className = "bad";
    verdict.textContent = "invalid: " + v.kind + (v.timestep >= 0 ? " at t=" + v.timestep : "") +
        (v.agents.length ? ", agent" + (v.agents.length > 1 ? "s " : " ") + v.agents.join(" and ") : "") +
        ": " + v.message;
    if (v.timestep >= 0) {
      const go = document.createElement("button");
      go.textContent = "show";
      go.onclick = () => { setPlaying(false); setTime(Math.min(T, v.timestep)); };
      verdict.appendChild(go);
    }
  } else {
    verdict.textContent = D.verdict;
  }
  if (D.title) document.title = D.title;

  // The hook for scripts and tests: mapfbench.setTime(5), .play(), .pause(), .time, .steps.
  window.mapfbench = {
    setTime: (t) => { setPlaying(false); setTime(t); },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    get time() { return time; },
    steps: T,
  };
  readHash();
  fit();
  draw();
  document.body.setAttribute("data-ready", "1");
})();
</script>
</body>
</html>
)PAGE";

}  // namespace

std::string render_html(const Replay& replay) {
  std::string data = replay_json(replay).dump();
  // Inside <script>, "</" could close the block early: JSON allows "<\/" for it.
  for (size_t p = data.find("</"); p != std::string::npos; p = data.find("</", p + 3))
    data.replace(p, 2, "<\\/");
  // Both placeholders are found in the template, so neither value is searched for the other.
  const std::string page = kPage;
  const size_t title = page.find("%TITLE%"), body = page.find("%DATA%");
  return page.substr(0, title) + html_escape(replay.title) +
         page.substr(title + 7, body - title - 7) + data + page.substr(body + 6);
}

}  // namespace mapfbench
