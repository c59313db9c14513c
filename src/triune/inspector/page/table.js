"use strict";
// A table of any number of rows that puts in the page only the rows in view (and a few on
// either side): the others are kept as data, and a change to one of them costs no layout.
// Rows can be filtered (by a text their first two cells hold) and sorted (by any column,
// numbers as numbers); every row shown is reachable from the keyboard.
class VirtualTable {
  // table: the <table> inside its scrolling <div>; key: the row's data attribute (a row of
  // the codelets' table carries data-codelet="NAME"); open(name): what opening a row does.
  constructor(table, key, open, valueColumns = []) {
    this.table = table;
    this.body = table.tBodies[0];
    this.scroller = table.parentElement;
    this.key = key;
    this.open = open;
    this.valueColumns = new Set(valueColumns);  // cells shown in a fixed-width font
    this.columns = table.tHead.rows[0].cells.length;
    this.rowHeight = 24;  // px: every row's height, set in the style sheet
    this.overscan = 8;
    this.rows = new Map();  // name → {cells, cls}
    this.names = [];  // in the mind's order
    this.shown = [];  // filtered and sorted
    this.elements = new Map();  // name → its <tr>, while it is in the page
    this.filterText = "";
    this.sortColumn = null;
    this.descending = false;
    this.dirtyOrder = true;
    this.sortedAt = 0;
    this.selected = null;
    this.frame = null;
    this.view = null;  // the scroller's height, the header's and where it is scrolled to
    this.before = this.spacer();  // the rows above the view and below it, in two tall rows
    this.after = this.spacer();
    // The geometry is read when it changes, never after a write: no layout is forced.
    const moved = () => { this.view = null; this.schedule(); };
    this.scroller.addEventListener("scroll", moved, { passive: true });
    new ResizeObserver(moved).observe(this.scroller);
    [...table.tHead.rows[0].cells].forEach((th, column) => {
      th.tabIndex = 0;
      th.title = "sort by this column";
      const sort = () => this.sortBy(column);
      th.addEventListener("click", sort);
      th.addEventListener("keydown", e => {
        if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sort(); }
      });
    });
  }

  setRows(entries) {  // [[name, cells], ...] in the mind's order
    this.rows = new Map(entries.map(([name, cells]) => [name, { cells: [...cells], cls: "" }]));
    this.names = entries.map(([name]) => name);
    for (const element of this.elements.values()) element.remove();
    this.elements.clear();
    this.dirtyOrder = true;
    this.schedule();
  }

  cell(name, column, content) {
    const row = this.rows.get(name);
    if (!row || row.cells[column] === content) return;
    row.cells[column] = content;
    const element = this.elements.get(name);
    if (element && element.children[column].textContent !== content) {
      element.children[column].textContent = content;
    }
    if (column === this.sortColumn) this.dirtyOrder = true;
  }

  rowClass(name, cls) {
    const row = this.rows.get(name);
    if (!row || row.cls === cls) return;
    row.cls = cls;
    const element = this.elements.get(name);
    if (element) element.className = this.classOf(name);
  }

  classOf(name) {
    const cls = this.rows.get(name).cls;
    return name === this.selected ? (cls ? `${cls} selected` : "selected") : cls;
  }

  select(name) {
    const before = this.selected;
    this.selected = name;
    for (const which of [before, name]) {
      const element = which === null ? null : this.elements.get(which);
      if (element) element.className = this.classOf(which);
    }
  }

  filter(text) {
    this.filterText = text.trim().toLowerCase();
    this.dirtyOrder = true;
    this.scroller.scrollTop = 0;
    this.view = null;
    this.schedule();
  }

  sortBy(column) {
    this.descending = this.sortColumn === column ? !this.descending : false;
    this.sortColumn = column;
    [...this.table.tHead.rows[0].cells].forEach((th, i) => {
      th.setAttribute("aria-sort", i !== column ? "none" : this.descending ? "descending" : "ascending");
    });
    this.dirtyOrder = true;
    this.sortedAt = 0;
    this.schedule();
  }

  order() {
    const wanted = this.filterText;
    let names = wanted
      ? this.names.filter(name => {
          const cells = this.rows.get(name).cells;
          return cells[0].toLowerCase().includes(wanted) || cells[1].toLowerCase().includes(wanted);
        })
      : [...this.names];
    if (this.sortColumn !== null) {
      const column = this.sortColumn, sign = this.descending ? -1 : 1;
      const value = name => {
        const content = this.rows.get(name).cells[column];
        const number = Number(content);
        return content !== "" && content !== "—" && Number.isFinite(number) ? number : content;
      };
      names = names.map(name => [value(name), name]).sort(([a], [b]) => {
        if (typeof a === "number" && typeof b === "number") return sign * (a - b);
        if (typeof a === "number") return -1;  // numbers before text, whichever way
        if (typeof b === "number") return 1;
        return sign * String(a).localeCompare(String(b));
      }).map(([, name]) => name);
    }
    return names;
  }

  // After cells changed: a new layout of rows only when the order may have changed.
  refresh() {
    if (this.dirtyOrder) this.schedule();
  }

  schedule() {
    if (this.frame === null) this.frame = requestAnimationFrame(() => { this.frame = null; this.render(); });
  }

  render() {
    // a live sort is redone at most twice a second, so that rows do not jump at every step
    if (this.dirtyOrder && (this.sortColumn === null || Date.now() - this.sortedAt > 500)) {
      this.shown = this.order();
      this.dirtyOrder = false;
      this.sortedAt = Date.now();
    } else if (this.dirtyOrder) {
      this.schedule();
    }
    if (this.view === null) {
      this.view = { height: this.scroller.clientHeight || 400, header: this.table.tHead.offsetHeight || 0,
                    scrolled: this.scroller.scrollTop };
    }
    const { height, header, scrolled } = this.view;
    const top = Math.max(0, scrolled - header);
    const many = Math.ceil(height / this.rowHeight) + 2 * this.overscan;
    let first = Math.max(0, Math.floor(top / this.rowHeight) - this.overscan);
    if (this.shown.length <= many) first = 0;
    const last = Math.min(this.shown.length, first + many);
    const inView = this.shown.slice(first, last);
    const keep = new Set(inView);
    for (const [name, element] of this.elements) {
      if (!keep.has(name)) { element.remove(); this.elements.delete(name); }
    }
    const children = [];
    if (first > 0) children.push(this.sized(this.before, first * this.rowHeight));
    for (const name of inView) children.push(this.elements.get(name) || this.make(name));
    if (last < this.shown.length) children.push(this.sized(this.after, (this.shown.length - last) * this.rowHeight));
    const now = this.body.children;
    if (now.length !== children.length || children.some((child, i) => now[i] !== child)) {
      this.body.replaceChildren(...children);
    }
    this.table.dataset.rows = String(this.shown.length);
  }

  make(name) {
    const element = document.createElement("tr");
    element.dataset[this.key] = name;
    element.className = this.classOf(name);
    element.tabIndex = 0;
    this.rows.get(name).cells.forEach((content, column) => {
      const td = document.createElement("td");
      td.textContent = content;
      if (this.valueColumns.has(column)) td.className = "value";
      element.appendChild(td);
    });
    element.addEventListener("click", () => this.open(name));
    element.addEventListener("keydown", e => {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); this.open(name); }
    });
    this.elements.set(name, element);
    return element;
  }

  spacer() {
    const row = document.createElement("tr");
    row.className = "spacer";
    row.setAttribute("aria-hidden", "true");
    const td = document.createElement("td");
    td.colSpan = this.columns;
    row.appendChild(td);
    return row;
  }

  sized(spacer, pixels) {
    const height = `${pixels}px`;
    if (spacer.firstChild.style.height !== height) spacer.firstChild.style.height = height;
    return spacer;
  }
}
