/* hexa-check.js: the report's plots, drawn on <canvas> from the JSON each page embeds
   (<script type="application/json" id="hc-data">). No dependencies, no network.
   Plots, one per element with data-hc-plot: "index", "joints", "escape" (time series),
   "path3d" (rotatable 3D path) and "map" (singularity map). Every canvas carries
   data-plot (its kind) and data-points (how many points it draws); hovering writes
   a readout into the .readout element under it. */
(function () {
  "use strict";

  var FONT = "12px system-ui, -apple-system, 'Segoe UI', sans-serif";
  var SPAN_FILL = "rgba(214, 39, 40, 0.14)";
  var AXIS_COLOURS = ["#1f77b4", "#2ca02c", "#d62728"];
  var timeCharts = [];
  var allPlots = [];

  // ---- small helpers ------------------------------------------------------------------

  function niceTicks(lo, hi, count) {
    if (!(hi > lo)) { return [lo]; }
    var raw = (hi - lo) / Math.max(count - 1, 1);
    var power = Math.pow(10, Math.floor(Math.log10(raw)));
    var steps = [1, 2, 2.5, 5, 10], step = power;
    for (var i = 0; i < steps.length; i++) { if (steps[i] * power >= raw) { step = steps[i] * power; break; } }
    var out = [];
    for (var t = Math.ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-6; t += step) { out.push(Math.round(t / step) * step); }
    return out;
  }

  function fmt(value, digits) {
    if (value === null || value === undefined || !isFinite(value)) { return "-"; }
    return Number(value).toFixed(digits === undefined ? 3 : digits);
  }

  function tickText(value) { return String(parseFloat(value.toPrecision(6))); }

  function hexRgb(hex) { return [parseInt(hex.slice(1, 3), 16), parseInt(hex.slice(3, 5), 16), parseInt(hex.slice(5, 7), 16)]; }

  /* RGB of value on stops [[value, "#rrggbb"], ...] (non-decreasing; a repeated value is a hard edge),
     the same scale as hexa_check/report/index_colours.py */
  function colourOf(value, stops) {
    if (value === null || !isFinite(value)) { return [77, 77, 77]; }
    var v = Math.min(Math.max(value, stops[0][0]), stops[stops.length - 1][0]);
    var upper = 1;
    while (upper < stops.length - 1 && stops[upper][0] <= v) { upper++; }
    var a = stops[upper - 1], b = stops[upper];
    var w = b[0] > a[0] ? (v - a[0]) / (b[0] - a[0]) : 0;
    var ca = hexRgb(a[1]), cb = hexRgb(b[1]);
    return [0, 1, 2].map(function (k) { return Math.round(ca[k] + (cb[k] - ca[k]) * w); });
  }

  function greyed(colour, style) {
    return colour.map(function (v, k) { return Math.round(v * (1 - style.outside_blend) + style.outside_rgb[k] * style.outside_blend); });
  }

  function rgb(c) { return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")"; }

  function lowerBound(array, value) {
    var lo = 0, hi = array.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (array[mid] < value) { lo = mid + 1; } else { hi = mid; } }
    return lo;
  }

  function nearest(array, value) {
    var k = lowerBound(array, value);
    if (k >= array.length) { return array.length - 1; }
    if (k > 0 && value - array[k - 1] < array[k] - value) { return k - 1; }
    return k;
  }

  /* canvas + readout + legend inside container; returns a surface that knows its size */
  function surface(container, kind, points, height) {
    var canvas = document.createElement("canvas");
    canvas.dataset.plot = kind;
    canvas.dataset.points = String(points);
    canvas.setAttribute("role", "img");
    canvas.setAttribute("aria-label", kind + " plot");
    container.appendChild(canvas);
    var readout = document.createElement("div");
    readout.className = "readout";
    readout.textContent = "\u00a0";
    container.appendChild(readout);
    var legend = document.createElement("div");
    legend.className = "legend";
    container.appendChild(legend);
    var s = { canvas: canvas, readout: readout, legend: legend, height: height, base: document.createElement("canvas") };
    s.resize = function () {
      var ratio = window.devicePixelRatio || 1;
      s.w = Math.max(container.clientWidth || 600, 200);
      s.h = height;
      canvas.style.width = s.w + "px";
      canvas.style.height = s.h + "px";
      [canvas, s.base].forEach(function (c) { c.width = Math.round(s.w * ratio); c.height = Math.round(s.h * ratio); });
      s.ctx = canvas.getContext("2d");
      s.bctx = s.base.getContext("2d");
      s.ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
      s.bctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    };
    s.blit = function () {
      s.ctx.setTransform(1, 0, 0, 1, 0, 0);
      s.ctx.clearRect(0, 0, canvas.width, canvas.height);
      s.ctx.drawImage(s.base, 0, 0);
      var ratio = window.devicePixelRatio || 1;
      s.ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    };
    s.resize();
    return s;
  }

  function addLegend(s, items) {
    items.forEach(function (item) {
      var entry = document.createElement("span");
      var swatch = document.createElement("i");
      swatch.style.borderTop = "3px " + (item.dash ? "dashed" : "solid") + " " + item.color;
      if (item.fill) { swatch.style.background = item.fill; swatch.style.borderTop = "0"; swatch.className = "box"; }
      entry.appendChild(swatch);
      entry.appendChild(document.createTextNode(item.name));
      s.legend.appendChild(entry);
    });
  }

  function mousePos(canvas, event) {
    var r = canvas.getBoundingClientRect();
    return { x: event.clientX - r.left, y: event.clientY - r.top };
  }

  // ---- time series -----------------------------------------------------------------------

  function TimeChart(container, spec) {
    spec.series.forEach(function (series) { if (!series.t) { series.t = spec.t; } });  // one time base per plot
    var total = spec.series.reduce(function (n, s) { return n + s.t.length; }, 0);
    var s = surface(container, spec.kind, total, spec.height || 260);
    var pad = { l: 58, r: 14, t: 10, b: 30 };
    var full = [Infinity, -Infinity];
    spec.series.forEach(function (series) {
      if (series.t.length) { full[0] = Math.min(full[0], series.t[0]); full[1] = Math.max(full[1], series.t[series.t.length - 1]); }
    });
    if (!(full[1] > full[0])) { full = [full[0] || 0, (full[0] || 0) + 1]; }
    var view = full.slice(), yr = [0, 1], drag = null, hover = null;

    function px(t) { return pad.l + (t - view[0]) / (view[1] - view[0]) * (s.w - pad.l - pad.r); }
    function tx(x) { return view[0] + (x - pad.l) / (s.w - pad.l - pad.r) * (view[1] - view[0]); }
    function py(y) { return s.h - pad.b - (y - yr[0]) / (yr[1] - yr[0]) * (s.h - pad.t - pad.b); }

    function yRange() {
      var lo = Infinity, hi = -Infinity;
      spec.series.forEach(function (series) {
        var a = Math.max(lowerBound(series.t, view[0]) - 1, 0), b = Math.min(lowerBound(series.t, view[1]) + 1, series.t.length);
        for (var k = a; k < b; k++) { var y = series.y[k]; if (y !== null) { if (y < lo) { lo = y; } if (y > hi) { hi = y; } } }
      });
      (spec.hlines || []).forEach(function (line) { lo = Math.min(lo, line.y); hi = Math.max(hi, line.y); });
      if (!isFinite(lo)) { lo = 0; hi = 1; }
      if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
      var margin = (hi - lo) * 0.06;
      return [lo - margin, hi + margin];
    }

    function drawBase() {
      var c = s.bctx;
      yr = yRange();
      c.clearRect(0, 0, s.w, s.h);
      c.font = FONT;
      c.save();
      c.beginPath();
      c.rect(pad.l, pad.t, s.w - pad.l - pad.r, s.h - pad.t - pad.b);
      c.clip();
      (spec.spans || []).forEach(function (span) {
        var a = px(span[0]), b = px(span[1]);
        if (b < pad.l || a > s.w - pad.r) { return; }
        c.fillStyle = SPAN_FILL;
        c.fillRect(a, pad.t, Math.max(b - a, 2), s.h - pad.t - pad.b);
      });
      c.strokeStyle = "#e6e6e6";
      c.lineWidth = 1;
      niceTicks(yr[0], yr[1], 6).forEach(function (y) { c.beginPath(); c.moveTo(pad.l, py(y)); c.lineTo(s.w - pad.r, py(y)); c.stroke(); });
      var labels = [];  // boxes of the labels drawn so far: a later label moves to where it overlaps none
      function box(text, x, y, align) {
        var w = c.measureText(text).width, x0 = align === "right" ? x - w : x;
        return { x0: x0 - 2, x1: x0 + w + 2, y0: y - 11, y1: y + 3 };
      }
      function free(b) {
        return labels.every(function (o) { return b.x1 < o.x0 || b.x0 > o.x1 || b.y1 < o.y0 || b.y0 > o.y1; });
      }
      (spec.hlines || []).forEach(function (line) {
        c.strokeStyle = line.color; c.setLineDash(line.dash || [6, 4]); c.lineWidth = 1.2;
        c.beginPath(); c.moveTo(pad.l, py(line.y)); c.lineTo(s.w - pad.r, py(line.y)); c.stroke();
        c.setLineDash([]);
        if (line.label) {
          var ly = py(line.y) + (line.below ? 13 : -4);
          c.fillStyle = line.color; c.textAlign = "right"; c.fillText(line.label, s.w - pad.r - 4, ly);
          labels.push(box(line.label, s.w - pad.r - 4, ly, "right"));
        }
      });
      (spec.markers || []).forEach(function (marker) {  // [t, label]: e.g. the latest safe trip of a braking finding
        var x = px(marker[0]);
        if (x < pad.l || x > s.w - pad.r) { return; }
        c.strokeStyle = "#222"; c.setLineDash([2, 3]); c.lineWidth = 1.2;
        c.beginPath(); c.moveTo(x, pad.t); c.lineTo(x, s.h - pad.b); c.stroke();
        c.setLineDash([]);
        var align = x > s.w - 170 ? "right" : "left", tx = x + (align === "left" ? 4 : -4), ty = pad.t + 12;
        while (!free(box(marker[1], tx, ty, align)) && ty < s.h - pad.b - 14) { ty += 14; }
        c.fillStyle = "#222"; c.textAlign = align; c.fillText(marker[1], tx, ty);
        labels.push(box(marker[1], tx, ty, align));
      });
      spec.series.forEach(function (series) {
        c.strokeStyle = series.color; c.lineWidth = series.width || 1.2; c.setLineDash(series.dash || []);
        var a = Math.max(lowerBound(series.t, view[0]) - 1, 0), b = Math.min(lowerBound(series.t, view[1]) + 1, series.t.length);
        c.beginPath();
        var open = false;
        for (var k = a; k < b; k++) {
          var y = series.y[k];
          if (y === null) { open = false; continue; }
          if (open) { c.lineTo(px(series.t[k]), py(y)); } else { c.moveTo(px(series.t[k]), py(y)); open = true; }
        }
        c.stroke();
        c.setLineDash([]);
      });
      if (spec.minimum) {
        c.strokeStyle = "#000"; c.lineWidth = 1.5;
        c.beginPath(); c.arc(px(spec.minimum[0]), py(spec.minimum[1]), 5, 0, 2 * Math.PI); c.stroke();
        c.fillStyle = "#000";
        var text = "lowest I " + fmt(spec.minimum[1], 2), mx = px(spec.minimum[0]), my = py(spec.minimum[1]);
        var right = mx > s.w - 140, room = my < s.h - pad.b - 20;
        var offsets = room ? [16, -8, 30, -22, 44, -36] : [-8, -22, -36, 16];
        var tries = [];
        [right, !right].forEach(function (r) { offsets.forEach(function (dy) { tries.push([r, dy]); }); });
        var pick = null, inside = null;
        for (var k = 0; k < tries.length && pick === null; k++) {  // the first place clear of the other labels
          var al = tries[k][0] ? "right" : "left", b = box(text, mx + (tries[k][0] ? -8 : 8), my + tries[k][1], al);
          if (b.x0 >= pad.l && b.x1 <= s.w - pad.r && b.y0 >= pad.t && b.y1 <= s.h - pad.b) {
            if (inside === null) { inside = tries[k]; }
            if (free(b)) { pick = tries[k]; }
          }
        }
        pick = pick || inside || [right, room ? 16 : -8];
        c.textAlign = pick[0] ? "right" : "left";
        c.fillText(text, mx + (pick[0] ? -8 : 8), my + pick[1]);
        labels.push(box(text, mx + (pick[0] ? -8 : 8), my + pick[1], c.textAlign));
      }
      c.restore();
      c.strokeStyle = "#999"; c.lineWidth = 1;
      c.strokeRect(pad.l, pad.t, s.w - pad.l - pad.r, s.h - pad.t - pad.b);
      c.fillStyle = "#333"; c.textAlign = "right";
      niceTicks(yr[0], yr[1], 6).forEach(function (y) { c.fillText(tickText(y), pad.l - 6, py(y) + 4); });
      c.textAlign = "center";
      niceTicks(view[0], view[1], 8).forEach(function (t) { c.fillText(tickText(t), px(t), s.h - pad.b + 15); });
      c.textAlign = "right";
      c.fillText(spec.xlabel || "t [s]", s.w - pad.r, s.h - 2);
      c.save(); c.translate(12, pad.t + (s.h - pad.t - pad.b) / 2); c.rotate(-Math.PI / 2); c.textAlign = "center";
      c.fillText(spec.ylabel || "", 0, 0); c.restore();
    }

    function draw() {
      s.blit();
      var c = s.ctx;
      if (drag && Math.abs(drag.x1 - drag.x0) > 2) {
        c.fillStyle = "rgba(31, 95, 168, 0.12)";
        c.fillRect(Math.min(drag.x0, drag.x1), pad.t, Math.abs(drag.x1 - drag.x0), s.h - pad.t - pad.b);
      }
      if (hover !== null) {
        c.strokeStyle = "rgba(0,0,0,0.45)"; c.lineWidth = 1;
        c.beginPath(); c.moveTo(px(hover), pad.t); c.lineTo(px(hover), s.h - pad.b); c.stroke();
        spec.series.forEach(function (series) {
          if (!series.t.length) { return; }
          var k = nearest(series.t, hover), y = series.y[k];
          if (y === null) { return; }
          c.fillStyle = series.color; c.beginPath(); c.arc(px(series.t[k]), py(y), 3, 0, 2 * Math.PI); c.fill();
        });
      }
    }

    function readout(t) {
      var parts = ["t = " + fmt(t, 3) + " s"];
      spec.series.forEach(function (series) {
        if (!series.t.length) { return; }
        var k = nearest(series.t, t);
        if (series.y[k] !== null && Math.abs(series.t[k] - t) <= (view[1] - view[0]) * 0.02) {
          parts.push(series.name + " " + fmt(series.y[k], spec.digits) + (spec.unit ? " " + spec.unit : ""));
        }
      });
      (spec.spans || []).forEach(function (span, n) {
        if (t >= span[0] && t <= span[1]) { parts.push("finding " + (n + 1) + ": " + span[2] + " (line " + span[3] + ")"); }
      });
      s.readout.textContent = parts.join("  \u00b7  ");
    }

    s.canvas.addEventListener("mousemove", function (event) {
      var p = mousePos(s.canvas, event);
      if (drag) { drag.x1 = p.x; }
      hover = (p.x >= pad.l && p.x <= s.w - pad.r) ? tx(p.x) : null;
      if (hover !== null) { readout(hover); }
      draw();
    });
    s.canvas.addEventListener("mouseleave", function () { hover = null; drag = null; draw(); });
    s.canvas.addEventListener("mousedown", function (event) { var p = mousePos(s.canvas, event); drag = { x0: p.x, x1: p.x }; });
    s.canvas.addEventListener("mouseup", function () {
      if (drag && Math.abs(drag.x1 - drag.x0) > 4) {
        var a = tx(Math.min(drag.x0, drag.x1)), b = tx(Math.max(drag.x0, drag.x1));
        view = [Math.max(a, full[0]), Math.min(b, full[1])];
        drawBase();
      }
      drag = null;
      draw();
    });
    s.canvas.addEventListener("dblclick", function () { view = full.slice(); drawBase(); draw(); });

    addLegend(s, spec.series.map(function (series) { return { name: series.name, color: series.color, dash: series.dash }; })
      .concat((spec.hlines || []).filter(function (l) { return l.legend; }).map(function (l) { return { name: l.legend, color: l.color, dash: true }; }))
      .concat(spec.spans && spec.spans.length ? [{ name: "finding (unsafe span)", fill: SPAN_FILL }] : []));

    var chart = {
      kind: spec.kind,
      redraw: function () { s.resize(); drawBase(); draw(); },
      zoom: function (a, b) { view = [Math.max(a, full[0]), Math.min(b, full[1])]; if (!(view[1] > view[0])) { view = full.slice(); } drawBase(); draw(); },
      reset: function () { view = full.slice(); drawBase(); draw(); }
    };
    chart.redraw();
    return chart;
  }

  // ---- 3D path -----------------------------------------------------------------------------

  function Path3D(container, spec, stops) {
    var n = spec.t.length;
    var s = surface(container, "path3d", n, 380);
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    var pts = [];
    for (var k = 0; k < n; k++) {
      var p = [spec.x[k], spec.y[k], spec.z[k]];
      pts.push(p);
      for (var a = 0; a < 3; a++) { lo[a] = Math.min(lo[a], p[a]); hi[a] = Math.max(hi[a], p[a]); }
    }
    var centre = [0, 1, 2].map(function (a) { return (lo[a] + hi[a]) / 2; });
    var extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1);
    var yaw = -0.6, pitch = 0.35, zoom = 1, drag = null, hover = -1, projected = [];
    var worst = 0;
    for (k = 1; k < n; k++) { if (spec.i[k] !== null && (spec.i[worst] === null || spec.i[k] < spec.i[worst])) { worst = k; } }

    /* z points down (the robot hangs from its base): screen y grows with z */
    function project(p) {
      var x = p[0] - centre[0], y = p[1] - centre[1], z = p[2] - centre[2];
      var cx = Math.cos(yaw), sx = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
      var x1 = cx * x - sx * y, y1 = sx * x + cx * y;
      var depth = cp * y1 - sp * z, down = sp * y1 + cp * z;
      var k = zoom * 0.75 * Math.min(s.w, s.h) / extent;
      return [s.w / 2 + k * x1, s.h / 2 + k * down, depth];
    }

    function drawBase() {
      var c = s.bctx;
      c.clearRect(0, 0, s.w, s.h);
      c.font = FONT;
      var corners = [];
      for (var m = 0; m < 8; m++) { corners.push(project([m & 1 ? hi[0] : lo[0], m & 2 ? hi[1] : lo[1], m & 4 ? hi[2] : lo[2]])); }
      c.strokeStyle = "#ddd"; c.lineWidth = 1;
      [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]].forEach(function (e) {
        c.beginPath(); c.moveTo(corners[e[0]][0], corners[e[0]][1]); c.lineTo(corners[e[1]][0], corners[e[1]][1]); c.stroke();
      });
      var origin = [lo[0], lo[1], lo[2]], len = extent * 0.25;
      ["x", "y", "z"].forEach(function (name, a) {
        var tip = origin.slice(); tip[a] += len;
        var p0 = project(origin), p1 = project(tip);
        c.strokeStyle = AXIS_COLOURS[a]; c.lineWidth = 2;
        c.beginPath(); c.moveTo(p0[0], p0[1]); c.lineTo(p1[0], p1[1]); c.stroke();
        c.fillStyle = AXIS_COLOURS[a]; c.fillText(name, p1[0] + 4, p1[1] + 4);
      });
      projected = pts.map(project);
      if (spec.mode === "dots") {  // one dot per cell, lowest I last (on top)
        for (var d = 0; d < n; d++) {
          c.fillStyle = rgb(colourOf(spec.i[d], stops));
          c.beginPath(); c.arc(projected[d][0], projected[d][1], 2.2, 0, 2 * Math.PI); c.fill();
        }
      } else {
        c.lineWidth = 2.5; c.lineCap = "round";
        for (var k = 1; k < n; k++) {
          var v = spec.i[k] === null || spec.i[k - 1] === null ? null : Math.min(spec.i[k], spec.i[k - 1]);
          c.strokeStyle = rgb(colourOf(v, stops));
          c.beginPath(); c.moveTo(projected[k - 1][0], projected[k - 1][1]); c.lineTo(projected[k][0], projected[k][1]); c.stroke();
        }
      }
      if (n) {
        c.strokeStyle = "#000"; c.lineWidth = 1.5;
        c.beginPath(); c.arc(projected[worst][0], projected[worst][1], 6, 0, 2 * Math.PI); c.stroke();
        c.fillStyle = "#000"; c.fillText("lowest I", projected[worst][0] + 9, projected[worst][1] - 6);
        if (spec.mode !== "dots") { c.fillStyle = "#2a2"; c.beginPath(); c.arc(projected[0][0], projected[0][1], 4, 0, 2 * Math.PI); c.fill(); }
      }
      c.fillStyle = "#666";
      c.fillText("x " + fmt(lo[0], 0) + "…" + fmt(hi[0], 0) + ", y " + fmt(lo[1], 0) + "…" + fmt(hi[1], 0) + ", z " + fmt(lo[2], 0) + "…" + fmt(hi[2], 0) + " mm (z down)", 8, s.h - 8);
    }

    function draw() {
      s.blit();
      if (hover >= 0) {
        var c = s.ctx, q = projected[hover];
        c.strokeStyle = "#000"; c.lineWidth = 2;
        c.beginPath(); c.arc(q[0], q[1], 5, 0, 2 * Math.PI); c.stroke();
      }
    }

    s.canvas.addEventListener("mousedown", function (event) { drag = mousePos(s.canvas, event); });
    window.addEventListener("mouseup", function () { drag = null; });
    s.canvas.addEventListener("mousemove", function (event) {
      var p = mousePos(s.canvas, event);
      if (drag) {
        yaw += (p.x - drag.x) * 0.01;
        pitch = Math.max(-1.5, Math.min(1.5, pitch + (p.y - drag.y) * 0.01));
        drag = p;
        drawBase();
      }
      var best = -1, bestD = 144;
      for (var k = 0; k < projected.length; k++) {
        var dx = projected[k][0] - p.x, dy = projected[k][1] - p.y, d = dx * dx + dy * dy;
        if (d < bestD) { bestD = d; best = k; }
      }
      hover = best;
      if (best >= 0) {
        s.readout.textContent = "t = " + fmt(spec.t[best], 3) + " s  \u00b7  x " + fmt(spec.x[best], 1) + ", y " + fmt(spec.y[best], 1) +
          ", z " + fmt(spec.z[best], 1) + " mm  \u00b7  I " + fmt(spec.i[best], 2) + " mm";
      }
      draw();
    });
    s.canvas.addEventListener("wheel", function (event) {
      event.preventDefault();
      zoom = Math.max(0.2, Math.min(20, zoom * (event.deltaY < 0 ? 1.15 : 1 / 1.15)));
      drawBase(); draw();
    }, { passive: false });
    addIndexLegend(s, stops);
    var plot = { redraw: function () { s.resize(); drawBase(); draw(); } };
    plot.redraw();
    return plot;
  }

  function addIndexLegend(s, stops) {
    var stop = stops[1][0], release = stops[3][0];
    addLegend(s, [
      { name: "I < " + fmt(stop, 0) + " mm (stop)", fill: rgb(colourOf(stop * 0.7, stops)) },
      { name: fmt(stop, 0) + "\u2013" + fmt(release, 0) + " mm", fill: rgb(colourOf((stop + release) / 2, stops)) },
      { name: "\u2265 " + fmt(release, 0) + " mm (release), darker: more margin", fill: rgb(colourOf(release * 1.6, stops)) }
    ]);
  }

  // ---- singularity map ----------------------------------------------------------------------

  function MapPlot(container, spec, stops, style) {
    var nu = spec.u[2], nv = spec.v[2];
    var s = surface(container, "map", nu * nv, 400);
    var pad = { l: 62, r: 16, t: 10, b: 40 };
    var image = document.createElement("canvas");
    image.width = nu; image.height = nv;
    var ictx = image.getContext("2d"), pixels = ictx.createImageData(nu, nv);
    for (var row = 0; row < nv; row++) {
      for (var col = 0; col < nu; col++) {
        var cell = row * nu + col, value = spec.index[cell], kind = spec.cells.charCodeAt(cell) - 48;
        var colour = kind === 2 || value === null ? style.unreachable : colourOf(value, stops);
        if (kind === 1) { colour = greyed(colour, style); }
        var at = ((nv - 1 - row) * nu + col) * 4;  // image row 0 at the top: highest v
        pixels.data[at] = colour[0]; pixels.data[at + 1] = colour[1]; pixels.data[at + 2] = colour[2]; pixels.data[at + 3] = 255;
      }
    }
    ictx.putImageData(pixels, 0, 0);
    var hover = null;
    function box() {
      var width = Math.min(s.w - pad.l - pad.r, (s.h - pad.t - pad.b) * 1.4);
      return { x: pad.l, y: pad.t, w: width, h: s.h - pad.t - pad.b };
    }
    function px(u) { var b = box(); return b.x + (u - spec.u[0]) / (spec.u[1] - spec.u[0]) * b.w; }
    function py(v) { var b = box(); return b.y + b.h - (v - spec.v[0]) / (spec.v[1] - spec.v[0]) * b.h; }

    function drawBase() {
      var c = s.bctx, b = box();
      c.clearRect(0, 0, s.w, s.h);
      c.font = FONT;
      c.imageSmoothingEnabled = false;
      c.drawImage(image, b.x, b.y, b.w, b.h);
      c.save(); c.beginPath(); c.rect(b.x, b.y, b.w, b.h); c.clip();
      [1, 0].forEach(function (level) {  // release (thin, grey) under stop (black)
        var segments = spec.contours[level];
        c.strokeStyle = style.contours[level]; c.lineWidth = level ? 0.8 : 1.3; c.lineCap = "round";
        c.beginPath();
        for (var k = 0; k + 3 < segments.length; k += 4) { c.moveTo(px(segments[k]), py(segments[k + 1])); c.lineTo(px(segments[k + 2]), py(segments[k + 3])); }
        c.stroke();
      });
      if (spec.path && spec.path_mode === "dots") {
        c.fillStyle = "#000";
        for (var d = 0; d < spec.path[0].length; d++) { c.fillRect(px(spec.path[0][d]) - 1, py(spec.path[1][d]) - 1, 2, 2); }
      } else if (spec.path) {
        [["#fff", 3.5], ["#000", 1.5]].forEach(function (pen) {
          c.strokeStyle = pen[0]; c.lineWidth = pen[1]; c.beginPath();
          for (var k = 0; k < spec.path[0].length; k++) {
            var x = px(spec.path[0][k]), y = py(spec.path[1][k]);
            if (k) { c.lineTo(x, y); } else { c.moveTo(x, y); }
          }
          c.stroke();
        });
      }
      var cx = px(spec.centre[0]), cy = py(spec.centre[1]);
      c.strokeStyle = "#fff"; c.lineWidth = 4;
      c.beginPath(); c.moveTo(cx - 7, cy); c.lineTo(cx + 7, cy); c.moveTo(cx, cy - 7); c.lineTo(cx, cy + 7); c.stroke();
      c.strokeStyle = "#000"; c.lineWidth = 2; c.stroke();
      c.restore();
      c.strokeStyle = "#666"; c.lineWidth = 1; c.strokeRect(b.x, b.y, b.w, b.h);
      c.fillStyle = "#333"; c.textAlign = "center";
      niceTicks(spec.u[0], spec.u[1], 7).forEach(function (u) { c.fillText(tickText(u), px(u), b.y + b.h + 15); });
      c.fillText(spec.axes[0] + " [" + spec.units[0] + "]", b.x + b.w / 2, b.y + b.h + 33);
      c.textAlign = "right";
      niceTicks(spec.v[0], spec.v[1], 7).forEach(function (v) { c.fillText(tickText(v), b.x - 6, py(v) + 4); });
      c.save(); c.translate(14, b.y + b.h / 2); c.rotate(-Math.PI / 2); c.textAlign = "center";
      c.fillText(spec.axes[1] + " [" + spec.units[1] + "]", 0, 0); c.restore();
    }

    function draw() {
      s.blit();
      if (hover) {
        var c = s.ctx;
        c.strokeStyle = "#000"; c.lineWidth = 1;
        c.strokeRect(hover.x - 4, hover.y - 4, 8, 8);
      }
    }

    s.canvas.addEventListener("mousemove", function (event) {
      var p = mousePos(s.canvas, event), b = box();
      if (p.x < b.x || p.x > b.x + b.w || p.y < b.y || p.y > b.y + b.h) { hover = null; draw(); return; }
      var col = Math.min(nu - 1, Math.max(0, Math.round((p.x - b.x) / b.w * (nu - 1))));
      var row = Math.min(nv - 1, Math.max(0, Math.round((b.y + b.h - p.y) / b.h * (nv - 1))));
      var cell = row * nu + col, value = spec.index[cell], kind = spec.cells.charCodeAt(cell) - 48;
      var u = spec.u[0] + (spec.u[1] - spec.u[0]) * col / (nu - 1), v = spec.v[0] + (spec.v[1] - spec.v[0]) * row / (nv - 1);
      var what = kind === 2 || value === null ? "unreachable" : "I " + fmt(value, 2) + " mm" + (kind === 1 ? " (outside joint limits)" : "");
      s.readout.textContent = spec.axes[0] + " " + fmt(u, 1) + " " + spec.units[0] + ", " + spec.axes[1] + " " + fmt(v, 1) + " " + spec.units[1] + "  \u00b7  " + what;
      hover = { x: p.x, y: p.y };
      draw();
    });
    s.canvas.addEventListener("mouseleave", function () { hover = null; draw(); });
    var fixed = document.createElement("div");
    fixed.className = "fixed";
    fixed.textContent = "fixed: " + spec.fixed.map(function (f) { return f[0] + " " + fmt(f[1], 1) + " " + f[2]; }).join(", ");
    s.legend.parentNode.insertBefore(fixed, s.legend);
    addIndexLegend(s, stops);
    addLegend(s, [
      { name: "outside joint limits", fill: rgb(greyed(colourOf(stops[4][0], stops), style)) },
      { name: "unreachable", fill: rgb(style.unreachable) },
      { name: "I = stop", color: style.contours[0] },
      { name: "I = release", color: style.contours[1] }
    ].concat(spec.path ? [{ name: "path (projected)", color: "#000" }] : []));
    var plot = { redraw: function () { s.resize(); drawBase(); draw(); } };
    plot.redraw();
    return plot;
  }

  // ---- wiring -----------------------------------------------------------------------------

  function thresholdLines(data) {
    return [
      { y: data.thresholds.stop, label: "stop " + fmt(data.thresholds.stop, 1), color: "#b30000", below: true },
      { y: data.thresholds.release, label: "release " + fmt(data.thresholds.release, 1), color: "#e08a00" }
    ];
  }

  function build(element, data) {
    var kind = element.dataset.hcPlot;
    var stops = data.colormap;
    var style = data.map_style;
    if (kind === "index") {
      return TimeChart(element, { kind: "index", t: data.index.t, series: data.index.series, hlines: thresholdLines(data), spans: data.spans,
        markers: data.index.trips || [], minimum: data.index.minimum, ylabel: "I [mm]", unit: "mm", digits: 3 });
    }
    if (kind === "joints") {
      var seen = {}, lines = [];
      data.joints.limits.forEach(function (pair) {
        pair.forEach(function (value) { if (value !== null && !seen[value]) { seen[value] = 1; lines.push({ y: value, color: "#777", dash: [3, 3] }); } });
      });
      if (lines.length) { lines[0].legend = "joint limits"; }
      var ylabel = data.joints.ylabel || "q [deg]";  // leg lengths in mm on prismatic robots
      return TimeChart(element, { kind: "joints", t: data.joints.t, series: data.joints.series, hlines: lines, spans: data.spans, ylabel: ylabel, unit: /\[mm\]/.test(ylabel) ? "mm" : "deg", digits: 2 });
    }
    if (kind === "path3d") { return Path3D(element, data.path3d, stops); }
    if (kind === "map") { return MapPlot(element, data.maps[Number(element.dataset.map || 0)], stops, style); }
    if (kind === "escape") {
      var entry = data.escapes[Number(element.dataset.escape)], panel = element.dataset.panel;
      var series = entry[panel].map(function (item, a) { return { name: item.name, t: entry.t, y: item.y, color: AXIS_COLOURS[a % 3], width: 1.5 }; });
      var hlines = panel === "index" ? [{ y: entry.release, label: "release " + fmt(entry.release, 1), color: "#e08a00", legend: "release threshold" }] : [];
      var label = { position: "\u0394 position [mm]", orientation: "\u0394 angle [deg]", index: "I [mm]" }[panel];
      return TimeChart(element, { kind: "escape", series: series, hlines: hlines, ylabel: label, xlabel: "t from escape start [s]",
        unit: panel === "orientation" ? "deg" : "mm", digits: 3, height: 170 });
    }
    throw new Error("unknown plot kind " + kind);
  }

  /* {"p": integer steps, "s": scale} -> plain numbers (see jsonable.packed): each step adds to
     the previous value (absolute after a gap or at the start), [step, count] repeats a step,
     null is a gap */
  function unpack(node) {
    if (Array.isArray(node)) { return node.map(unpack); }
    if (node === null || typeof node !== "object") { return node; }
    if (Array.isArray(node.p) && typeof node.s === "number" && Object.keys(node).length === 2) {
      var out = [], previous = null;
      node.p.forEach(function (step) {
        if (step === null) { out.push(null); previous = null; return; }
        var repeat = Array.isArray(step) ? step[1] : 1, value = Array.isArray(step) ? step[0] : step;
        for (var r = 0; r < repeat; r++) {
          previous = previous === null ? value : previous + value;
          out.push(previous * node.s);
        }
      });
      return out;
    }
    var copy = {};
    Object.keys(node).forEach(function (key) { copy[key] = unpack(node[key]); });
    return copy;
  }

  function boot() {
    var node = document.getElementById("hc-data");
    if (!node) { return; }
    var data = unpack(JSON.parse(node.textContent));
    Array.prototype.forEach.call(document.querySelectorAll("[data-hc-plot]"), function (element) {
      var plot = build(element, data);
      allPlots.push(plot);
      if (plot.zoom && (plot.kind === "index" || plot.kind === "joints")) { timeCharts.push(plot); }
    });
    Array.prototype.forEach.call(document.querySelectorAll("tr[data-t0]"), function (row) {
      row.addEventListener("click", function () {
        var a = Number(row.dataset.t0), b = Number(row.dataset.t1), margin = Math.max((b - a) * 0.5, 0.05);
        timeCharts.forEach(function (chart) { chart.zoom(a - margin, b + margin); });
        var first = document.querySelector("[data-hc-plot=index]");
        if (first) { first.scrollIntoView({ behavior: "smooth", block: "center" }); }
      });
    });
    var pending = null;
    window.addEventListener("resize", function () {
      if (pending) { clearTimeout(pending); }
      pending = setTimeout(function () { allPlots.forEach(function (plot) { plot.redraw(); }); }, 100);
    });
  }

  if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", boot); } else { boot(); }
})();
