"use strict";
// The mind as a graph: the codelets in a column, group by group under a header that folds the
// group into one node (Enter or a click), and the memories in a second column. Every node has
// a row of its own, so no two labels overlap however many there are: the drawing grows and
// its box scrolls. An edge is a read (dashed) or a write (solid).
const ROW = 18;  // px between two rows of the drawing
const graph = { mind: null, folded: new Set(), dots: {}, groupDots: {}, members: {}, ran: new Set() };

function drawGraph(mind) {
  graph.mind = mind;
  const svg = document.getElementById("graph");
  const width = svg.clientWidth || 600;
  const groups = new Map();  // group → its codelets, in the mind's order
  for (const c of mind.codelets) {
    const group = c.group || "no group";
    if (!groups.has(group)) groups.set(group, []);
    groups.get(group).push(c);
  }
  const rows = [];
  for (const [group, members] of groups) {
    rows.push({ group, members });
    if (!graph.folded.has(group)) for (const c of members) rows.push({ group, codelet: c });
  }
  const y = i => 20 + (i + 0.5) * ROW;
  const memoryY = {};
  mind.memories.forEach((m, i) => { memoryY[m.name] = y(i); });
  svg.style.height = `${40 + ROW * Math.max(rows.length, mind.memories.length, 1)}px`;
  const cx = Math.max(160, width * 0.38), mx = width * 0.68;
  const edges = [], nodes = [];
  graph.dots = {};
  graph.groupDots = {};
  graph.members = {};
  const edgesOf = (codelets, from, data) => {
    const seen = new Set();
    for (const c of codelets) {
      for (const [kind, list] of [["read", c.inputs], ["write", c.outputs]]) {
        for (const m of list) {
          if (memoryY[m.name] === undefined || seen.has(`${kind} ${m.name}`)) continue;
          seen.add(`${kind} ${m.name}`);
          const line = svgElement("line", { class: `edge ${kind}`, x1: cx, y1: from, x2: mx, y2: memoryY[m.name] });
          Object.assign(line.dataset, data, { memory: m.name });
          edges.push(line);
        }
      }
    }
  };
  rows.forEach((row, i) => {
    const at = y(i);
    if (row.codelet) {
      const c = row.codelet;
      edgesOf([c], at, { codelet: c.name });
      const dot = svgElement("circle", { class: "codelet", cx, cy: at, r: 6 });
      dot.dataset.codelet = c.name;
      graph.dots[c.name] = dot;
      nodes.push(dot, svgElement("text", { x: cx - 10, y: at + 4, "text-anchor": "end" }, c.name));
      return;
    }
    const folded = graph.folded.has(row.group);
    const header = svgElement("text", { class: "group-header", x: 6, y: at + 4 },
      `${folded ? "▸" : "▾"} ${row.group} (${row.members.length})`);
    header.dataset.group = row.group;
    header.setAttribute("tabindex", "0");
    header.setAttribute("role", "button");
    header.setAttribute("aria-expanded", String(!folded));
    const toggle = () => {
      if (graph.folded.has(row.group)) graph.folded.delete(row.group); else graph.folded.add(row.group);
      drawGraph(graph.mind);
    };
    header.addEventListener("click", toggle);
    header.addEventListener("keydown", e => {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); toggle(); }
    });
    nodes.push(header);
    if (folded) {  // the group as one node, with every read and write of its codelets
      edgesOf(row.members, at, { group: row.group });
      const dot = svgElement("circle", { class: "codelet group", cx, cy: at, r: 8 });
      dot.dataset.group = row.group;
      graph.groupDots[row.group] = dot;
      graph.members[row.group] = row.members.map(c => c.name);
      nodes.push(dot);
    }
  });
  for (const m of mind.memories) {
    const box = svgElement("rect", { class: "memory", x: mx - 6, y: memoryY[m.name] - 6, width: 12, height: 12 });
    box.dataset.memory = m.name;
    nodes.push(box, svgElement("text", { x: mx + 10, y: memoryY[m.name] + 4 }, m.name));
  }
  svg.replaceChildren(...edges, ...nodes);
  lightCodelets(graph.ran);
}

// Light the codelets that ran in the step shown (a folded group: if any of its codelets did).
function lightCodelets(ran) {
  graph.ran = ran;
  for (const [name, dot] of Object.entries(graph.dots)) {
    const cls = ran.has(name) ? "codelet ran" : "codelet";
    if (dot.getAttribute("class") !== cls) dot.setAttribute("class", cls);
  }
  for (const [group, dot] of Object.entries(graph.groupDots)) {
    const cls = graph.members[group].some(name => ran.has(name)) ? "codelet group ran" : "codelet group";
    if (dot.getAttribute("class") !== cls) dot.setAttribute("class", cls);
  }
}
