"use strict";
// The mind as a graph, laid out by the server (GET /graph: Graphviz's dot when it is
// installed, two columns otherwise): the codelets in boxes inside their group's box, whose
// header folds the group into one node (a click, or Enter), and the memories in boxes of their
// own; an edge is a read (dashed) or a write (solid). Only what is in view is in the page:
// scrolling draws the rest, so that a mind of any size costs the page the same.
const MARGIN = 200;  // px drawn beyond each side of the view
const graph = {
  layout: null, folded: new Set(), ran: new Set(), asked: 0, due: false, view: null,
  dots: {}, groupDots: {}, members: {},  // members: each group's codelets, by its key
};

// keep: {key, offset}: a group whose header stays where it was in the view (it was folded).
async function drawGraph(keep = null) {
  const ask = ++graph.asked;
  const query = [...graph.folded].map(key => `fold=${encodeURIComponent(key)}`).join("&");
  const answer = await fetch(query ? `/graph?${query}` : "/graph");
  if (!answer.ok || ask !== graph.asked) return;
  const first = graph.layout === null;
  graph.layout = await answer.json();
  graph.members = {};  // worked out once a layout, not at every frame that lights the nodes
  for (const c of structure.codelets) (graph.members[c.group || ""] = graph.members[c.group || ""] || []).push(c.name);
  const svg = document.getElementById("graph");
  svg.style.width = `${graph.layout.width}px`;
  svg.style.height = `${graph.layout.height}px`;
  svg.dataset.by = graph.layout.by;
  svg.dataset.nodes = String(graph.layout.nodes.length);
  if (graph.layout.why) svg.dataset.why = graph.layout.why;
  const box = svg.parentElement;
  const kept = keep && graph.layout.groups.find(g => g.key === keep.key);
  if (kept) box.scrollTop = Math.max(0, kept.box[1] - keep.offset);
  else if (first && graph.layout.groups.length) {  // the codelets in view, however many memories
    const top = Math.min(...graph.layout.groups.map(g => g.box[1]));
    box.scrollTop = Math.max(0, top - 10);
  }
  graph.view = null;
  drawInView();
}

function scheduleGraph() {
  if (graph.due) return;
  graph.due = true;
  requestAnimationFrame(() => { graph.due = false; drawInView(); });
}

function overlaps(box, view) {
  return box[0] <= view[2] && box[0] + box[2] >= view[0] && box[1] <= view[3] && box[1] + box[3] >= view[1];
}

function label(spec, cls) {
  const attributes = { x: spec.x, y: spec.y, "text-anchor": spec.anchor };
  if (spec.width) Object.assign(attributes, { textLength: spec.width, lengthAdjust: "spacingAndGlyphs" });
  if (cls) attributes.class = cls;
  return svgElement("text", attributes, spec.text);
}

// Draw the groups, edges and nodes that lie in the view (and MARGIN around it).
function drawInView() {
  const layout = graph.layout;
  if (!layout) return;
  const frame = document.getElementById("graph").parentElement;
  const view = [frame.scrollLeft - MARGIN, frame.scrollTop - MARGIN,
    frame.scrollLeft + frame.clientWidth + MARGIN, frame.scrollTop + frame.clientHeight + MARGIN];
  const at = view.map(Math.round).join();
  if (at === graph.view) return;
  graph.view = at;
  const focused = document.activeElement && document.activeElement.dataset
    ? document.activeElement.dataset.group : undefined;
  const clusters = [], edges = [], nodes = [];
  for (const g of layout.groups) {
    if (!overlaps(g.box, view)) continue;
    const [x, y, width, height] = g.box;
    clusters.push(svgElement("rect", { class: "cluster", x, y, width, height }));
    const header = label(g.label, "group-header");
    Object.assign(header.dataset, { group: g.key });
    header.setAttribute("tabindex", "0");
    header.setAttribute("role", "button");
    header.setAttribute("aria-expanded", String(!g.folded));
    header.addEventListener("click", () => fold(g.key));
    header.addEventListener("keydown", e => {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); fold(g.key); }
    });
    clusters.push(header);
  }
  for (const e of layout.edges) {
    if (!overlaps(e.box, view)) continue;
    const path = svgElement("path", { class: `edge ${e.kind}`, d: e.d });
    if (e.codelet !== null) path.dataset.codelet = e.codelet;
    if (e.group !== null) path.dataset.group = e.group;
    path.dataset.memory = e.memory;
    edges.push(path);
  }
  graph.dots = {};
  graph.groupDots = {};
  for (const n of layout.nodes) {
    if (!overlaps(n.box, view)) continue;
    const [x, y, width, height] = n.box;
    const cls = n.kind === "group" ? "codelet group" : n.kind;
    const rect = svgElement("rect", { class: cls, x, y, width, height, rx: n.kind === "memory" ? 0 : 4 });
    if (n.kind === "codelet") { rect.dataset.codelet = n.name; graph.dots[n.name] = rect; }
    if (n.kind === "group") { rect.dataset.group = n.name; graph.groupDots[n.name] = rect; }
    if (n.kind === "memory") rect.dataset.memory = n.name;
    nodes.push(rect, label(n.label));
  }
  document.getElementById("graph").replaceChildren(arrowhead(), ...clusters, ...edges, ...nodes);
  lightCodelets(graph.ran);
  if (focused !== undefined) {  // the header that had the keyboard keeps it
    const header = document.querySelector(`#graph text.group-header[data-group="${CSS.escape(focused)}"]`);
    if (header) header.focus();
  }
}

// The arrowhead at the end of every edge: from the memory read, to the memory written.
function arrowhead() {
  const defs = svgElement("defs", {});
  const marker = svgElement("marker", { id: "arrow", viewBox: "0 0 10 10", refX: 10, refY: 5,
    markerWidth: 7, markerHeight: 7, orient: "auto-start-reverse" });
  marker.appendChild(svgElement("path", { d: "M0,0 L10,5 L0,10 z", class: "arrowhead" }));
  defs.appendChild(marker);
  return defs;
}

function fold(key) {
  const group = graph.layout.groups.find(g => g.key === key);
  const offset = group.box[1] - document.getElementById("graph").parentElement.scrollTop;
  if (graph.folded.has(key)) graph.folded.delete(key); else graph.folded.add(key);
  drawGraph({ key, offset });
}

// Light the codelets that ran in the step shown (a folded group: if any of its codelets did).
function lightCodelets(ran) {
  graph.ran = ran;
  for (const [name, rect] of Object.entries(graph.dots)) {
    const cls = ran.has(name) ? "codelet ran" : "codelet";
    if (rect.getAttribute("class") !== cls) rect.setAttribute("class", cls);
  }
  for (const [key, rect] of Object.entries(graph.groupDots)) {
    const cls = (graph.members[key] || []).some(name => ran.has(name)) ? "codelet group ran" : "codelet group";
    if (rect.getAttribute("class") !== cls) rect.setAttribute("class", cls);
  }
}

document.getElementById("graph").parentElement.addEventListener("scroll", scheduleGraph, { passive: true });
window.addEventListener("resize", scheduleGraph);
