"use strict";
// What happened in the step shown: every turn in the order taken, each with the writes it
// made (old → new), and the step's data to download as JSON or CSV.

// The step shown and the values before it, for the list and the downloads.
const shownStep = { step: null, before: null };

// codelets: the mind's codelet names in turn order; step: a /steps/{t} answer; before: every
// memory's {value, version, writer} at the end of the step before (null: not known); live:
// the step is the latest.
function listChanges(codelets, step, before, live = false) {
  shownStep.step = step;
  shownStep.before = before;
  const list = document.getElementById("change-list");
  const items = [];
  const byWriter = {};
  for (const [memory, write] of Object.entries(step.writes || {})) {
    (byWriter[write.writer] = byWriter[write.writer] || []).push([memory, write]);
  }
  const writesOf = writer => (byWriter[writer] || []).map(([memory, write]) => {
    const old = before && before[memory] ? text(before[memory].value) : "?";
    const li = document.createElement("li");
    li.className = "write";
    li.dataset.memory = memory;
    li.textContent = `${memory}: ${old} → ${text(write.value)} (version ${write.version})`;
    return li;
  });
  for (const name of codelets) {
    const outcome = (step.outcomes || {})[name];
    if (outcome === undefined) continue;
    const li = document.createElement("li");
    li.dataset.codelet = name;
    li.textContent = `${name}: ${outcome}`;
    const writes = writesOf(name);
    if (writes.length) {
      const nested = document.createElement("ul");
      nested.replaceChildren(...writes);
      li.appendChild(nested);
    }
    items.push(li);
  }
  const outside = [...writesOf(null), ...writesOf(undefined)];
  if (outside.length) {
    const li = document.createElement("li");
    li.textContent = "outside any turn";
    const nested = document.createElement("ul");
    nested.replaceChildren(...outside);
    li.appendChild(nested);
    items.push(li);
  }
  list.replaceChildren(...items);
  const caption = document.getElementById("changes-caption");
  caption.textContent = (live ? "Latest: " : "") + (items.length
    ? `Step ${step.step}: ${Object.keys(step.outcomes || {}).length} turns, ` +
      `${Object.keys(step.writes || {}).length} memories written, in the order taken`
    : `Step ${step.step}: no turn was recorded`);
  caption.dataset.step = String(step.step);
  for (const button of document.querySelectorAll("#export button")) button.disabled = false;
}

// While the mind runs live: no list, and a caption that says when there is one.
function runningChanges() {
  const caption = document.getElementById("changes-caption");
  const running = "Running: the latest step is listed when the mind pauses.";
  if (caption.textContent === running) return;
  clearChanges();
  caption.textContent = running;
}

function clearChanges() {
  shownStep.step = null;
  delete document.getElementById("changes-caption").dataset.step;
  document.getElementById("change-list").replaceChildren();
  document.getElementById("changes-caption").textContent =
    "Live: the latest step is listed once the mind has run one.";
  for (const button of document.querySelectorAll("#export button")) button.disabled = true;
}

// A file the browser saves: `name`, holding `content` of type `type`.
function download(name, content, type) {
  const link = document.createElement("a");
  link.href = URL.createObjectURL(new Blob([content], { type }));
  link.download = name;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
function csvField(value) {
  const s = value === null || value === undefined ? "" : typeof value === "string" ? value : JSON.stringify(value);
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

function csv(rows) {
  return rows.map(row => row.map(csvField).join(",")).join("\n") + "\n";
}

function exportStep(format) {
  const step = shownStep.step;
  if (!step) return;
  if (format === "json") {
    download(`step-${step.step}.json`, JSON.stringify({ ...step, before: shownStep.before }, null, 2),
             "application/json");
    return;
  }
  const rows = [["memory", "value", "version", "writer", "written in this step"]];
  for (const [memory, v] of Object.entries(step.values || {})) {
    rows.push([memory, v.value, v.version, v.writer, memory in (step.writes || {})]);
  }
  download(`step-${step.step}.csv`, csv(rows), "text/csv");
}

// A chart's series as JSON or CSV: `series` as drawChart takes them.
function exportChart(name, series, format) {
  if (format === "json") {
    download(`${name}.json`, JSON.stringify(series.map(s => ({ label: s.label, steps: s.steps, values: s.values })), null, 2),
             "application/json");
    return;
  }
  const rows = [["series", "step", "value"]];
  for (const s of series) s.steps.forEach((step, i) => rows.push([s.label, step, s.values[i]]));
  download(`${name}.csv`, csv(rows), "text/csv");
}
