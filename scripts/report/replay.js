// The replay of one run in report.html. Unpacks the document that replay_data.py packed
// into #replay-data and draws the team at time t in an SVG whose user units are world
// metres (the group #replay-world flips y, so world coordinates are used as they are).
"use strict";

(function () {
  const SVG = "http://www.w3.org/2000/svg";
  // matplotlib's default colours, so a robot has the same colour here as in the figures.
  const COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf"];
  const FORCE_COLOURS = { structure: "#1f5fbf", environment: "#e07b00", attraction: "#2a9d2a", total: "#111111" };
  const STRAIN_FULL_SCALE = 0.3;  // a link stretched or squeezed by 30 % of its rest distance takes the full colour

  function element(name, attributes, parent) {
    const e = document.createElementNS(SVG, name);
    for (const key in attributes) e.setAttribute(key, attributes[key]);
    if (parent) parent.appendChild(e);
    return e;
  }

  // [x0, y0, dx1, dy1, ...] in cm as absolute metres.
  function undifference(d) {
    const out = new Float64Array(d.length);
    let x = 0, y = 0;
    for (let i = 0; i + 1 < d.length; i += 2) {
      x += d[i];
      y += d[i + 1];
      out[i] = x / 100;
      out[i + 1] = y / 100;
    }
    return out;
  }

  // The last index whose time is at most t_ms (0 before the first).
  function indexAt(times_ms, t_ms) {
    let lo = 0, hi = times_ms.length - 1;
    if (hi < 0 || t_ms < times_ms[0]) return hi < 0 ? -1 : 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times_ms[mid] <= t_ms) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function strainColour(strain) {
    const s = Math.max(-1, Math.min(1, strain / STRAIN_FULL_SCALE));
    const grey = [150, 150, 150], blue = [33, 102, 172], red = [178, 24, 43];
    const to = s < 0 ? blue : red, a = Math.abs(s);
    const c = grey.map((g, k) => Math.round(g + (to[k] - g) * a));
    return "rgb(" + c.join(",") + ")";
  }

  async function unpack(base64) {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
    return JSON.parse(await new Response(stream).text());
  }

  function pathOfPoints(xy) {
    let d = "";
    for (let i = 0; i + 1 < xy.length; i += 2) d += (i === 0 ? "M" : "L") + xy[i].toFixed(3) + " " + xy[i + 1].toFixed(3);
    return d;
  }

  function start(run) {
    const section = document.getElementById("replay");
    const svg = document.getElementById("replay-view");
    const slider = document.getElementById("replay-time");
    const clock = document.getElementById("replay-clock");
    const play = document.getElementById("replay-play");
    const speed = document.getElementById("replay-speed");
    const picker = document.getElementById("replay-robot");
    const zoom = document.getElementById("replay-zoom");
    const readout = document.getElementById("replay-readout");
    const n = run.robots.length;
    const times = run.time_ms;
    const poses = run.poses.map((p) => ({
      x: p.x_mm.map((v) => v / 1000), y: p.y_mm.map((v) => v / 1000), heading: p.heading_mrad.map((v) => v / 1000),
      v: p.v_cmps, w: p.w_mradps, clearance: p.clearance_mm,
    }));
    const plans = (run.plans || []).map((p) => ({ time_ms: p.time_ms, replans: p.replans, path: undifference(p.path_dcm) }));
    const planTimes = plans.map((p) => p.time_ms);
    const cycles = run.cycles || null;

    // The whole run's extent, with a margin [m].
    let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
    const include = (x, y) => { xmin = Math.min(xmin, x); xmax = Math.max(xmax, x); ymin = Math.min(ymin, y); ymax = Math.max(ymax, y); };
    poses.forEach((p) => p.x.forEach((x, i) => include(x, p.y[i])));
    if (run.goal_m) include(run.goal_m[0], run.goal_m[1]);
    const margin = 1.5;
    const runView = [xmin - margin, xmax + margin, ymin - margin, ymax + margin];
    const setView = (v) => svg.setAttribute("viewBox", [v[0], -v[3], v[1] - v[0], v[3] - v[2]].map((c) => c.toFixed(3)).join(" "));

    const world = element("g", { id: "replay-world", transform: "scale(1,-1)" }, svg);
    if (run.map) {
      const [x0, y0] = run.map.origin_m, [w, h] = run.map.size_m;
      // Inside the flipped group the image is flipped back, so it stands upright.
      element("image", { id: "replay-map", href: "data:image/png;base64," + run.map.png_base64, x: x0, y: -(y0 + h),
        width: w, height: h, preserveAspectRatio: "none", transform: "scale(1,-1)" }, world);
    }
    const trails = element("g", { class: "trails" }, world);
    poses.forEach((p, k) => {
      const xy = [];
      p.x.forEach((x, i) => xy.push(x, p.y[i]));
      element("path", { d: pathOfPoints(xy), stroke: COLOURS[k % COLOURS.length] }, trails);
    });
    const planPath = element("path", { id: "replay-plan", class: "plan" }, world);
    const links = run.links.map(() => element("line", { class: "link" }, world));
    const scanGroup = element("g", { id: "replay-scan" }, world);
    const returnsPath = element("path", { class: "returns" }, scanGroup);
    const segmentsPath = element("path", { class: "segments" }, scanGroup);
    const forceGroup = element("g", { id: "replay-forces" }, world);
    const defs = element("defs", {}, svg);
    const forceLines = {};
    for (const key in FORCE_COLOURS) {
      const marker = element("marker", { id: "arrow-" + key, viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 6,
        markerHeight: 6, orient: "auto-start-reverse" }, defs);
      element("path", { d: "M0 0 L10 5 L0 10 z", fill: FORCE_COLOURS[key] }, marker);
      forceLines[key] = element("line", { class: "force", stroke: FORCE_COLOURS[key], "marker-end": "url(#arrow-" + key + ")" }, forceGroup);
    }
    if (run.goal_m) {
      element("circle", { id: "replay-goal", class: "goal", cx: run.goal_m[0], cy: run.goal_m[1], r: 0.3 }, world);
    }
    if (run.closest) {
      const c = element("circle", { id: "replay-closest", class: "closest", cx: run.closest.x_m, cy: run.closest.y_m, r: 0.25 }, world);
      element("title", {}, c).textContent = "closest approach: " + run.closest.clearance_m.toFixed(3) + " m, " +
        run.closest.robot + " at t = " + run.closest.time_s.toFixed(1) + " s";
    }
    if (run.contact && run.contact.x_m !== undefined && run.contact.x_m !== null) {
      const g = element("g", { id: "replay-contact", class: "contact", transform: "translate(" + run.contact.x_m + "," + run.contact.y_m + ")" }, world);
      element("path", { d: "M-0.35 -0.35 L0.35 0.35 M-0.35 0.35 L0.35 -0.35" }, g);
      element("title", {}, g).textContent = "contact: " + run.contact.description;
    }
    const peopleGroup = element("g", { id: "replay-people" }, world);
    const people = run.people && run.people.time_ms.length
      ? run.people.positions_cm[0].filter((_, i) => i % 2 === 0).map(() => element("circle", { class: "person", r: run.people.radius_m }, peopleGroup))
      : [];
    const [length, width] = run.footprint_m || [0.5, 0.5];
    const robots = run.robots.map((name, k) => {
      const g = element("g", { id: "replay-robot-" + k, class: "robot", "data-robot": name }, world);
      element("rect", { x: -length / 2, y: -width / 2, width: length, height: width, fill: COLOURS[k % COLOURS.length] }, g);
      // The heading mark sits in the front half, so the body's centre shows the robot's colour.
      element("path", { class: "heading", d: "M" + (length / 2) + " 0 L" + (length / 2 - 0.16) + " 0.1 L" + (length / 2 - 0.16) + " -0.1 z" }, g);
      element("title", {}, g).textContent = name;
      return g;
    });
    run.robots.forEach((name, k) => {
      const option = document.createElement("option");
      option.value = String(k);
      option.textContent = name + (name === run.leader ? " (leader)" : "");
      picker.appendChild(option);
    });
    picker.value = String(Math.min(1, n - 1));

    // One scale for every force arrow: the largest total force drawn 1.5 m long.
    let maxForce = 0;
    if (cycles) cycles.forEach((c) => { for (let i = 0; i + 1 < c.total_cN.length; i += 2) maxForce = Math.max(maxForce, Math.hypot(c.total_cN[i], c.total_cN[i + 1]) / 100); });
    const metresPerNewton = maxForce > 0 ? 1.5 / maxForce : 0;
    const scaleNote = document.getElementById("replay-force-scale");
    if (scaleNote) scaleNote.textContent = maxForce > 0 ? "an arrow 1 m long is " + (1 / metresPerNewton).toFixed(1) + " N" : "";

    const end_s = times[times.length - 1] / 1000;
    slider.min = "0";
    slider.max = String(end_s);
    slider.step = "any";
    let t_s = 0;

    function draw() {
      const t_ms = Math.round(t_s * 1000);
      const i = indexAt(times, t_ms);
      clock.textContent = "t = " + (times[i] / 1000).toFixed(1) + " s of " + end_s.toFixed(1) + " s";
      section.dataset.timeS = String(times[i] / 1000);
      section.dataset.index = String(i);
      poses.forEach((p, k) => {
        robots[k].setAttribute("transform", "translate(" + p.x[i].toFixed(4) + "," + p.y[i].toFixed(4) + ") rotate(" +
          (p.heading[i] * 180 / Math.PI).toFixed(3) + ")");
      });
      run.links.forEach(([a, b, rest], k) => {
        const ax = poses[a].x[i], ay = poses[a].y[i], bx = poses[b].x[i], by = poses[b].y[i];
        const strain = (Math.hypot(bx - ax, by - ay) - rest) / rest;
        const line = links[k];
        line.setAttribute("x1", ax); line.setAttribute("y1", ay); line.setAttribute("x2", bx); line.setAttribute("y2", by);
        line.setAttribute("stroke", strainColour(strain));
        line.dataset.strain = strain.toFixed(3);
      });
      const plan = plans.length ? plans[Math.max(0, indexAt(planTimes, t_ms))] : null;
      planPath.setAttribute("d", plan && plan.time_ms <= t_ms ? pathOfPoints(plan.path) : "");
      if (people.length) {
        const j = indexAt(run.people.time_ms, t_ms), at = run.people.positions_cm[j];
        people.forEach((c, k) => { c.setAttribute("cx", at[2 * k] / 100); c.setAttribute("cy", at[2 * k + 1] / 100); });
      }
      if (zoom.value === "team") {
        let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
        poses.forEach((p) => { x0 = Math.min(x0, p.x[i]); x1 = Math.max(x1, p.x[i]); y0 = Math.min(y0, p.y[i]); y1 = Math.max(y1, p.y[i]); });
        setView([x0 - 4, x1 + 4, y0 - 4, y1 + 4]);
      } else {
        setView(runView);
      }
      drawPicked(t_ms, i);
    }

    function drawPicked(t_ms, i) {
      const k = Number(picker.value);
      const p = poses[k];
      const pose = "translate(" + p.x[i].toFixed(4) + "," + p.y[i].toFixed(4) + ") rotate(" + (p.heading[i] * 180 / Math.PI).toFixed(3) + ")";
      robots.forEach((r, j) => r.classList.toggle("picked", j === k));
      let facts = "<b>" + run.robots[k] + "</b>: v " + (p.v[i] / 100).toFixed(2) + " m/s, w " + (p.w[i] / 1000).toFixed(2) +
        " rad/s, clearance " + (p.clearance[i] === null ? "n/a" : (p.clearance[i] / 1000).toFixed(3) + " m");
      if (!cycles) {
        readout.innerHTML = facts + "; this run recorded no diagnostics (run without --no-diagnostics to see scans and forces)";
        return;
      }
      const c = cycles[k];
      const j = indexAt(c.time_ms, t_ms);
      if (j < 0 || c.time_ms[j] > t_ms) {
        returnsPath.setAttribute("d", ""); segmentsPath.setAttribute("d", "");
        for (const key in forceLines) forceLines[key].setAttribute("visibility", "hidden");
        readout.innerHTML = facts;
        return;
      }
      // Returns and segments are in the robot frame: placed at the robot's true pose.
      scanGroup.setAttribute("transform", pose);
      const returns = undifference(c.returns_dcm[j]);
      let d = "";
      for (let q = 0; q + 1 < returns.length; q += 2) d += "M" + (returns[q] - 0.02).toFixed(3) + " " + (returns[q + 1] - 0.02).toFixed(3) + "h0.04v0.04h-0.04z";
      returnsPath.setAttribute("d", d);
      const s = c.segments_cm[j];
      let sd = "";
      for (let q = 0; q + 3 < s.length; q += 4) sd += "M" + s[q] / 100 + " " + s[q + 1] / 100 + "L" + s[q + 2] / 100 + " " + s[q + 3] / 100;
      segmentsPath.setAttribute("d", sd);
      const shown = [];
      for (const key in forceLines) {
        const fx = c[key + "_cN"][2 * j] / 100, fy = c[key + "_cN"][2 * j + 1] / 100;
        const line = forceLines[key];
        const magnitude = Math.hypot(fx, fy);
        line.setAttribute("visibility", magnitude > 1e-9 ? "visible" : "hidden");
        line.setAttribute("x1", p.x[i]); line.setAttribute("y1", p.y[i]);
        line.setAttribute("x2", p.x[i] + fx * metresPerNewton); line.setAttribute("y2", p.y[i] + fy * metresPerNewton);
        if (magnitude > 1e-9) shown.push(key + " " + magnitude.toFixed(2) + " N");
      }
      const stop = run.safe_stop_names[c.safe_stop[j]];
      facts += "; " + (c.returns_dcm[j].length / 2) + " returns, " + (s.length / 4) + " segments";
      if (shown.length) facts += "; forces: " + shown.join(", ");
      const bound = (value, scale, unit) => (value === null ? "clear" : (value / scale).toFixed(2) + " " + unit);
      facts += "; braking limit: free ahead " + bound(c.free_ahead_cm[j], 100, "m") + ", turn left " +
        bound(c.free_left_mrad[j], 1000, "rad") + ", right " + bound(c.free_right_mrad[j], 1000, "rad");
      if (stop !== "none") facts += "; safe stop: " + stop;
      if (c.giving_way[j]) facts += "; giving way";
      if (c.stall_relief[j]) facts += "; stall relief";
      if (c.turning_round[j]) facts += "; turning round";
      if (c.sweep_limited[j]) facts += "; slowed by the stopping sweep";
      readout.innerHTML = facts;
    }

    function setTime(seconds) {
      t_s = Math.max(0, Math.min(end_s, seconds));
      slider.value = String(t_s);
      draw();
    }

    let playing = false, lastFrame = null;
    function frame(now) {
      if (!playing) return;
      if (lastFrame !== null) setTime(t_s + (now - lastFrame) / 1000 * Number(speed.value));
      lastFrame = now;
      if (t_s >= end_s) { setPlaying(false); return; }
      requestAnimationFrame(frame);
    }
    function setPlaying(on) {
      playing = on;
      play.textContent = on ? "Pause" : "Play";
      section.dataset.playing = on ? "1" : "0";
      lastFrame = null;
      if (on) {
        if (t_s >= end_s) setTime(0);
        requestAnimationFrame(frame);
      }
    }
    slider.addEventListener("input", () => setTime(Number(slider.value)));
    play.addEventListener("click", () => setPlaying(!playing));
    picker.addEventListener("change", draw);
    zoom.addEventListener("change", draw);
    section.hidden = false;
    setTime(0);
    section.dataset.ready = "1";
  }

  async function main() {
    const source = document.getElementById("replay-data");
    const section = document.getElementById("replay");
    if (!source || !section) return;
    if (typeof DecompressionStream === "undefined") {
      section.hidden = false;
      section.textContent = "This browser cannot unpack the replay (it lacks DecompressionStream); the figures below show the run.";
      return;
    }
    start(await unpack(source.textContent.trim()));
  }
  main().catch((error) => { console.error("replay: " + error); });
})();
