"use strict";
// The inspector's page: it follows the server's stream of steps, and asks for an older step
// when the scrubber moves. Controls carry the session's token (the server refuses them
// otherwise, so no other page can drive the mind).
const TOKEN = document.querySelector('meta[name="triune-token"]').content;
const SVG = "http://www.w3.org/2000/svg";
let latest = null;     // the last message of the stream: {status, step, mind}
let scrubbing = null;  // the step shown when not live

function text(value) {
  return value === undefined ? "—" : JSON.stringify(value);
}

function cell(row, content, className) {
  const td = document.createElement("td");
  td.textContent = content;
  if (className) td.className = className;
  row.appendChild(td);
}

function drawGraph(mind, outcomes) {
  const svg = document.getElementById("graph");
  const width = svg.clientWidth || 600;
  const codelets = mind.codelets, memories = mind.memories;
  const y = (i, n) => 20 + (i + 0.5) * (440 / Math.max(n, 1));
  const where = {};
  memories.forEach((m, i) => { where[m.name] = [width * 0.72, y(i, memories.length)]; });
  const nodes = [];
  codelets.forEach((c, i) => {
    const [cx, cy] = [width * 0.25, y(i, codelets.length)];
    for (const m of [...c.inputs, ...c.outputs]) {
      const target = where[m.name];
      if (!target) continue;
      const path = document.createElementNS(SVG, "line");
      path.setAttribute("class", "edge");
      path.setAttribute("x1", cx); path.setAttribute("y1", cy);
      path.setAttribute("x2", target[0]); path.setAttribute("y2", target[1]);
      nodes.push(path);
    }
    const dot = document.createElementNS(SVG, "circle");
    dot.setAttribute("class", "codelet" + (outcomes[c.name] === "ran" ? " ran" : ""));
    dot.setAttribute("cx", cx); dot.setAttribute("cy", cy); dot.setAttribute("r", 9);
    dot.dataset.codelet = c.name;
    const label = document.createElementNS(SVG, "text");
    label.setAttribute("x", cx - 14); label.setAttribute("y", cy + 4);
    label.setAttribute("text-anchor", "end");
    label.textContent = c.name;
    nodes.push(dot, label);
  });
  memories.forEach(m => {
    const [x, yy] = where[m.name];
    const box = document.createElementNS(SVG, "rect");
    box.setAttribute("class", "memory");
    box.setAttribute("x", x - 8); box.setAttribute("y", yy - 8);
    box.setAttribute("width", 16); box.setAttribute("height", 16);
    const label = document.createElementNS(SVG, "text");
    label.setAttribute("x", x + 14); label.setAttribute("y", yy + 4);
    label.textContent = m.name;
    nodes.push(box, label);
  });
  svg.replaceChildren(...nodes);
}

function show(mind, step, values) {
  const outcomes = step ? step.outcomes : {};
  drawGraph(mind, outcomes);
  const activations = step && step.activations ? step.activations : {};
  document.querySelector("#codelets tbody").replaceChildren(...mind.codelets.map(c => {
    const row = document.createElement("tr");
    const outcome = outcomes[c.name] || "no turn";
    row.className = outcome === "ran" ? "ran" : outcome.startsWith("failed") ? "failed" : "";
    row.dataset.codelet = c.name;
    const [activation, threshold] = activations[c.name] || [c.activation, c.threshold];
    cell(row, c.name); cell(row, c.group || "—");
    cell(row, activation.toFixed(3)); cell(row, threshold.toFixed(3)); cell(row, outcome);
    return row;
  }));
  document.querySelector("#memories tbody").replaceChildren(...mind.memories.map(m => {
    const row = document.createElement("tr");
    row.dataset.memory = m.name;
    const known = values ? values[m.name] : undefined;
    const value = values ? (known ? known.value : undefined) : m.I;
    const version = values ? (known ? known.version : "—") : m.version;
    const writer = values ? (known ? known.writer : "—") : "";
    cell(row, m.name); cell(row, text(value), "value");
    cell(row, String(version)); cell(row, writer || "—"); cell(row, String(m.evaluation));
    return row;
  }));
  const spot = step && step.spotlights.length ? step.spotlights[step.spotlights.length - 1] : null;
  document.getElementById("spotlight").textContent = spot
    ? `Spotlight: [${spot.coalition.join(", ")}] at ${spot.activation.toFixed(3)}; ` +
      `broadcast ${spot.contents.join(", ") || "nothing"}`
    : "No broadcast yet.";
}

function showStatus(status) {
  document.getElementById("step").textContent = status.step;
  document.getElementById("state").textContent = status.running ? "running" : "paused";
  const scrubber = document.getElementById("scrubber");
  if (status.first_kept !== null) {
    scrubber.min = status.recorded ? 1 : status.first_kept;
    scrubber.max = status.last_kept;
    if (scrubbing === null) scrubber.value = status.last_kept;
  }
}

function onMessage(message) {
  latest = message;
  showStatus(message.status);
  if (scrubbing === null) show(message.mind, message.step, null);
}

async function post(path) {
  const answer = await fetch(path, { method: "POST", headers: { "X-Triune-Token": TOKEN } });
  const body = await answer.json();
  if (!answer.ok) document.getElementById("error").textContent = body.error;
  else showStatus(body);
}

async function showStep(step) {
  const answer = await fetch(`/steps/${step}`);
  const body = await answer.json();
  if (!answer.ok) { document.getElementById("error").textContent = body.error; return; }
  scrubbing = step;
  document.getElementById("shown").textContent = `step ${step}`;
  show(latest ? latest.mind : { codelets: [], memories: [] }, body, body.values);
}

function goLive() {
  scrubbing = null;
  document.getElementById("shown").textContent = "live";
  if (latest) onMessage(latest);
}

document.getElementById("run").addEventListener("click", () => post("/control/run"));
document.getElementById("pause").addEventListener("click", () => post("/control/pause"));
document.getElementById("one").addEventListener("click", () => post("/control/step"));
document.getElementById("speed").addEventListener("change", e => post(`/speed/${e.target.value}`));
document.getElementById("scrubber").addEventListener("input", e => showStep(e.target.value));
document.getElementById("live").addEventListener("click", goLive);

fetch("/mind").then(r => r.json()).then(mind => {
  if (!latest) show(mind, null, null);
});
fetch("/status").then(r => r.json()).then(showStatus);
new EventSource("/events").onmessage = e => onMessage(JSON.parse(e.data));
