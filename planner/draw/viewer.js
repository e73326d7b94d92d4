/* viewer.js: the interactive view of `lockplan draw -o OUT.html`, embedded
 * in the file at build time (planner/draw/out_html.c); it reads the scene
 * from the constant TDCR the file defines and uses nothing else: canvas 2D,
 * no network, no external script or font.
 *
 * Projection: orthographic, as the pictures (tdcr_draw.h): the viewer looks
 * from w = (sin az cos el, -cos az cos el, sin el), right = (cos az, sin az,
 * 0), up = w x right; front (0, 0), side (90, 0), top (0, 90), iso (45,
 * 35.26). Drag to rotate, wheel to zoom, double-click to reset. The slider
 * and play button step through the frames: the shapes of the tension path
 * into each step (its waypoints, open circles on the trail, and shapes
 * between them), then the step; a measurements file's frames are its
 * readings, with the measured points (diamonds) and a line from each to its
 * model disk. Forces are arrows, moments double arrows along their axis
 * with an arc turning as they do. The page opens at #step=K (#point=P: at
 * waypoint P of the path into step K; #view=NAME; #size=WxH fixes the
 * canvas's pixels) when the URL says so; the file's --view grid shows
 * front, side and top beside the turning view. After every drawing it writes
 * what it drew into the pre element "tdcr-report": the step, role and
 * waypoint, the tip it drew (m, base frame: the last point of the backbone
 * curve) and that tip's pixel, and a reading's measured points (disk,
 * position in m, pixel, error in m).
 */
"use strict";
(function () {
  const D = TDCR;
  const canvas = document.getElementById("c");
  const ctx = canvas.getContext("2d");
  const slider = document.getElementById("slider");
  const label = document.getElementById("label");
  const overlay = document.getElementById("overlay");
  const report = document.getElementById("tdcr-report");
  const DEG = Math.PI / 180;
  const VIEWS = { front: [0, 0], side: [90, 0], top: [0, 90], iso: [45, Math.atan(Math.SQRT1_2) / DEG] };
  let az = 45, el = VIEWS.iso[1], zoom = 1, timer = null;

  const nFrame = Math.max(...D.panels.map((p) => p.shapes.length));
  slider.max = String(nFrame - 1);

  function viewMatrix() {
    return viewOf(az, el);
  }

  function viewOf(azDeg, elDeg) {
    const a = azDeg * DEG, e = elDeg * DEG;
    const w = [Math.sin(a) * Math.cos(e), -Math.cos(a) * Math.cos(e), Math.sin(e)];
    const r = [Math.cos(a), Math.sin(a), 0];
    const u = [w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]];
    return [r, u, w];
  }

  /* bounds of everything, so that no rotation clips */
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  function grow(p, r) {
    for (let i = 0; i < 3; i++) {
      lo[i] = Math.min(lo[i], p[i] - r);
      hi[i] = Math.max(hi[i], p[i] + r);
    }
  }
  function growList(a) {
    for (let i = 0; i + 2 < a.length; i += 3) grow([a[i], a[i + 1], a[i + 2]], 0);
  }
  for (const p of D.panels) {
    for (const s of p.shapes) for (const run of s.runs) growList(run.pts);
    for (const t of p.trails) growList(t.pts);
    for (const m of p.meas) for (const pt of m.pts) grow(pt.slice(1, 4), 0);
    for (const o of p.obstacles) {
      const r = o.kind === "box" ? 0.5 * Math.hypot(...o.size) : o.kind === "sphere" ? o.radius : Math.hypot(o.radius, 0.5 * o.length);
      grow(o.center, r);
    }
    if (p.workspace) {
      grow(p.workspace.min, 0);
      grow(p.workspace.max, 0);
    }
    grow([0, 0, 0], 0);
  }
  const centre = [0, 1, 2].map((i) => 0.5 * (lo[i] + hi[i]));
  const radius = Math.max(0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]), 1e-3);

  function lighten(hex, t) {
    const v = parseInt(hex.slice(1), 16);
    const c = [16, 8, 0].map((s) => Math.round(((v >> s) & 255) + t * (255 - ((v >> s) & 255))));
    return "rgb(" + c.join(",") + ")";
  }

  /* a cell's projection: p (m) -> pixel */
  function projector(V, c) {
    const s = (zoom * Math.min(c.w, c.h)) / (2.1 * radius);
    const cx = c.x + c.w / 2, cy = c.y + c.h / 2;
    const dot = (a, p) => a[0] * (p[0] - centre[0]) + a[1] * (p[1] - centre[1]) + a[2] * (p[2] - centre[2]);
    return { s: s, at: (p) => [cx + s * dot(V[0], p), cy - s * dot(V[1], p)] };
  }

  /* the canvas's cells: one per panel side by side, each in the view the
     mouse turns; --view grid (one drawing): front, side and top fixed and
     the turning view, 2 x 2 as the pictures' grid */
  const grid = D.view === "grid" && D.panels.length === 1;
  function cells() {
    const W = canvas.width, H = canvas.height, n = D.panels.length;
    if (!grid) return D.panels.map((p, i) => ({ p: p, x: (W / n) * i, y: 0, w: W / n, h: H, V: null, name: "" }));
    return ["front", "side", "top", null].map((v, i) => ({
      p: D.panels[0], x: (i % 2) * (W / 2), y: Math.floor(i / 2) * (H / 2), w: W / 2, h: H / 2,
      V: v ? viewOf(VIEWS[v][0], VIEWS[v][1]) : null, name: v ? v + " view" : "",
    }));
  }

  function polyline(P, a, colour, width, closed, fill) {
    if (a.length < 6) return;
    ctx.beginPath();
    for (let i = 0; i + 2 < a.length; i += 3) {
      const q = P.at([a[i], a[i + 1], a[i + 2]]);
      if (i === 0) ctx.moveTo(q[0], q[1]);
      else ctx.lineTo(q[0], q[1]);
    }
    if (closed) ctx.closePath();
    if (fill) {
      ctx.fillStyle = fill;
      ctx.fill();
    }
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.stroke();
  }

  function circle3(c, ex, ey, r) {
    const a = [];
    for (let k = 0; k <= 32; k++) {
      const t = (2 * Math.PI * k) / 32;
      for (let i = 0; i < 3; i++) a.push(c[i] + r * (Math.cos(t) * ex[i] + Math.sin(t) * ey[i]));
    }
    return a;
  }

  function perp(ax) {
    let t = Math.abs(ax[0]) > 0.9 ? [0, 1, 0] : [1, 0, 0];
    const d = t[0] * ax[0] + t[1] * ax[1] + t[2] * ax[2];
    let ex = t.map((v, i) => v - d * ax[i]);
    const n = Math.hypot(...ex);
    ex = ex.map((v) => v / n);
    const ey = [ax[1] * ex[2] - ax[2] * ex[1], ax[2] * ex[0] - ax[0] * ex[2], ax[0] * ex[1] - ax[1] * ex[0]];
    return [ex, ey];
  }

  function boxEdges(P, lo3, hi3, colour, dashed) {
    ctx.setLineDash(dashed ? [5, 4] : []);
    for (let i = 0; i < 8; i++)
      for (let b = 1; b < 8; b <<= 1) {
        if (i & b) continue;
        const c = (k) => [k & 1 ? hi3[0] : lo3[0], k & 2 ? hi3[1] : lo3[1], k & 4 ? hi3[2] : lo3[2]];
        polyline(P, [...c(i), ...c(i | b)], colour, 1, false, null);
      }
    ctx.setLineDash([]);
  }

  function scene(P, V, p) {
    if (p.workspace) boxEdges(P, p.workspace.min, p.workspace.max, "#777", true);
    for (const o of p.obstacles) {
      if (o.kind === "sphere") {
        const q = P.at(o.center);
        ctx.beginPath();
        ctx.arc(q[0], q[1], P.s * o.radius, 0, 2 * Math.PI);
        ctx.fillStyle = "rgba(138,138,138,0.3)";
        ctx.fill();
        ctx.strokeStyle = "#555";
        ctx.lineWidth = 1;
        ctx.stroke();
      } else if (o.kind === "box") {
        const l3 = o.center.map((c, i) => c - 0.5 * o.size[i]), h3 = o.center.map((c, i) => c + 0.5 * o.size[i]);
        boxEdges(P, l3, h3, "#555", false);
      } else {
        const [ex, ey] = perp(o.axis);
        for (const sgn of [-0.5, 0.5]) {
          const c = o.center.map((v, i) => v + sgn * o.length * o.axis[i]);
          polyline(P, circle3(c, ex, ey, o.radius), "#555", 1, true, "rgba(138,138,138,0.3)");
        }
        for (const t of [0, Math.PI / 2, Math.PI, 1.5 * Math.PI]) {
          const a = [];
          for (const sgn of [-0.5, 0.5])
            for (let i = 0; i < 3; i++)
              a.push(o.center[i] + sgn * o.length * o.axis[i] + o.radius * (Math.cos(t) * ex[i] + Math.sin(t) * ey[i]));
          polyline(P, a, "#555", 1, false, null);
        }
      }
    }
    const L = 0.15 * p.length, cols = ["#cc2222", "#22aa22", "#2222cc"];
    for (let a = 0; a < 3; a++) {
      const e = [0, 0, 0];
      e[a] = L;
      polyline(P, [0, 0, 0, ...e], cols[a], 1.5, false, null);
      const q = P.at(e.map((v) => 1.12 * v));
      ctx.fillStyle = cols[a];
      ctx.fillText("xyz"[a], q[0] - 3, q[1] + 4);
    }
  }

  /* one shape; returns the tip it drew (the last point of its curve) */
  function shape(P, p, s, light, width) {
    if (D.tendons)
      s.tendons.forEach((t, k) => polyline(P, t, lighten(D.colors.tendons[k % 6], light), 0.8, false, null));
    for (const d of s.disks)
      polyline(P, circle3(d.slice(0, 3), d.slice(3, 6), d.slice(6, 9), s.disk_radius), lighten("#444444", light), 0.8, true, "rgba(221,221,221,0.35)");
    let tip = null;
    for (const run of s.runs) {
      polyline(P, run.pts, lighten(run.locked ? D.colors.locked : D.colors.free, light), width, false, null);
      tip = run.pts.slice(run.pts.length - 3);
    }
    for (const [disk, on] of s.mech) {
      const d = s.disks[disk], q = P.at(d.slice(0, 3));
      ctx.fillStyle = ctx.strokeStyle = lighten(D.colors.mech, light);
      ctx.lineWidth = 1.5;
      if (on) ctx.fillRect(q[0] - 4, q[1] - 4, 8, 8);
      else ctx.strokeRect(q[0] - 4, q[1] - 4, 8, 8);
    }
    let fmax = 0, mmax = 0;
    for (const l of s.loads) {
      fmax = Math.max(fmax, Math.hypot(l[3], l[4], l[5]));
      mmax = Math.max(mmax, Math.hypot(l[6], l[7], l[8]));
    }
    const L = 0.2 * p.length;
    for (const l of s.loads) {
      const c = l.slice(0, 3), f = l.slice(3, 6), m = l.slice(6, 9);
      if (fmax > 0 && Math.hypot(...f) > 0) arrow(P, c, f.map((v) => (L * v) / fmax), lighten(D.colors.load, light), 1);
      if (mmax > 0 && Math.hypot(...m) > 0) {
        const colour = lighten(D.colors.moment, light), mn = Math.hypot(...m);
        arrow(P, c, m.map((v) => (L * v) / mmax), colour, 2);
        /* the arc round the axis, in the moment's sense (right-hand rule) */
        const [ex, ey] = perp(m.map((v) => v / mn)), rho = 1.8 * s.disk_radius, a = [];
        for (let k = 0; k <= 24; k++) {
          const t = (1.5 * Math.PI * k) / 24;
          for (let i = 0; i < 3; i++) a.push(c[i] + rho * (Math.cos(t) * ex[i] + Math.sin(t) * ey[i]));
        }
        polyline(P, a, colour, 1.5, false, null);
        const end = a.slice(72), q0 = P.at(end), q1 = P.at(end.map((v, i) => v + 0.7 * rho * ex[i]));
        headAt(q1, q0, colour);
      }
    }
    return tip;
  }

  /* a filled arrow head at pixel b, pointing away from pixel a */
  function headAt(b, a, colour) {
    const dx = b[0] - a[0], dy = b[1] - a[1], len = Math.hypot(dx, dy);
    if (len < 1) return;
    const h = Math.min(9, 0.5 * len + 4), ux = dx / len, uy = dy / len;
    ctx.beginPath();
    ctx.moveTo(b[0], b[1]);
    ctx.lineTo(b[0] - h * ux - 0.5 * h * uy, b[1] - h * uy + 0.5 * h * ux);
    ctx.lineTo(b[0] - h * ux + 0.5 * h * uy, b[1] - h * uy - 0.5 * h * ux);
    ctx.closePath();
    ctx.fillStyle = colour;
    ctx.fill();
  }

  /* an arrow from c along v (m), with one head (a force) or two (a moment) */
  function arrow(P, c, v, colour, heads) {
    const e = c.map((x, i) => x + v[i]);
    polyline(P, [...c, ...e], colour, 2, false, null);
    const a = P.at(c), b = P.at(e), len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (len < 1) return;
    for (let k = 0; k < heads; k++) {
      const t = 1 - (k * Math.min(8, 0.3 * len)) / len;
      headAt([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])], a, colour);
    }
  }

  /* a reading's measured points (diamonds) and their lines to the model's
     disks; returns what was drawn for the report */
  function measured(P, p, step) {
    const out = [];
    for (const m of p.meas) {
      if (m.step !== step) continue;
      for (const pt of m.pts) {
        const q = P.at(pt.slice(1, 4));
        polyline(P, pt.slice(1, 7), D.colors.measured, 1, false, null);
        ctx.beginPath();
        ctx.moveTo(q[0], q[1] - 4.5);
        ctx.lineTo(q[0] + 4.5, q[1]);
        ctx.lineTo(q[0], q[1] + 4.5);
        ctx.lineTo(q[0] - 4.5, q[1]);
        ctx.closePath();
        ctx.fillStyle = D.colors.measured;
        ctx.fill();
        out.push({ disk: pt[0], pos: pt.slice(1, 4), px: q, error: pt[7] });
      }
    }
    return out;
  }

  function measOf(p, step) {
    return p.meas.find((m) => m.step === step);
  }

  /* what a frame is, in words */
  function frameName(p, s) {
    const m = measOf(p, s.step);
    const name = m ? "reading " + s.step + " (" + m.label + ")" : "step " + s.step;
    if (s.role === "waypoint") return name + ", path waypoint " + s.point;
    return name + (s.role === "path" ? " (tension path)" : "");
  }

  function frameShape(p, f) {
    return p.shapes[Math.min(f, p.shapes.length - 1)];
  }

  /* #size=WxH fixes the canvas size (pixels), so two page loads project alike */
  const fixed = /^(\d+)x(\d+)$/.exec(new URLSearchParams(location.hash.slice(1)).get("size") || "");
  if (fixed) {
    canvas.style.width = fixed[1] + "px";
    canvas.style.height = fixed[2] + "px";
  }

  function draw() {
    canvas.width = fixed ? Number(fixed[1]) : canvas.clientWidth || 800;
    canvas.height = fixed ? Number(fixed[2]) : canvas.clientHeight || 600;
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.font = "12px sans-serif";
    const f = Number(slider.value);
    let out = null;
    cells().forEach((c) => {
      const p = c.p, V = c.V || viewMatrix(), P = projector(V, c), cur = frameShape(p, f);
      ctx.save();
      ctx.beginPath();
      ctx.rect(c.x, c.y, c.w, c.h);
      ctx.clip();
      scene(P, V, p);
      if (overlay.checked)
        for (const s of p.shapes)
          if (s.role === "step" && s.step < cur.step) shape(P, p, s, p.is_meas ? 0.6 : (0.6 * (cur.step - s.step)) / Math.max(cur.step - 1, 1), 2);
      for (const t of p.trails)
        if (t.step <= cur.step) polyline(P, t.pts, t.step === cur.step ? D.colors.trail : lighten(D.colors.trail, 0.5), 2, false, null);
      for (const w of p.shapes)
        if (w.role === "waypoint" && w.step <= cur.step) {
          const q = P.at(w.tip);
          ctx.beginPath();
          ctx.arc(q[0], q[1], 3, 0, 2 * Math.PI);
          ctx.fillStyle = "#fff";
          ctx.fill();
          ctx.strokeStyle = D.colors.trail;
          ctx.lineWidth = 1.5;
          ctx.stroke();
        }
      const tip = shape(P, p, cur, 0, 3);
      const q = P.at(tip);
      ctx.beginPath();
      ctx.arc(q[0], q[1], 2.5, 0, 2 * Math.PI);
      ctx.fillStyle = D.colors.free;
      ctx.fill();
      const meas = cur.role === "step" ? measured(P, p, cur.step) : [];
      ctx.fillStyle = "#222";
      ctx.fillText(c.name || (p.title ? p.title + ": " : "") + frameName(p, cur), c.x + 10, c.y + 18);
      ctx.restore();
      /* the report: the first panel's turning view */
      if (!out && !c.V) out = { step: cur.step, role: cur.role, point: cur.point, tip: tip, px: q, measured: meas, name: frameName(p, cur) };
    });
    label.textContent = "frame " + (f + 1) + "/" + nFrame + ": " + out.name;
    report.textContent = JSON.stringify(out);
  }

  function setView(name) {
    if (!VIEWS[name]) return;
    az = VIEWS[name][0];
    el = VIEWS[name][1];
    draw();
  }

  /* the frame of step k's own shape in the first panel, or of waypoint
     point of the path into it */
  function stepFrame(k, point) {
    const i = D.panels[0].shapes.findIndex((s) => s.step === k && (point > 0 ? s.role === "waypoint" && s.point === point : s.role === "step"));
    return i < 0 ? nFrame - 1 : i;
  }

  let drag = null;
  canvas.addEventListener("mousedown", (e) => (drag = [e.clientX, e.clientY]));
  window.addEventListener("mouseup", () => (drag = null));
  window.addEventListener("mousemove", (e) => {
    if (!drag) return;
    az -= 0.4 * (e.clientX - drag[0]);
    el = Math.max(-90, Math.min(90, el + 0.4 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY];
    draw();
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    zoom *= Math.exp(-0.001 * e.deltaY);
    draw();
  });
  canvas.addEventListener("dblclick", () => {
    zoom = 1;
    setView("iso");
  });
  for (const b of document.querySelectorAll("button[data-view]")) b.addEventListener("click", () => setView(b.dataset.view));
  slider.addEventListener("input", draw);
  overlay.addEventListener("change", draw);
  document.getElementById("play").addEventListener("click", (e) => {
    if (timer) {
      clearInterval(timer);
      timer = null;
      e.target.textContent = "play";
      return;
    }
    e.target.textContent = "pause";
    if (Number(slider.value) >= nFrame - 1) slider.value = "0";
    timer = setInterval(() => {
      if (Number(slider.value) >= nFrame - 1) {
        clearInterval(timer);
        timer = null;
        e.target.textContent = "play";
        return;
      }
      slider.value = String(Number(slider.value) + 1);
      draw();
    }, 350);
  });
  window.addEventListener("resize", draw);

  /* readings of a measurements file are not a sequence: each alone at first */
  if (D.panels.every((p) => p.is_meas)) overlay.checked = false;
  const hash = new URLSearchParams(location.hash.slice(1));
  const want = Number(hash.get("step") || D.step);
  slider.value = String(want > 0 ? stepFrame(want, Number(hash.get("point") || 0)) : nFrame - 1);
  if (VIEWS[hash.get("view") || D.view]) {
    az = VIEWS[hash.get("view") || D.view][0];
    el = VIEWS[hash.get("view") || D.view][1];
  }
  draw();
})();
