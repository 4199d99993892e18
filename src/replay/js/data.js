// data.js: reads the replay's JSON (format haul-replay/1, see src/replay/mod.rs) and decodes the
// delta-coded frame groups into typed arrays. Defines the HaulReplay namespace the other scripts
// extend.
"use strict";
var HaulReplay = (function () {
  const NS = { errors: [] };
  const raw = JSON.parse(document.getElementById("haul-replay-data").textContent);
  NS.raw = raw;
  NS.STATUS = ["idle", "running", "success", "failure", "skipped"];

  // Undoes the delta coding of one group: `stride` channels per frame, absolute ints out.
  function decodeGroup(g) {
    if (!g || !Array.isArray(g.delta) || !(g.stride > 0)) return { stride: 0, v: new Float64Array(0) };
    const s = g.stride, d = g.delta, v = new Float64Array(d.length), acc = new Float64Array(s);
    for (let i = 0; i < d.length; i++) {
      const c = i % s;
      acc[c] += d[i];
      v[i] = acc[c];
    }
    return { stride: s, v: v };
  }

  const fr = raw.frames || { count: 0, groups: {} };
  const groups = {};
  for (const k of Object.keys(fr.groups || {})) groups[k] = decodeGroup(fr.groups[k]);
  NS.frames = { count: fr.count || 0, groups: groups };
  const t = groups.t_ms ? groups.t_ms.v : new Float64Array(0);
  NS.frameTimesMs = t;

  // Run length: the last frame, the last status change, the summary's time, whichever is latest.
  let end = t.length ? t[t.length - 1] : 0;
  for (const c of raw.status_changes || []) end = Math.max(end, c[0]);
  if (typeof raw.sim_time_s === "number") end = Math.max(end, Math.round(raw.sim_time_s * 1000));
  NS.endMs = end;

  // Index of the last frame at or before `ms` (0 if none).
  NS.frameAt = function (ms) {
    let lo = 0, hi = t.length - 1;
    if (hi < 0 || ms <= t[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (t[mid] <= ms) lo = mid; else hi = mid - 1;
    }
    return lo;
  };

  // Value `c` of group `name` at frame `f` (0 when absent).
  NS.get = function (name, f, c) {
    const g = groups[name];
    if (!g || !g.stride) return 0;
    const i = f * g.stride + c;
    return i < g.v.length ? g.v[i] : 0;
  };

  // Node statuses after every change at or before `ms` (an array of status names).
  const changes = raw.status_changes || [];
  const nodes = raw.nodes || [];
  NS.statusesAt = function (ms) {
    const s = new Array(nodes.length).fill("idle");
    for (let i = 0; i < changes.length && changes[i][0] <= ms; i++) {
      const c = changes[i];
      if (c[1] >= 0 && c[1] < s.length) s[c[1]] = NS.STATUS[c[2]] || "idle";
    }
    return s;
  };

  // Time of node `n`'s first status change after `ms`, or null.
  NS.nextChange = function (n, ms) {
    for (const c of changes) if (c[1] === n && c[0] > ms) return c[0];
    return null;
  };

  // The blackboard at `ms`: {key: [value, time written or null]}.
  NS.blackboardAt = function (ms) {
    const bb = {};
    const start = raw.blackboard_start || {};
    for (const k of Object.keys(start)) bb[k] = [start[k], null];
    for (const w of raw.writes || []) {
      if (w[0] > ms) break;
      bb[w[1]] = [w[2], w[0]];
    }
    return bb;
  };

  // The support polygon in force at frame `f`: [x0, y0, x1, y1, ...] mm.
  NS.supportAt = function (f) {
    let poly = [];
    for (const s of raw.support || []) {
      if (s.frame > f) break;
      poly = s.poly_mm || [];
    }
    return poly;
  };
  return NS;
})();
window.addEventListener("error", function (e) { HaulReplay.errors.push(String(e.message)); });
