// The interactive viewer of `tmprl replay --html`: one self-contained HTML file, its recording
// and its JavaScript inline, nothing fetched (docs/rendering.md, "Replays").
#include <string>

#include "media/replay.hpp"

namespace tmprl::cli {
namespace {

// The page. %TITLE% and %DATA% are filled in; everything else is fixed.
constexpr const char* kPage = R"HTML(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>tmprl replay: %TITLE%</title>
<style>
  body { font-family: "DejaVu Sans", sans-serif; margin: 0; background: #f3f3f0; color: #222; }
  #bar { padding: 8px 12px; display: flex; gap: 12px; align-items: center; flex-wrap: wrap; }
  #time { flex: 1; min-width: 300px; }
  #clock, #action { font-variant-numeric: tabular-nums; }
  #action { font-weight: bold; }
  canvas { display: block; background: #fff; margin: 0 12px 12px; border: 1px solid #ccc; }
</style>
</head>
<body>
<div id="bar">
  <button id="play" type="button">Play</button>
  <input id="time" type="range" min="0" max="1" step="0.01" value="0" aria-label="episode time">
  <label>speed <select id="speed">
    <option value="1">1x</option><option value="2">2x</option><option value="5" selected>5x</option>
    <option value="10">10x</option><option value="30">30x</option></select></label>
  <label><input id="show-scan" type="checkbox" checked> lidar rays</label>
  <label><input id="show-path" type="checkbox" checked> path</label>
  <span id="clock"></span>
  <span id="action"></span>
</div>
<canvas id="view" width="1200" height="720"></canvas>
<div id="robot" hidden></div>
<script id="recording" type="application/json">%DATA%</script>
<script>
(function () {
  "use strict";
  const rec = JSON.parse(document.getElementById("recording").textContent);
  const head = rec.header, frames = rec.frames, scans = rec.scans, paths = rec.paths;
  const duration = Math.max(frames[frames.length - 1].t, rec.end.sim_time || 0);
  const canvas = document.getElementById("view"), g = canvas.getContext("2d");
  const slider = document.getElementById("time"), speed = document.getElementById("speed");
  const showScan = document.getElementById("show-scan"), showPath = document.getElementById("show-path");
  const robotEl = document.getElementById("robot");
  slider.max = String(duration);

  // World to canvas: the walls' and regions' bounds, fitted with a margin, y up.
  let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  const grow = (x, y) => { lo = [Math.min(lo[0], x), Math.min(lo[1], y)]; hi = [Math.max(hi[0], x), Math.max(hi[1], y)]; };
  head.walls.forEach(w => {
    const c = Math.cos(w[4]), s = Math.sin(w[4]);
    [[-1, -1], [1, -1], [1, 1], [-1, 1]].forEach(k =>
      grow(w[0] + c * k[0] * w[2] - s * k[1] * w[3], w[1] + s * k[0] * w[2] + c * k[1] * w[3]));
  });
  const cylinders = head.cylinders || [];  // [x, y, radius] obstacles
  cylinders.forEach(c => { grow(c[0] - c[2], c[1] - c[2]); grow(c[0] + c[2], c[1] + c[2]); });
  head.regions.forEach(r => r.polygon.forEach(p => grow(p[0], p[1])));
  frames.forEach(f => grow(f.pose[0], f.pose[1]));
  const margin = 20;
  const scale = Math.min((canvas.width - 2 * margin) / (hi[0] - lo[0]), (canvas.height - 2 * margin) / (hi[1] - lo[1]));
  const px = x => margin + (x - lo[0]) * scale;
  const py = y => canvas.height - margin - (y - lo[1]) * scale;

  // The last record at or before t (records are in time order).
  function lastAt(list, t) {
    let a = 0, b = list.length - 1, found = -1;
    while (a <= b) { const m = (a + b) >> 1; if (list[m].t <= t) { found = m; a = m + 1; } else b = m - 1; }
    return found;
  }
  // The robot at t: a recorded frame exactly, or between two, linearly (yaw the short way).
  function poseAt(t) {
    const i = Math.max(0, lastAt(frames, t));
    const f = frames[i], n = frames[i + 1];
    if (!n || f.t === t || n.t === f.t) return { pose: f.pose, frame: f };
    const s = (t - f.t) / (n.t - f.t);
    let dyaw = n.pose[2] - f.pose[2];
    dyaw = Math.atan2(Math.sin(dyaw), Math.cos(dyaw));
    return { pose: [f.pose[0] + s * (n.pose[0] - f.pose[0]), f.pose[1] + s * (n.pose[1] - f.pose[1]), f.pose[2] + s * dyaw], frame: f };
  }
  function box(cx, cy, hl, hw, yaw) {
    const c = Math.cos(yaw), s = Math.sin(yaw);
    g.beginPath();
    [[-hl, -hw], [hl, -hw], [hl, hw], [-hl, hw]].forEach((k, i) => {
      const x = px(cx + c * k[0] - s * k[1]), y = py(cy + s * k[0] + c * k[1]);
      if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
    });
    g.closePath();
  }
  function clock(seconds) {
    const s = Math.floor(((seconds % 86400) + 86400) % 86400);
    const two = v => String(v).padStart(2, "0");
    return two(Math.floor(s / 3600)) + ":" + two(Math.floor(s / 60) % 60) + ":" + two(s % 60);
  }

  function draw(t) {
    t = Math.min(Math.max(t, 0), duration);
    const { pose, frame } = poseAt(t);
    g.clearRect(0, 0, canvas.width, canvas.height);
    g.font = "12px DejaVu Sans, sans-serif";
    head.regions.forEach(r => {
      g.beginPath();
      r.polygon.forEach((p, i) => { if (i === 0) g.moveTo(px(p[0]), py(p[1])); else g.lineTo(px(p[0]), py(p[1])); });
      g.closePath();
      g.fillStyle = "rgba(120, 160, 200, 0.08)"; g.fill();
      g.strokeStyle = "rgba(80, 110, 150, 0.35)"; g.lineWidth = 1; g.stroke();
      let cx = 0, cy = 0; r.polygon.forEach(p => { cx += p[0]; cy += p[1]; });
      g.fillStyle = "#5a6f8a"; g.fillText(r.name, px(cx / r.polygon.length) - 20, py(cy / r.polygon.length));
    });
    g.fillStyle = "#3c3c3c";
    head.walls.forEach(w => { box(w[0], w[1], w[2], w[3], w[4]); g.fill(); });
    cylinders.forEach(c => { g.beginPath(); g.arc(px(c[0]), py(c[1]), c[2] * scale, 0, 2 * Math.PI); g.fill(); });
    head.doors.forEach((d, i) => {
      const open = frame.doors && frame.doors[i] === 1;
      const a = d.leaf && frame.leaves ? frame.leaves[i] : 0;
      if (d.leaf && a > 1e-3) {  // a hinged leaf off its frame, at its angle
        const ux = Math.cos(d.yaw), uy = Math.sin(d.yaw), e = d.leaf.hinge_end === 0 ? 1 : -1;
        const hx = d.center[0] - e * ux * d.width / 2, hy = d.center[1] - e * uy * d.width / 2;
        const yaw = Math.atan2(e * uy, e * ux) + e * d.leaf.toward * a;
        box(d.center[0], d.center[1], d.width / 2, Math.max(d.thickness, 0.05) / 2, d.yaw);
        g.setLineDash([4, 3]); g.strokeStyle = "#2e8b57"; g.lineWidth = 1.5; g.stroke(); g.setLineDash([]);
        box(hx + Math.cos(yaw) * d.width / 2, hy + Math.sin(yaw) * d.width / 2, d.width / 2,
            Math.max(d.thickness, 0.05) / 2, yaw);
        g.fillStyle = open ? "#2e8b57" : "#e69500"; g.fill();
        return;
      }
      box(d.center[0], d.center[1], d.width / 2, Math.max(d.thickness, 0.05) / 2, d.yaw);
      if (open) { g.setLineDash([4, 3]); g.strokeStyle = "#2e8b57"; g.lineWidth = 1.5; g.stroke(); g.setLineDash([]); }
      else { g.fillStyle = "#b5651d"; g.fill(); }
    });
    const p = paths[Math.max(0, lastAt(paths, t))];
    if (showPath.checked && p && p.path.length > 1) {
      g.beginPath();
      p.path.forEach((q, i) => { if (i === 0) g.moveTo(px(q[0]), py(q[1])); else g.lineTo(px(q[0]), py(q[1])); });
      g.strokeStyle = "#1f77b4"; g.lineWidth = 2; g.stroke();
    }
    const si = lastAt(scans, t);
    if (showScan.checked && si >= 0) {
      const sc = scans[si], o = sc.from, lidar = head.lidar;
      g.strokeStyle = "rgba(220, 40, 40, 0.25)"; g.lineWidth = 1;
      g.beginPath();
      sc.scan.forEach((r, k) => {
        if (r >= lidar.range_max) return;
        const a = o[2] + lidar.angle_min + k * lidar.angle_increment;
        g.moveTo(px(o[0]), py(o[1])); g.lineTo(px(o[0] + r * Math.cos(a)), py(o[1] + r * Math.sin(a)));
      });
      g.stroke();
    }
    (frame.people || []).forEach(q => {
      g.beginPath(); g.arc(px(q[0]), py(q[1]), (head.person_radius || 0.25) * scale, 0, 2 * Math.PI);
      g.fillStyle = "rgba(40, 40, 160, 0.85)"; g.fill();
    });
    // A fleet's other robots (robots 1, 2, ...), each in its colour, at the frame's poses.
    const fleetColours = ["#ff7f0e", "#1f77b4", "#9467bd", "#17becf", "#8c564b", "#e377c2"];
    (frame.others || []).forEach((o, k) => {
      const r = ((head.fleet || [])[k + 1] || head.robot).radius * scale;
      g.beginPath(); g.arc(px(o[0]), py(o[1]), r, 0, 2 * Math.PI);
      g.fillStyle = fleetColours[(k + 1) % fleetColours.length]; g.fill();
      g.strokeStyle = "#333"; g.lineWidth = 1.5; g.stroke();
      g.beginPath(); g.moveTo(px(o[0]), py(o[1]));
      g.lineTo(px(o[0]) + r * Math.cos(o[2]), py(o[1]) - r * Math.sin(o[2])); g.stroke();
    });
    const rx = px(pose[0]), ry = py(pose[1]), rr = head.robot.radius * scale;
    g.beginPath(); g.arc(rx, ry, rr, 0, 2 * Math.PI);
    g.fillStyle = "#ff7f0e"; g.fill(); g.strokeStyle = "#7a3a00"; g.lineWidth = 1.5; g.stroke();
    g.beginPath(); g.moveTo(rx, ry); g.lineTo(rx + rr * Math.cos(pose[2]), ry - rr * Math.sin(pose[2])); g.stroke();
    document.getElementById("clock").textContent =
      "t = " + t.toFixed(2) + " s of " + duration.toFixed(2) + " s, " + clock(head.time_of_day + t);
    document.getElementById("action").textContent = frame.action || "";
    // What was drawn, for tests and scripts: the robot's world pose and its canvas position.
    robotEl.dataset.t = String(t);
    robotEl.dataset.x = String(pose[0]); robotEl.dataset.y = String(pose[1]); robotEl.dataset.yaw = String(pose[2]);
    robotEl.dataset.px = String(rx); robotEl.dataset.py = String(ry); robotEl.dataset.pr = String(rr);
  }

  let playing = false, last = null;
  function step(now) {
    if (!playing) return;
    if (last !== null) {
      const t = Math.min(duration, Number(slider.value) + (now - last) / 1000 * Number(speed.value));
      slider.value = String(t); draw(t);
      if (t >= duration) { playing = false; document.getElementById("play").textContent = "Play"; }
    }
    last = now;
    requestAnimationFrame(step);
  }
  document.getElementById("play").addEventListener("click", () => {
    playing = !playing; last = null;
    document.getElementById("play").textContent = playing ? "Pause" : "Play";
    if (playing) { if (Number(slider.value) >= duration) slider.value = "0"; requestAnimationFrame(step); }
  });
  slider.addEventListener("input", () => draw(Number(slider.value)));
  [showScan, showPath].forEach(c => c.addEventListener("change", () => draw(Number(slider.value))));
  window.tmprlReplay = { duration: duration, seek: t => { slider.value = String(t); draw(Number(slider.value)); },
                         toCanvas: (x, y) => [px(x), py(y)] };
  draw(0);
})();
</script>
</body>
</html>
)HTML";

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string replayHtml(const Recording& r) {
  const nlohmann::json data = learning::recordingJson(r);
  // Inside <script>, "</" could end the element: written as "<\/", which JSON reads back the same.
  const std::string json = replaceAll(data.dump(), "</", "<\\/");
  std::string page = kPage;
  page = replaceAll(page, "%TITLE%",
                    htmlEscape(r.header.title.empty() ? std::string("recording") : r.header.title));
  const std::size_t at = page.find("%DATA%");
  page.replace(at, 6, json);
  return page;
}

}  // namespace tmprl::cli
