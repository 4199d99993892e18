// tree.js: the loaded tree as an expandable outline, every node coloured by its status at the
// cursor (data-status on its <li>), and the blackboard at the cursor.
"use strict";
HaulReplay.tree = (function (NS) {
  const nodes = NS.raw.nodes || [];
  const T = {};
  const items = [];   // <li> per node index
  let onJump = function () {};
  let lastStatuses = null;

  function text(tag, cls, s) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    e.textContent = s;
    return e;
  }

  function build(i, depth) {
    const n = nodes[i];
    const li = document.createElement("li");
    li.dataset.node = String(i);
    li.dataset.status = "idle";
    li.dataset.path = n.path;
    const row = document.createElement("div");
    row.className = "row";
    row.title = n.path + " (click: jump to its next status change)";
    const kids = (n.children || []).filter(function (c) { return c > i && c < nodes.length; });
    const twist = text("span", "twist", kids.length ? "\u25be" : "");
    row.appendChild(twist);
    row.appendChild(text("span", "dot", ""));
    row.appendChild(text("span", "type" + (n.kind === "subtree" ? " kind-subtree" : ""), n.type));
    if (n.tree) row.appendChild(text("span", "name kind-subtree", n.tree));
    if (n.name) row.appendChild(text("span", "name", n.name));
    li.appendChild(row);
    twist.addEventListener("click", function (ev) {
      ev.stopPropagation();
      li.classList.toggle("collapsed");
      twist.textContent = li.classList.contains("collapsed") ? "\u25b8" : "\u25be";
    });
    row.addEventListener("click", function () { onJump(i, row); });
    if (kids.length) {
      const ul = document.createElement("ul");
      for (const c of kids) ul.appendChild(build(c, depth + 1));
      li.appendChild(ul);
      // Nested subtrees start folded; the top levels open.
      if (n.kind === "subtree" && depth >= 2) {
        li.classList.add("collapsed");
        twist.textContent = "\u25b8";
      }
    }
    items[i] = li;
    return li;
  }

  T.init = function (container, jump) {
    onJump = jump;
    if (!nodes.length) { container.textContent = "(no tree)"; return; }
    const ul = document.createElement("ul");
    ul.appendChild(build(0, 0));
    container.appendChild(ul);
  };

  T.setTime = function (ms) {
    const s = NS.statusesAt(ms);
    for (let i = 0; i < items.length; i++) {
      if (items[i] && (!lastStatuses || lastStatuses[i] !== s[i])) items[i].dataset.status = s[i];
    }
    lastStatuses = s;
  };

  T.flash = function (row) {
    row.classList.add("flash");
    setTimeout(function () { row.classList.remove("flash"); }, 600);
  };

  // The statuses shown, by node path (what the browser test reads).
  T.shownStatuses = function () {
    const out = {};
    for (const li of items) if (li) out[li.dataset.path] = li.dataset.status;
    return out;
  };

  function show(v) {
    if (typeof v === "number") return String(Math.round(v * 1e4) / 1e4);
    if (typeof v === "string") return v;
    return JSON.stringify(v, function (k, x) { return typeof x === "number" ? Math.round(x * 1e4) / 1e4 : x; });
  }

  let bbBody = null, lastBb = "";
  T.initBlackboard = function (table) { bbBody = table.querySelector("tbody"); };
  T.setBlackboard = function (ms) {
    if (!bbBody) return;
    const bb = NS.blackboardAt(ms);
    const keys = Object.keys(bb).sort();
    const rows = keys.map(function (k) {
      const fresh = bb[k][1] !== null && ms - bb[k][1] <= 500;
      return [k, show(bb[k][0]), fresh];
    });
    const sig = JSON.stringify(rows);
    if (sig === lastBb) return;
    lastBb = sig;
    bbBody.textContent = "";
    for (const r of rows) {
      const tr = document.createElement("tr");
      if (r[2]) tr.className = "fresh";
      tr.appendChild(text("td", "", r[0]));
      tr.appendChild(text("td", "", r[1]));
      bbBody.appendChild(tr);
    }
  };
  return T;
})(HaulReplay);
