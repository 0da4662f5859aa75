// The instructor's station page: the run's state as it streams from the simulator, its map and
// feeds, and the instructor's commands. Served by `rcvsim --station`; see docs/station-api.md.
"use strict";

const token = new URLSearchParams(location.search).get("token") || "";
const hash = new URLSearchParams(location.hash.slice(1));
const status = document.getElementById("rcvsim-status");
const errors = [];
window.addEventListener("error", (e) => { errors.push(String(e.message)); mark({ errors: errors.length }); });

let map = null;        // what stands still: the area, obstacles, props, zones, plants
let state = null;      // the latest state
let accepted = 0;      // commands the station took
let acted = false;     // the address's steps (#click=..., #do=...) have started
let scripting = false; // they are being taken: a button asks for no confirmation then

function mark(values) {
  for (const [key, value] of Object.entries(values)) status.dataset[key] = String(value);
}
mark({ errors: 0, accepted: 0, states: 0 });

function api(path, options = {}) {
  const headers = Object.assign({}, options.headers || {});
  if (token) headers.Authorization = "Bearer " + token;
  return fetch(path, Object.assign({}, options, { headers, cache: "no-store" }));
}

// ---- what the run sends ----

async function loadMap() {
  for (;;) {
    try {
      const answer = await api("/api/map");
      if (answer.ok) { map = await answer.json(); break; }
    } catch (e) { /* the run is starting; try again */ }
    await new Promise((r) => setTimeout(r, 500));
  }
  document.getElementById("title").textContent = map.scenario || "rcvsim station";
  // the canvas takes the area's shape, so the map fills it
  const canvas = document.getElementById("map");
  const [x0, y0] = map.area.min, [x1, y1] = map.area.max;
  canvas.height = Math.round(canvas.width * Math.min(1.5, Math.max(0.4, (y1 - y0) / (x1 - x0))));
  const select = document.getElementById("camera");
  const thumbs = document.getElementById("thumbs");
  // the cameras arrive side by side in one picture; their names under it, in the same order
  for (const name of map.cameras || []) {
    select.add(new Option(name, name));
    const caption = document.createElement("span");
    caption.dataset.camera = name;
    caption.textContent = name;
    thumbs.appendChild(caption);
  }
  if (state) drawMap();
}

// server-sent events over fetch, so that the token goes as a header; again a second after a
// dropped stream. With #poll in the address the page asks for the state five times a second
// instead (a headless browser's virtual clock stands still while a stream is open).
async function follow() {
  if (hash.has("poll")) {
    for (;;) {
      try {
        const answer = await api("/api/state");
        if (answer.ok) take(await answer.json());
      } catch (e) { /* the run ended or is busy */ }
      await new Promise((r) => setTimeout(r, 200));
    }
  }
  for (;;) {
    try {
      const answer = await api("/api/stream");
      if (!answer.ok) throw new Error(`stream: ${answer.status}`);
      const reader = answer.body.getReader();
      const decoder = new TextDecoder();
      let buffered = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buffered += decoder.decode(value, { stream: true });
        let end;
        while ((end = buffered.indexOf("\n\n")) >= 0) {
          const event = buffered.slice(0, end);
          buffered = buffered.slice(end + 2);
          if (event.startsWith("data: ")) take(JSON.parse(event.slice(6)));
        }
      }
    } catch (e) { /* reconnect below */ }
    document.getElementById("phase").textContent = "reconnecting";
    await new Promise((r) => setTimeout(r, 1000));
  }
}

function take(next) {
  // the launcher's next exercise is another scenario on the same address: its own map
  if (map && next.scenario && next.scenario !== map.scenario) {
    map = null;
    document.getElementById("camera").replaceChildren();
    document.getElementById("thumbs").replaceChildren();
    loadMap();
  }
  state = next;
  mark({ states: Number(status.dataset.states) + 1 });
  show();
  if (map) drawMap();
  refreshFeeds();
  if (!acted && (hash.has("click") || hash.has("do"))) {
    acted = true;
    act();
  }
}

// Steps an address may carry, for scripted sessions and tests: #click=ID,ID clicks buttons;
// #do=fill:ID:TEXT,click:ID,... fills fields and clicks, a third of a second apart, as a
// person would. They run once, after the first state.
async function act() {
  const steps = hash.has("do") ? hash.get("do").split(",")
                               : hash.get("click").split(",").map((id) => "click:" + id);
  scripting = true;
  for (const step of steps) {
    const [verb, id, ...rest] = step.split(":");
    const element = document.getElementById(id);
    if (verb === "fill") element.value = rest.join(":");
    if (verb === "click") element.click();
    await new Promise((r) => setTimeout(r, 300));
  }
  scripting = false;
  mark({ acted: steps.length });
}

// ---- the page ----

function clock(seconds) {
  const s = Math.max(0, Math.floor(seconds));
  return `${String(Math.floor(s / 60)).padStart(2, "0")}:${String(s % 60).padStart(2, "0")}`;
}

function text(id, value) { document.getElementById(id).textContent = value; }

function show() {
  const s = state;
  text("who", `${s.trainee || "no trainee"} · ${s.exercise} · attempt ${s.attempt}`);
  const phase = document.getElementById("phase");
  phase.textContent = s.phase === "ended" ? s.result : s.phase;
  phase.className = "badge " + s.phase;
  text("clock", clock(s.time_s));
  text("left", s.time_left_s == null ? "" : `(${clock(s.time_left_s)} left)`);
  text("score", `score ${s.score}`);
  text("speed", `${s.speed_kmh.toFixed(1)} km/h`);
  text("gear", s.gear + (s.handbrake ? ", handbrake" : ""));
  text("tilt", `roll ${s.pose.roll_deg}°, pitch ${s.pose.pitch_deg}°`);
  const link = s.link;
  text("link", link.kind === "off" ? "wired (off)"
    : !link.connected ? "LOST" + (link.failsafe ? ", failsafe" : "")
    : `${Math.round(100 * link.quality)} %` + (link.failsafe ? ", failsafe" : ""));
  const objectives = document.getElementById("objectives");
  objectives.replaceChildren(...s.objectives.map((o) => {
    const li = document.createElement("li");
    li.className = o.state;
    li.textContent = `${o.description} — ${o.state}` + (o.progress > 0 && o.progress < 1 ? ` (${Math.round(100 * o.progress)} %)` : "");
    return li;
  }));
  text("score-line", `total ${s.score}`);
  document.getElementById("criteria").replaceChildren(...s.criteria.map((c) => {
    const li = document.createElement("li");
    li.textContent = `${c.score} — ${c.why}`;
    return li;
  }));
  const events = document.getElementById("events");
  events.replaceChildren(...s.events.slice().reverse().map((e) => {
    const li = document.createElement("li");
    li.className = e.source;
    li.textContent = `${e.time_s.toFixed(2)} s  ${e.source}: ${e.text}`;
    return li;
  }));
  for (const caption of document.querySelectorAll("#thumbs span"))
    caption.textContent = caption.dataset.camera + (caption.dataset.camera === s.main_view ? " (on the main view)" : "");
  for (const button of document.querySelectorAll("#controls button")) button.disabled = !s.takes_commands || s.phase === "ended";
  mark({ time: s.time_s, phase: s.phase, objectives: s.objectives.length, failsafe: link.failsafe,
         connected: link.connected, speed: s.speed_kmh, events: s.events.length });
}

function drawMap() {
  const canvas = document.getElementById("map");
  const g = canvas.getContext("2d");
  const [x0, y0] = map.area.min, [x1, y1] = map.area.max;
  const scale = Math.min(canvas.width / (x1 - x0), canvas.height / (y1 - y0));
  // north up: y grows upwards on the ground, downwards on the canvas
  const px = (x) => (x - x0) * scale, py = (y) => canvas.height - (y - y0) * scale;
  g.fillStyle = "#34402f";
  g.fillRect(0, 0, canvas.width, canvas.height);
  const box = (at, size, headingDeg, fill) => {
    g.save();
    g.translate(px(at[0]), py(at[1]));
    g.rotate(-headingDeg * Math.PI / 180);
    g.fillStyle = fill;
    g.fillRect(-size[0] * scale / 2, -size[1] * scale / 2, size[0] * scale, size[1] * scale);
    g.restore();
  };
  for (const z of map.zones) {
    g.beginPath();
    z.outline.forEach(([x, y], i) => (i ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y))));
    g.closePath();
    g.strokeStyle = z.no_go ? "#e05050" : "#5fd35f";
    g.lineWidth = 2;
    if (z.no_go) { g.fillStyle = "rgba(224,80,80,0.25)"; g.fill(); }
    g.stroke();
  }
  g.fillStyle = "#20301c";
  for (const p of map.plants) g.fillRect(px(p.at[0]) - 1.5, py(p.at[1]) - 1.5, 3, 3);
  for (const o of map.obstacles) box(o.at, o.size, o.heading_deg, "#8a8f96");
  const sizes = Object.fromEntries(map.props.map((p) => [p.name, p.size]));
  for (const p of state.props)
    if (p.state !== "lost" && p.state !== "carried")
      box(p.at, sizes[p.name] || [1, 1], p.heading_deg, p.state === "broken" ? "#6b5236" : "#c08a50");
  if (map.link_station) {
    g.fillStyle = "#ffffff";
    g.fillText("⌖ station", px(map.link_station[0]), py(map.link_station[1]));
  }
  g.beginPath();
  state.path.forEach(([x, y], i) => (i ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y))));
  g.strokeStyle = "#4ab3ff";
  g.lineWidth = 2;
  g.stroke();
  const [vx, vy] = state.pose.at;
  g.save();
  g.translate(px(vx), py(vy));
  g.rotate(-state.pose.heading_deg * Math.PI / 180);
  const r = Math.max(6, 2.5 * scale);
  g.beginPath();
  g.moveTo(r, 0); g.lineTo(-r * 0.7, r * 0.6); g.lineTo(-r * 0.7, -r * 0.6); g.closePath();
  g.fillStyle = "#ffd24a";
  g.fill();
  g.restore();
  mark({ map: "drawn" });
}

// the feeds as they reach the operator, at most five times a second
let feedsBusy = false, lastFeeds = 0;
async function refreshFeeds() {
  if (feedsBusy || Date.now() - lastFeeds < 200 || !map) return;
  feedsBusy = true;
  lastFeeds = Date.now();
  const load = async (img, name) => {
    try {
      const answer = await api(`/api/feed/${name}.jpg`);
      if (!answer.ok) return;
      const url = URL.createObjectURL(await answer.blob());
      const old = img.src;
      img.src = url;
      if (old.startsWith("blob:")) URL.revokeObjectURL(old);
    } catch (e) { /* the next update tries again */ }
  };
  await load(document.getElementById("main-feed"), "main");
  if ((map.cameras || []).length) await load(document.getElementById("cameras-feed"), "cameras");
  feedsBusy = false;
}
document.getElementById("main-feed").addEventListener("load", (e) => mark({ feed: e.target.naturalWidth }));

// ---- what the instructor does ----

async function send(command) {
  const answerLine = document.getElementById("answer");
  try {
    const answer = await api("/api/command", {
      method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(command) });
    const body = await answer.json();
    answerLine.className = answer.ok ? "" : "bad";
    answerLine.textContent = answer.ok ? `${command.command}: sent` : body.error;
    if (answer.ok) mark({ accepted: ++accepted });
  } catch (e) {
    answerLine.className = "bad";
    answerLine.textContent = "the station does not answer";
  }
}

const seconds = () => Number(document.getElementById("fault-seconds").value);
for (const button of document.querySelectorAll("[data-command]"))
  button.addEventListener("click", () => {
    if (button.dataset.confirm && !scripting && !confirm(button.dataset.confirm)) return;
    send(JSON.parse(button.dataset.command));
  });
for (const button of document.querySelectorAll("[data-fault]"))
  button.addEventListener("click", () => {
    const command = { command: "fault", kind: button.dataset.fault, duration_s: seconds() };
    if (command.kind === "camera_fail") command.camera = document.getElementById("camera").value;
    if (command.kind === "bandwidth") command.bandwidth_kbps = Number(document.getElementById("kbps").value);
    send(command);
  });
for (const button of document.querySelectorAll("[data-vehicle]"))
  button.addEventListener("click", () =>
    send({ command: "vehicle_fault", kind: "track_drive", side: button.dataset.vehicle, duration_s: seconds() }));
document.getElementById("power_cut").addEventListener("click", () =>
  send({ command: "vehicle_fault", kind: "power", fraction: Number(document.getElementById("power").value) / 100,
         duration_s: seconds() }));
const hour = document.getElementById("hour");
hour.addEventListener("input", () => text("hour-text", clock(hour.value * 60)));
document.getElementById("weather").addEventListener("click", () =>
  send({ command: "weather", fog_density: Number(document.getElementById("fog").value), time_of_day_h: Number(hour.value) }));
for (const kind of ["message", "note"]) {
  const input = document.getElementById(`${kind}-text`);
  const go = () => { if (input.value.trim()) { send({ command: kind, text: input.value.trim() }); input.value = ""; } };
  document.getElementById(kind).addEventListener("click", go);
  input.addEventListener("keydown", (e) => { if (e.key === "Enter") go(); });
}

loadMap();
follow();
