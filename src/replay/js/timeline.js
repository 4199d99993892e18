// timeline.js: play / pause, speed, the scrub bar, and the markers strip above it (probe
// verdicts, decisions, strategy cycles, re-grasps, motion errors, notes).
"use strict";
HaulReplay.timeline = (function (NS) {
  const TL = {};
  const KINDS = {
    verdict: ["#7b4fc9", "probe verdict"], decision: ["#1d2736", "decision"],
    cycle: ["#2fb86b", "strategy cycle"], regrasp: ["#f0a020", "re-grasp"],
    motion: ["#e8443a", "motion error / hand event"], note: ["#9aa3ae", "note"],
  };
  const markers = (NS.raw.markers || []).filter(function (m) { return typeof m.t_s === "number"; });
  let canvas, scrub, onSeek;

  TL.init = function (seek) {
    onSeek = seek;
    canvas = document.getElementById("markers");
    scrub = document.getElementById("scrub");
    scrub.max = String(NS.endMs);
    scrub.addEventListener("input", function () { onSeek(Number(scrub.value)); });
    canvas.addEventListener("click", function (ev) {
      const m = TL.markerNear(ev.offsetX);
      onSeek(m ? Math.round(m.t_s * 1000) : TL.msAtX(ev.offsetX));
    });
    canvas.addEventListener("mousemove", function (ev) {
      const m = TL.markerNear(ev.offsetX);
      canvas.title = m ? m.t_s.toFixed(2) + " s: " + m.label : "";
    });
    const legend = document.getElementById("marker-legend");
    const present = {};
    for (const m of markers) present[m.kind] = (present[m.kind] || 0) + 1;
    for (const k of Object.keys(KINDS)) {
      if (!present[k]) continue;
      const s = document.createElement("span");
      const i = document.createElement("i");
      i.style.background = KINDS[k][0];
      s.appendChild(i);
      s.appendChild(document.createTextNode(KINDS[k][1] + " (" + present[k] + ")"));
      legend.appendChild(s);
    }
    TL.layout();
  };

  // The range input's thumb travels inside its box: keep markers aligned with it.
  const THUMB = 8;
  TL.msAtX = function (x) {
    const w = canvas.clientWidth - 2 * THUMB;
    return Math.max(0, Math.min(NS.endMs, Math.round((x - THUMB) / w * NS.endMs)));
  };
  function xAt(ms) { return THUMB + (canvas.clientWidth - 2 * THUMB) * (NS.endMs > 0 ? ms / NS.endMs : 0); }
  TL.markerNear = function (x) {
    let best = null, bd = 5;
    for (const m of markers) {
      const d = Math.abs(xAt(m.t_s * 1000) - x);
      if (d < bd) { bd = d; best = m; }
    }
    return best;
  };

  TL.layout = function () {
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(canvas.clientWidth * dpr);
    canvas.height = Math.round(canvas.clientHeight * dpr);
    const c = canvas.getContext("2d");
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    c.clearRect(0, 0, canvas.clientWidth, canvas.clientHeight);
    c.fillStyle = "#e3e8ef";
    c.fillRect(THUMB, 7, canvas.clientWidth - 2 * THUMB, 4);
    const rows = { verdict: 0, decision: 0, cycle: 1, regrasp: 1, motion: 1, note: 2 };
    for (const m of markers) {
      const k = KINDS[m.kind] || KINDS.note;
      const x = xAt(m.t_s * 1000);
      c.fillStyle = k[0];
      if (m.kind === "note") c.fillRect(x - 0.5, 12, 1, 6);
      else c.fillRect(x - 1.5, rows[m.kind] === 0 ? 0 : 4, 3, 14);
    }
  };

  TL.setTime = function (ms) { scrub.value = String(ms); };
  TL.markers = function () { return markers; };
  return TL;
})(HaulReplay);
