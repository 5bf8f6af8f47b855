#pragma once

// The page of a scene view: its style, its layout and the script that draws
// SCENE (the scene as JSON) with three.js and its orbit controls.

namespace actpoly::internal {

inline constexpr const char* kScenePageHead = R"html(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>actpoly view</title>
<style>
  body { margin: 0; font: 13px sans-serif; overflow: hidden; background: #fff; }
  #actpoly-panel { position: absolute; top: 8px; left: 8px; background: rgba(255,255,255,0.85);
                   padding: 6px 10px; border: 1px solid #ccc; max-width: 420px; }
  #actpoly-panel h1 { font-size: 15px; margin: 0 0 4px 0; }
  #actpoly-hover { position: absolute; bottom: 8px; left: 8px; background: rgba(255,255,255,0.85); padding: 4px 8px; }
  #actpoly-status { position: absolute; bottom: 8px; right: 8px; color: #888; }
  #actpoly-motion { position: absolute; bottom: 30px; right: 8px; background: rgba(255,255,255,0.85);
                    padding: 6px 10px; border: 1px solid #ccc; width: 420px; display: none; }
  #actpoly-motion input { width: 330px; vertical-align: middle; }
  #actpoly-caption { margin: 4px 0; min-height: 2.6em; }
</style></head><body>
<div id="actpoly-panel"><h1 id="actpoly-title"></h1><div id="actpoly-legend"></div><div id="actpoly-layers"></div></div>
<div id="actpoly-motion"><button id="actpoly-play">play</button> <input id="actpoly-time" type="range" min="0" value="0">
<div id="actpoly-caption"></div><canvas id="actpoly-margin" width="420" height="140"></canvas></div>
<div id="actpoly-hover"></div><div id="actpoly-status">loading</div>
)html";

inline constexpr const char* kScenePageScript = R"js(
(function () {
  const status = document.getElementById("actpoly-status");
  const fail = (what) => { status.textContent = "error: " + what; window.actpolyError = String(what); };
  window.addEventListener("error", (e) => fail(e.message));
  try {
    document.getElementById("actpoly-title").textContent = SCENE.title;
    document.getElementById("actpoly-legend").innerHTML = SCENE.legend.map((l) => "<div>" + l + "</div>").join("");
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio);
    renderer.setSize(window.innerWidth, window.innerHeight);
    document.body.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xffffff);
    scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const sun = new THREE.DirectionalLight(0xffffff, 0.5);
    sun.position.set(1, -2, 3);
    scene.add(sun);
    const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.01, 100);
    camera.up.set(0, 0, 1);
    const colour = (rgb) => new THREE.Color(rgb[0], rgb[1], rgb[2]);
    const layers = {};
    const layer = (name) => {
      if (!layers[name]) { layers[name] = new THREE.Group(); scene.add(layers[name]); }
      return layers[name];
    };
    const pickable = [];
    const addLine = (l, group) => {
      const points = l.points.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
      if (l.closed && points.length) points.push(points[0]);
      group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                               new THREE.LineBasicMaterial({ color: colour(l.rgb) })));
    };
    const addPoint = (p, group) => {
      const ball = new THREE.Mesh(new THREE.SphereGeometry(p.radius, 16, 12),
                                  new THREE.MeshPhongMaterial({ color: colour(p.rgb) }));
      ball.position.set(p.position[0], p.position[1], p.position[2]);
      ball.userData.labels = [p.label];
      group.add(ball);
      pickable.push(ball);
    };
    const addMesh = (m, group) => {
      const geometry = new THREE.BufferGeometry();
      const positions = [];
      for (const t of m.triangles) for (const i of t) positions.push(...m.vertices[i]);
      geometry.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
      geometry.computeVertexNormals();
      const material = new THREE.MeshPhongMaterial({ color: colour(m.rgb), transparent: true, opacity: m.opacity,
                                                     side: THREE.DoubleSide, depthWrite: false });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.userData.labels = m.labels;
      group.add(mesh);
      group.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 1),
                                       new THREE.LineBasicMaterial({ color: colour(m.rgb) })));
      pickable.push(mesh);
    };
    for (const m of SCENE.meshes) addMesh(m, layer(m.layer));
    for (const l of SCENE.lines) addLine(l, layer(l.layer));
    for (const p of SCENE.points) addPoint(p, layer(p.layer));
    // A motion: each frame's objects in a group per layer, one frame shown.
    const frames = SCENE.frames.map((f) => {
      const groups = {};
      const group = (name) => {
        layer(name);
        if (!groups[name]) { groups[name] = new THREE.Group(); scene.add(groups[name]); }
        return groups[name];
      };
      for (const m of f.meshes) addMesh(m, group(m.layer));
      for (const l of f.lines) addLine(l, group(l.layer));
      for (const p of f.points) addPoint(p, group(p.layer));
      return groups;
    });
    const shown = {};
    let current = 0;
    const refresh = () => {
      for (const name of Object.keys(layers)) layers[name].visible = shown[name] !== false;
      frames.forEach((groups, k) => {
        for (const name of Object.keys(groups)) groups[name].visible = k === current && shown[name] !== false;
      });
    };
    const box = new THREE.Box3().setFromObject(scene);
    const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
    camera.position.set(centre.x + 0.9 * size, centre.y - 1.1 * size, centre.z + 0.7 * size);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.update();
    const panel = document.getElementById("actpoly-layers");
    for (const name of Object.keys(layers)) {
      const label = document.createElement("label");
      label.innerHTML = '<input type="checkbox" checked data-layer="' + name + '"> ' + name + " ";
      label.firstChild.addEventListener("change", (e) => { shown[name] = e.target.checked; refresh(); draw(); });
      panel.appendChild(label);
    }
    const hover = document.getElementById("actpoly-hover");
    const ray = new THREE.Raycaster(), mouse = new THREE.Vector2();
    renderer.domElement.addEventListener("mousemove", (e) => {
      mouse.set((e.clientX / window.innerWidth) * 2 - 1, -(e.clientY / window.innerHeight) * 2 + 1);
      ray.setFromCamera(mouse, camera);
      const hit = ray.intersectObjects(pickable.filter((o) => o.parent.visible && o.parent.parent.visible !== false), false)[0];
      const labels = hit ? hit.object.userData.labels : null;
      hover.textContent = labels ? (labels.length > 1 ? labels[hit.faceIndex] : labels[0]) || "" : "";
    });
    const renderTimes = [];
    const draw = () => {
      const start = performance.now();
      renderer.render(scene, camera);
      renderer.getContext().finish();
      renderTimes.push(performance.now() - start);
      if (renderTimes.length > 240) renderTimes.shift();
      const sorted = renderTimes.slice().sort((a, b) => a - b);
      window.actpolyRenderMs = sorted[Math.floor(sorted.length / 2)];
      status.dataset.renderMs = window.actpolyRenderMs.toFixed(3);
    };
    controls.addEventListener("change", draw);
    window.addEventListener("resize", () => {
      camera.aspect = window.innerWidth / window.innerHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(window.innerWidth, window.innerHeight);
      draw();
    });
    if (frames.length) {
      const box = document.getElementById("actpoly-motion"), slider = document.getElementById("actpoly-time");
      const caption = document.getElementById("actpoly-caption"), play = document.getElementById("actpoly-play");
      const plot = document.getElementById("actpoly-margin"), pen = plot.getContext("2d");
      box.style.display = "block";
      slider.max = String(frames.length - 1);
      const t0 = SCENE.frames[0].t, t1 = SCENE.frames[frames.length - 1].t;
      const finite = SCENE.frames.map((f) => f.margin).filter((m) => m !== null);
      const lo = Math.min(0, ...finite), hi = Math.max(0, ...finite) + 1e-9;
      const X = (t) => 30 + (t - t0) / Math.max(t1 - t0, 1e-9) * (plot.width - 40);
      const Y = (m) => plot.height - 15 - (m - lo) / (hi - lo) * (plot.height - 25);
      const drawMargin = () => {
        pen.clearRect(0, 0, plot.width, plot.height);
        const half = (X(t1) - X(t0)) / Math.max(1, frames.length - 1) / 2;
        pen.fillStyle = "rgba(220,40,30,0.25)";
        SCENE.frames.forEach((f) => { if (!f.feasible) pen.fillRect(X(f.t) - half, 5, 2 * half, plot.height - 20); });
        pen.strokeStyle = "#888";
        pen.beginPath(); pen.moveTo(30, Y(0)); pen.lineTo(plot.width - 10, Y(0)); pen.stroke();
        pen.strokeStyle = "#1a4dcc";
        pen.lineWidth = 2;
        pen.beginPath();
        let drawing = false;
        for (const f of SCENE.frames) {
          if (f.margin === null) { drawing = false; continue; }
          if (drawing) pen.lineTo(X(f.t), Y(f.margin)); else pen.moveTo(X(f.t), Y(f.margin));
          drawing = true;
        }
        pen.stroke();
        pen.lineWidth = 1;
        pen.strokeStyle = "#000";
        const now = SCENE.frames[current].t;
        pen.beginPath(); pen.moveTo(X(now), 5); pen.lineTo(X(now), plot.height - 15); pen.stroke();
        pen.fillStyle = "#333";
        pen.font = "11px sans-serif";
        pen.fillText(hi.toFixed(1) + " N", 0, 12);
        pen.fillText(lo.toFixed(1) + " N", 0, plot.height - 15);
        pen.fillText("margin against t (s)", plot.width - 140, plot.height - 2);
      };
      const show = (k) => {
        current = Math.max(0, Math.min(frames.length - 1, k));
        slider.value = String(current);
        caption.textContent = SCENE.frames[current].caption;
        status.dataset.frame = String(current);
        refresh();
        drawMargin();
        draw();
      };
      slider.addEventListener("input", () => { playing = false; play.textContent = "play"; show(Number(slider.value)); });
      let playing = false, clock = 0;
      const step = (now) => {
        if (!playing) return;
        const t = t0 + ((now - clock) / 1000) % Math.max(t1 - t0, 1e-9);
        let k = 0;
        while (k + 1 < frames.length && SCENE.frames[k + 1].t <= t) ++k;
        show(k);
        requestAnimationFrame(step);
      };
      const start = () => {
        playing = true;
        play.textContent = "pause";
        clock = performance.now() - (SCENE.frames[current].t - t0) * 1000;
        requestAnimationFrame(step);
      };
      play.addEventListener("click", () => { if (playing) { playing = false; play.textContent = "play"; } else start(); });
      const hash = window.location.hash;
      const asked = /^#frame=(\d+)$/.exec(hash);
      show(asked ? Number(asked[1]) : 0);
      if (hash === "#play") start();
      if (hash === "#bench") for (let i = 0; i < 3 * frames.length; ++i) show(i % frames.length);
    } else {
      refresh();
      draw();
    }
    window.actpolyLayers = layers;
    window.actpolyReady = true;
    status.textContent = "ready";
  } catch (e) {
    fail(e && e.message ? e.message : e);
  }
})();
)js";

}  // namespace actpoly::internal
