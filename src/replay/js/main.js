// main.js: wires the views to one clock (sim time in ms) and runs playback. window.haulReplay
// is the page's small API (used by the browser test and handy in the console).
"use strict";
(function (NS) {
  const raw = NS.raw;
  let ms = 0, playing = false, speed = 1, lastWall = null;
  const clock = document.getElementById("clock");
  const play = document.getElementById("play");
  const viewEl = document.getElementById("view");

  document.getElementById("meta").textContent = [
    "tree " + raw.tree, "object " + (raw.object || "-"), "seed " + raw.seed + (raw.noise ? " (noise)" : ""),
    "haul " + raw.haul_version, raw.format,
  ].join(" \u00b7 ");
  const out = document.getElementById("outcome");
  if (raw.status) {
    out.textContent = raw.status.toUpperCase() + (raw.reason ? " (" + raw.reason + ")" : "") +
      (typeof raw.sim_time_s === "number" ? " at " + raw.sim_time_s.toFixed(2) + " s" : "");
    out.className = raw.status;
  }

  function setTime(t) {
    ms = Math.max(0, Math.min(NS.endMs, Math.round(t)));
    const f = NS.frameAt(ms);
    NS.view.setFrame(f);
    NS.tree.setTime(ms);
    NS.tree.setBlackboard(ms);
    NS.plots.cursor(ms);
    NS.timeline.setTime(ms);
    clock.textContent = (ms / 1000).toFixed(2) + " / " + (NS.endMs / 1000).toFixed(2) + " s";
    NS.view.render();
  }

  function setPlaying(on) {
    playing = on;
    if (on && ms >= NS.endMs) setTime(0);
    play.innerHTML = on ? "&#10074;&#10074;" : "&#9654;";
    lastWall = null;
  }

  function loop(now) {
    if (playing) {
      if (lastWall !== null) setTime(ms + (now - lastWall) * speed);
      lastWall = now;
      if (ms >= NS.endMs) setPlaying(false);
    } else if (NS.view.dirty()) {
      NS.view.render();
    }
    requestAnimationFrame(loop);
  }

  try {
    NS.view.init(viewEl);
    if (!raw.scene) document.getElementById("noscene").hidden = false;
    NS.tree.init(document.getElementById("tree"), function (i, row) {
      const next = NS.nextChange(i, ms);
      if (next === null) { NS.tree.flash(row); return; }
      setTime(next);
    });
    NS.tree.initBlackboard(document.getElementById("blackboard"));
    NS.plots.init();
    NS.timeline.init(setTime);
  } catch (e) {
    NS.errors.push(String(e && e.stack || e));
    throw e;
  }
  play.addEventListener("click", function () { setPlaying(!playing); });
  document.getElementById("speed").addEventListener("change", function (ev) { speed = Number(ev.target.value) || 1; });
  document.getElementById("follow").addEventListener("change", function (ev) { NS.view.setFollow(ev.target.checked); });
  document.getElementById("reset-camera").addEventListener("click", function () { NS.view.resetCamera(); setTime(ms); });
  // Keys: space plays / pauses, arrows step 0.1 s (1 s with shift), [ and ] jump to the
  // previous / next marker.
  document.addEventListener("keydown", function (ev) {
    if (ev.target.tagName === "SELECT") return;
    if (ev.code === "Space") { ev.preventDefault(); setPlaying(!playing); }
    else if (ev.key === "ArrowLeft" || ev.key === "ArrowRight") {
      ev.preventDefault();
      setTime(ms + (ev.key === "ArrowLeft" ? -1 : 1) * (ev.shiftKey ? 1000 : 100));
    } else if (ev.key === "[" || ev.key === "]") {
      const ts = NS.timeline.markers().map(function (m) { return Math.round(m.t_s * 1000); });
      const next = ev.key === "]" ? ts.find(function (t) { return t > ms; })
        : ts.filter(function (t) { return t < ms; }).pop();
      if (next !== undefined) setTime(next);
    }
  });
  for (const c of document.querySelectorAll("#plots canvas")) {
    c.addEventListener("click", function (ev) { setTime(NS.plots.msAt(c, ev.offsetX)); });
  }
  window.addEventListener("resize", function () {
    NS.view.resize(viewEl); NS.plots.layout(); NS.timeline.layout(); setTime(ms);
  });
  // A link may name a time: replay.html#t=12.5 opens there.
  const h = /[#&]t=([0-9.]+)/.exec(location.hash);
  setTime(h ? Number(h[1]) * 1000 : 0);
  requestAnimationFrame(loop);

  window.haulReplay = {
    ready: true,
    counts: function () { const c = NS.view.counts(); c.treeNodes = (raw.nodes || []).length; return c; },
    setTime: function (t_s) { setTime(t_s * 1000); return ms / 1000; },
    time: function () { return ms / 1000; },
    endTime: function () { return NS.endMs / 1000; },
    play: function (on) { setPlaying(on !== false); },
    setSpeed: function (s) { speed = s; },
    statuses: function () { return NS.tree.shownStatuses(); },
    markers: function () { return NS.timeline.markers(); },
    pixelStats: function () { NS.view.render(); return NS.view.pixelStats(); },
    errors: function () { return NS.errors.slice(); },
    orbit: function (dx, dy, dz) {
      const cam = NS.view.camera(); cam.position.x += dx; cam.position.y += dy; cam.position.z += dz;
      NS.view.controls().update(); NS.view.render();
    },
  };
})(HaulReplay);
