// wingalign station: draws the figures the page carries, and the live view of a move.
// Loaded from this server only (the page's Content-Security-Policy allows nothing else).
"use strict";
(function () {
  const MAX_POINTS = 4000;
  const FLUSH_MS = 250;  // the live plots' redraw period

  function drawFigures() {
    if (!window.Plotly) return;
    document.querySelectorAll("[data-figure]").forEach(function (div) {
      const fig = JSON.parse(document.getElementById(div.dataset.figure).textContent);
      Plotly.newPlot(div, {data: fig.data, layout: fig.layout || {}, frames: fig.frames || [],
                           config: {displaylogo: false, responsive: true}});
    });
  }

  function axisTraces(names, unit) {
    return names.map(function (n) { return {x: [], y: [], name: n, mode: "lines", type: "scatter"}; });
  }

  function layout(title, unit) {
    return {title: {text: title, font: {size: 13}}, margin: {l: 60, r: 10, t: 30, b: 30}, xaxis: {title: "t (s)"},
            yaxis: {title: unit}, showlegend: false};
  }

  function startLive(section) {
    const id = section.dataset.session;
    const el = function (s) { return document.getElementById(s); };
    let plotted = false, count = 0, names = [];
    const src = new EventSource("/api/sessions/" + encodeURIComponent(id) + "/live");
    window.waLive = {samples: 0, done: null, last: null, source: src, events: []};
    ["open", "error", "idle", "done"].forEach(function (k) {
      src.addEventListener(k, function () { window.waLive.events.push(k + "@" + Math.round(performance.now())); });
    });
    function init(sample) {
      names = Object.keys(sample.joint);
      if (window.Plotly) {
        Plotly.newPlot(el("live-joint"), axisTraces(names), layout("joint positions", "mm"), {displaylogo: false});
        Plotly.newPlot(el("live-error"), axisTraces(names), layout("following errors", "µm"), {displaylogo: false});
        Plotly.newPlot(el("live-internal"), [{x: [], y: [], name: "internal force", mode: "lines", type: "scatter"}],
                       layout("internal force", "N"), {displaylogo: false});
      }
      plotted = true;
    }
    // samples are shown as they come (cheap text); the plots are redrawn from a buffer at
    // most every FLUSH_MS (each redraw re-renders the whole plot: at the stream's rate a
    // slow floor PC falls behind, and the page, its stop button included, stops answering)
    let pending = [];
    function flush() {
      if (!pending.length || !window.Plotly || !plotted) { pending = []; return; }
      const batch = pending; pending = [];
      const idx = names.map(function (_, i) { return i; });
      const ts = batch.map(function (s) { return s.t; });
      Plotly.extendTraces(el("live-joint"), {x: names.map(function () { return ts; }),
        y: names.map(function (n) { return batch.map(function (s) { return 1e3 * s.joint[n]; }); })}, idx, MAX_POINTS);
      Plotly.extendTraces(el("live-error"), {x: names.map(function () { return ts; }),
        y: names.map(function (n) { return batch.map(function (s) { return 1e6 * s.following_error[n]; }); })}, idx, MAX_POINTS);
      Plotly.extendTraces(el("live-internal"), {x: [ts], y: [batch.map(function (s) { return s.internal_force; })]}, [0], MAX_POINTS);
    }
    const timer = setInterval(flush, FLUSH_MS);
    src.addEventListener("sample", function (ev) {
      const s = JSON.parse(ev.data);
      if (!plotted) init(s);
      count += 1;
      window.waLive.samples = count; window.waLive.last = s;
      el("live-state").textContent = s.state || "moving";
      el("live-samples").textContent = String(count);
      el("live-t").textContent = s.t.toFixed(2);
      const ferr = names.map(function (n) { return Math.abs(s.following_error[n]); });
      el("live-ferr").textContent = (1e6 * Math.max.apply(null, ferr)).toFixed(1) + " µm";
      el("live-force").textContent = s.internal_force.toFixed(1) + " N";
      pending.push(s);
    });
    src.addEventListener("idle", function () {
      if (section.dataset.watch === "1" && !window.waLive.done) { section.dataset.watch = "0"; window.location.reload(); }
    });
    src.addEventListener("done", function (ev) {
      const d = JSON.parse(ev.data);
      window.waLive.done = d;
      src.close();
      flush();
      clearInterval(timer);
      el("live-state").textContent = d.completed ? "move completed" : "move stopped";
      const v = el("verdict");
      v.textContent = d.verdict;
      v.className = "verdict " + (d.in_tolerance ? "ok" : "bad");
      setTimeout(function () { window.location.replace(window.location.pathname + "#live"); window.location.reload(); }, 1500);
    });
  }

  document.addEventListener("DOMContentLoaded", function () {
    // the live stream first: a move must be watched (and shown) without waiting for the plots
    const live = document.getElementById("live");
    if (live) startLive(live);
    // while a move runs the page shows the live plots only (the plan's plots come back with
    // the page reloaded at the end): the browser's time goes to the stream
    setTimeout(function () {
      if (!live || live.dataset.watch !== "1") drawFigures();
      document.body.setAttribute("data-ready", "1");
    }, 0);
  });
})();
