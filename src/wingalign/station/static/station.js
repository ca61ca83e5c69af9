// wingalign station: draws the figures the page carries, and the live move panel.
// Loaded from this server only (the page's Content-Security-Policy allows nothing else).
"use strict";
(function () {
  const MAX_POINTS = 4000;
  const FLUSH_MS = 250;  // the live plots' redraw period
  const DARK = "#2b2f36";
  const CONFIG = {displaylogo: false, responsive: true};

  function drawFigures() {
    if (!window.Plotly) return;
    document.querySelectorAll("[data-figure]").forEach(function (div) {
      if (div.closest("details") && !div.closest("details").open) return;  // drawn when opened
      draw(div);
    });
    document.querySelectorAll("details").forEach(function (d) {
      d.addEventListener("toggle", function () {
        if (d.open) d.querySelectorAll("[data-figure]").forEach(function (div) { if (!div.data) draw(div); });
      });
    });
  }

  function draw(div) {
    const fig = JSON.parse(document.getElementById(div.dataset.figure).textContent);
    Plotly.newPlot(div, {data: fig.data, layout: fig.layout || {}, frames: fig.frames || [], config: CONFIG});
  }

  // the live panel: the axes' displacement from the start (each its own scale), the safety
  // signals against their limits; history from the page (the records, or the running move's feed)
  function Panel(data) {
    const p = data.panel, h = data.history;
    this.axes = p.axes; this.start = p.start_m.slice(); this.words = data.words || {};
    this.limits = p.limits; this.maxF = 0; this.maxE = 0; this.minC = null; this.maxC = null;
    this.ranges = p.axes.map(function (a) { return p.ranges_mm[a].slice(); });
    this.divAxes = document.getElementById("live-axes"); this.divSafety = document.getElementById("live-safety");
    const self = this;
    const axisTraces = p.axes.map(function (a, i) {
      const k = i === 0 ? "" : String(i + 1), tr = p.traces_axes[i];
      return {x: h.t.slice(), y: (h.disp_mm[i] || []).slice(), name: tr.name, mode: "lines", type: "scatter",
              xaxis: "x" + k, yaxis: "y" + k, line: tr.line, showlegend: tr.showlegend, legendgroup: tr.legendgroup};
    });
    const sl = p.trace_stroke_legend;  // the dashed stroke lines are shapes: their legend entry
    axisTraces.push({x: [null], y: [null], name: sl.name, mode: "lines", type: "scatter", xaxis: "x", yaxis: "y", line: sl.line, hoverinfo: "skip"});
    const ts = p.traces_safety;
    const safety = [
      {x: h.t.slice(), y: h.ferr_um.slice(), name: ts[0].name, mode: "lines", type: "scatter", xaxis: "x", yaxis: "y", line: ts[0].line},
      {x: h.t.slice(), y: h.force_n.slice(), name: ts[1].name, mode: "lines", type: "scatter", xaxis: "x2", yaxis: "y2", line: ts[1].line},
      {x: h.t.slice(), y: (h.cup_n || []).slice(), name: ts[2].name, mode: "lines", type: "scatter", xaxis: "x3", yaxis: "y3", line: ts[2].line},
      {x: [null], y: [null], name: ts[3].name, mode: "lines", type: "scatter", xaxis: "x", yaxis: "y", line: ts[3].line, hoverinfo: "skip"}];
    h.ferr_um.forEach(function (v) { if (v > self.maxE) self.maxE = v; });
    h.force_n.forEach(function (v) { if (v > self.maxF) self.maxF = v; });
    (h.cup_n || []).forEach(function (v) { self.seeCup(v); });
    h.disp_mm.forEach(function (ys, i) { ys.forEach(function (v) { self.widen(i, v); }); });
    this.layoutSafety = p.layout_safety; this.layoutAxes = p.layout_axes;
    this.applyRanges(this.layoutAxes);
    if (window.Plotly) {
      Plotly.newPlot(this.divAxes, axisTraces, this.layoutAxes, CONFIG);
      Plotly.newPlot(this.divSafety, safety, this.rescaled(), CONFIG);
    }
    if (h.t.length) this.text(h.t[h.t.length - 1], h.ferr_um[h.ferr_um.length - 1], h.force_n[h.force_n.length - 1],
                              (h.cup_n || [])[h.t.length - 1]);
  }
  Panel.prototype.seeCup = function (v) {
    if (v === null || v === undefined) return;
    if (this.minC === null || v < this.minC) this.minC = v;
    if (this.maxC === null || v > this.maxC) this.maxC = v;
  };
  // an axis's value beyond its plotted range widens the range (never clipped off the plot); true if it did
  Panel.prototype.widen = function (i, v) {
    if (v === null || v === undefined) return false;
    const r = this.ranges[i], pad = 0.1 * (r[1] - r[0]);
    if (v < r[0]) { r[0] = v - pad; return true; }
    if (v > r[1]) { r[1] = v + pad; return true; }
    return false;
  };
  Panel.prototype.applyRanges = function (l) {
    const self = this, upd = {};
    this.axes.forEach(function (_, i) {
      const k = "yaxis" + (i === 0 ? "" : String(i + 1));
      if (l) l[k].range = self.ranges[i].slice();
      upd[k + ".range"] = self.ranges[i].slice();
    });
    return upd;
  };
  Panel.prototype.rescaled = function () {
    // the limit stays in view; a value beyond it widens the range (never clipped off the plot)
    const l = this.layoutSafety;
    l.yaxis.range = [0, 1.1 * Math.max(this.limits.following_error_um, this.maxE)];
    l.yaxis2.range = [0, 1.1 * Math.max(this.limits.internal_force_n, this.maxF)];
    const hi = Math.max(this.maxC === null ? this.limits.internal_force_n : this.maxC, 1);
    const lo = Math.min(this.minC === null ? 0 : this.minC, 0);
    l.yaxis3.range = [lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)];
    return l;
  };
  Panel.prototype.text = function (t, ferr, force, cup) {
    const el = function (s) { return document.getElementById(s); };
    if (t !== null && t !== undefined) el("live-t").textContent = t.toFixed(2);
    if (ferr !== null && ferr !== undefined) el("live-ferr").textContent = ferr.toFixed(1) + " µm";
    if (force !== null && force !== undefined) el("live-force").textContent = force.toFixed(1) + " N";
    if (cup !== null && cup !== undefined && el("live-cup-now")) el("live-cup-now").textContent = cup.toFixed(1) + " N";
  };
  Panel.prototype.extend = function (batch) {
    if (!window.Plotly || !batch.length) return;
    const self = this, ts = batch.map(function (s) { return s.t; });
    batch.forEach(function (s) {
      self.axes.forEach(function (a, i) { if (self.start[i] === null && s.joint[a] !== null) self.start[i] = s.joint[a]; });
    });
    const idx = this.axes.map(function (_, i) { return i; });
    let wider = false;
    const ys = this.axes.map(function (a, i) {
      return batch.map(function (s) {
        const v = s.joint[a] === null ? null : 1e3 * (s.joint[a] - self.start[i]);
        if (self.widen(i, v)) wider = true;
        return v;
      });
    });
    Plotly.extendTraces(this.divAxes, {x: this.axes.map(function () { return ts; }), y: ys}, idx, MAX_POINTS);
    if (wider) Plotly.relayout(this.divAxes, this.applyRanges(null));
    const ferr = batch.map(function (s) { return self.largest(s.following_error); });
    const force = batch.map(function (s) { return s.internal_force; });
    const cup = batch.map(function (s) { return s.cup_margin === undefined ? null : s.cup_margin; });
    const before = [this.maxE, this.maxF, this.minC, this.maxC];
    ferr.forEach(function (v) { if (v > self.maxE) self.maxE = v; });
    force.forEach(function (v) { if (v > self.maxF) self.maxF = v; });
    cup.forEach(function (v) { self.seeCup(v); });
    Plotly.extendTraces(this.divSafety, {x: [ts, ts, ts], y: [ferr, force, cup]}, [0, 1, 2], MAX_POINTS);
    const l = this.limits, r3 = this.layoutSafety.yaxis3.range;
    if ((this.maxE > l.following_error_um && this.maxE > before[0]) || (this.maxF > l.internal_force_n && this.maxF > before[1]) ||
        (this.minC !== null && this.minC < r3[0]) || (this.maxC !== null && this.maxC > r3[1])) {
      // a value beyond its range: the range grows to show it (only then: a relayout redraws everything)
      const n = this.rescaled();
      Plotly.relayout(this.divSafety, {"yaxis.range": n.yaxis.range, "yaxis2.range": n.yaxis2.range, "yaxis3.range": n.yaxis3.range});
    }
  };
  Panel.prototype.largest = function (fe) {
    let m = 0;
    this.axes.forEach(function (a) { if (fe[a] !== null && Math.abs(fe[a]) > m) m = Math.abs(fe[a]); });
    return 1e6 * m;
  };

  function startLive(hook, panel) {
    const id = hook.dataset.session;
    const el = function (s) { return document.getElementById(s); };
    let count = 0;
    const src = new EventSource("/api/sessions/" + encodeURIComponent(id) + "/live");
    window.waLive = {samples: 0, done: null, last: null, source: src, events: []};
    ["open", "error", "idle", "done"].forEach(function (k) {
      src.addEventListener(k, function () { window.waLive.events.push(k + "@" + Math.round(performance.now())); });
    });
    // samples are shown as they come (cheap text); the plots are redrawn from a buffer at
    // most every FLUSH_MS (each redraw re-renders the whole plot: at the stream's rate a
    // slow floor PC falls behind, and the page, its stop button included, stops answering)
    let pending = [];
    function flush() {
      if (!pending.length) return;
      const batch = pending; pending = [];
      if (panel) panel.extend(batch);
    }
    const timer = setInterval(flush, FLUSH_MS);
    src.addEventListener("sample", function (ev) {
      const s = JSON.parse(ev.data);
      if (!panel || hook.dataset.watch !== "1") {  // a move started elsewhere: the page with its live panel
        src.close(); window.location.reload(); return;
      }
      count += 1;
      window.waLive.samples = count; window.waLive.last = s;
      el("live-state").textContent = panel.words[s.state] || s.state || "Moving";
      el("live-samples").textContent = String(count);
      panel.text(s.t, panel.largest(s.following_error), s.internal_force, s.cup_margin);
      pending.push(s);
    });
    src.addEventListener("idle", function () {
      if (hook.dataset.watch === "1" && !window.waLive.done) { hook.dataset.watch = "0"; window.location.reload(); }
    });
    src.addEventListener("done", function (ev) {
      const d = JSON.parse(ev.data);
      window.waLive.done = d;
      src.close();
      flush();
      clearInterval(timer);
      if (el("live-state")) el("live-state").textContent = d.completed ? "Completed" : "Stopped";
      const v = el("verdict");
      if (v) { v.textContent = d.verdict; v.className = "verdict " + (d.in_tolerance ? "" : "bad"); }
      setTimeout(function () { window.location.replace(window.location.pathname + "#live"); window.location.reload(); }, 1500);
    });
  }

  document.addEventListener("DOMContentLoaded", function () {
    // the live stream first: a move must be watched (and shown) without waiting for the plots
    const hook = document.getElementById("live-hook");
    const data = document.getElementById("live-data");
    const panel = data ? new Panel(JSON.parse(data.textContent)) : null;
    if (hook) startLive(hook, panel);
    // while a move runs the page draws the live panel only (the other figures come back with
    // the page reloaded at the end): the browser's time goes to the stream and the stop button
    setTimeout(function () {
      if (!hook || hook.dataset.watch !== "1") drawFigures();
      document.body.setAttribute("data-ready", "1");
    }, 0);
  });
})();
