// plots.js: small canvas line plots of recorded signals against sim time, with a cursor line
// and the values at the cursor.
"use strict";
HaulReplay.plots = (function (NS) {
  const P = {};
  const all = [];
  const t = NS.frameTimesMs;

  function series(fn) {
    const v = new Float64Array(NS.frames.count);
    for (let f = 0; f < v.length; f++) v[f] = fn(f);
    return v;
  }

  function range(list) {
    let lo = Infinity, hi = -Infinity;
    for (const s of list) for (const x of s.values) if (isFinite(x)) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
    if (!isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-6) { lo -= 1; hi += 1; }
    const pad = 0.08 * (hi - lo);
    return [lo - pad, hi + pad];
  }

  function Plot(canvas, list, unit2) {
    this.canvas = canvas;
    this.list = list;
    this.unit2 = unit2 || null;
    this.base = null;
  }

  Plot.prototype.layout = function () {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(canvas_w(this.canvas), 50), h = Math.max(this.canvas.clientHeight, 40);
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.w = w; this.h = h; this.dpr = dpr;
    this.pad = { l: 38, r: this.unit2 ? 38 : 8, t: 15, b: 16 };
    this.ranges = [range(this.list.filter(function (s) { return !s.axis; })),
      range(this.list.filter(function (s) { return s.axis; }))];
    this.drawBase();
  };

  function canvas_w(c) { return c.clientWidth; }

  Plot.prototype.x = function (ms) {
    return this.pad.l + (this.w - this.pad.l - this.pad.r) * (NS.endMs > 0 ? ms / NS.endMs : 0);
  };
  Plot.prototype.y = function (v, axis) {
    const r = this.ranges[axis ? 1 : 0];
    return this.pad.t + (this.h - this.pad.t - this.pad.b) * (1 - (v - r[0]) / (r[1] - r[0]));
  };

  Plot.prototype.drawBase = function () {
    const off = document.createElement("canvas");
    off.width = this.canvas.width; off.height = this.canvas.height;
    const c = off.getContext("2d");
    c.scale(this.dpr, this.dpr);
    c.font = "10px system-ui, sans-serif";
    c.fillStyle = "#fff"; c.fillRect(0, 0, this.w, this.h);
    const self = this;
    [0, 1].forEach(function (axis) {
      if (axis && !self.unit2) return;
      const r = self.ranges[axis];
      c.fillStyle = "#66707e";
      c.textAlign = axis ? "left" : "right";
      for (let k = 0; k <= 3; k++) {
        const v = r[0] + (r[1] - r[0]) * (k + 0.5) / 4;
        const y = self.y(v, axis);
        if (!axis) { c.strokeStyle = "#eef1f4"; c.beginPath(); c.moveTo(self.pad.l, y); c.lineTo(self.w - self.pad.r, y); c.stroke(); }
        c.fillText(v.toFixed(Math.abs(r[1] - r[0]) < 10 ? 1 : 0), axis ? self.w - self.pad.r + 3 : self.pad.l - 3, y + 3);
      }
    });
    c.textAlign = "center"; c.fillStyle = "#66707e";
    const step = NS.endMs > 60000 ? 10000 : NS.endMs > 20000 ? 5000 : NS.endMs > 8000 ? 2000 : 1000;
    for (let ms = 0; ms <= NS.endMs; ms += step) c.fillText((ms / 1000) + " s", this.x(ms), this.h - 4);
    for (const s of this.list) {
      c.strokeStyle = s.color; c.lineWidth = 1.3;
      c.setLineDash(s.dash ? [4, 3] : []);
      c.beginPath();
      let pen = false;
      for (let f = 0; f < s.values.length; f++) {
        const v = s.values[f];
        if (!isFinite(v)) { pen = false; continue; }
        const x = this.x(t[f]), y = this.y(v, s.axis);
        if (pen) c.lineTo(x, y); else c.moveTo(x, y);
        pen = true;
      }
      c.stroke();
    }
    c.setLineDash([]);
    this.base = off;
  };

  Plot.prototype.cursor = function (ms) {
    if (!this.base) return;
    const c = this.canvas.getContext("2d");
    c.setTransform(1, 0, 0, 1, 0, 0);
    c.drawImage(this.base, 0, 0);
    c.scale(this.dpr, this.dpr);
    const x = this.x(ms);
    c.strokeStyle = "#1d2736"; c.lineWidth = 1;
    c.beginPath(); c.moveTo(x, this.pad.t); c.lineTo(x, this.h - this.pad.b); c.stroke();
    const f = NS.frameAt(ms);
    c.font = "10px system-ui, sans-serif"; c.textAlign = "left";
    let lx = this.pad.l + 4;
    for (const s of this.list) {
      const v = s.values[f];
      const label = s.label + " " + (isFinite(v) ? v.toFixed(1) : "-");
      c.fillStyle = s.color;
      c.fillText(label, lx, 10);
      lx += c.measureText(label).width + 10;
    }
  };

  P.init = function () {
    const g = function (name, c) { return function (f) { return NS.get(name, f, c); }; };
    const sum = function (name, a, b, k) { return function (f) { return k * (NS.get(name, f, a) + NS.get(name, f, b)); }; };
    const x0 = NS.frames.count ? NS.get("probe", 0, 0) : 0;
    const zmp = function (c) { return function (f) { return NS.get("balance", f, 2) > 0 ? NS.get("balance", f, c) : NaN; }; };
    const defs = [
      ["plot-force", [
        { label: "fx", color: "#d2452f", values: series(sum("hands", 3, 12, 0.1)) },
        { label: "fz", color: "#2f62c4", values: series(sum("hands", 5, 14, 0.1)) },
        { label: "fx trg", color: "#d2452f", dash: true, values: series(sum("hands", 6, 15, 0.1)) },
        { label: "fz trg", color: "#2f62c4", dash: true, values: series(sum("hands", 8, 17, 0.1)) },
      ]],
      ["plot-probe", [
        { label: "x_h mm", color: "#d2452f", values: series(function (f) { return NS.get("probe", f, 0) - x0; }) },
        { label: "θ_h mrad", color: "#2f62c4", axis: 1, values: series(function (f) { return 0.1 * NS.get("probe", f, 1); }) },
      ], "mrad"],
      ["plot-zmp", [
        { label: "x", color: "#d2452f", values: series(zmp(0)) },
        { label: "y", color: "#2f62c4", values: series(zmp(1)) },
        { label: "x ref", color: "#d2452f", dash: true, values: series(g("balance", 3)) },
        { label: "y ref", color: "#2f62c4", dash: true, values: series(g("balance", 4)) },
      ]],
    ];
    for (const d of defs) {
      const canvas = document.getElementById(d[0]);
      if (canvas) all.push(new Plot(canvas, d[1], d[2]));
    }
    P.layout();
  };
  P.layout = function () { for (const p of all) p.layout(); };
  // The time under x (CSS px) of plot canvas `canvas`, ms.
  P.msAt = function (canvas, x) {
    const p = all.find(function (q) { return q.canvas === canvas; });
    if (!p || !p.w) return 0;
    const f = (x - p.pad.l) / (p.w - p.pad.l - p.pad.r);
    return Math.max(0, Math.min(NS.endMs, Math.round(f * NS.endMs)));
  };
  P.cursor = function (ms) { for (const p of all) p.cursor(ms); };
  return P;
})(HaulReplay);
