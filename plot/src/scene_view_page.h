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
</style></head><body>
<div id="actpoly-panel"><h1 id="actpoly-title"></h1><div id="actpoly-legend"></div><div id="actpoly-layers"></div></div>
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
    for (const m of SCENE.meshes) {
      const geometry = new THREE.BufferGeometry();
      const positions = [];
      for (const t of m.triangles) for (const i of t) positions.push(...m.vertices[i]);
      geometry.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
      geometry.computeVertexNormals();
      const material = new THREE.MeshPhongMaterial({ color: colour(m.rgb), transparent: true, opacity: m.opacity,
                                                     side: THREE.DoubleSide, depthWrite: false });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.userData.labels = m.labels;
      layer(m.layer).add(mesh);
      layer(m.layer).add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 1),
                                                new THREE.LineBasicMaterial({ color: colour(m.rgb) })));
      pickable.push(mesh);
    }
    for (const l of SCENE.lines) {
      const points = l.points.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
      if (l.closed && points.length) points.push(points[0]);
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                                  new THREE.LineBasicMaterial({ color: colour(l.rgb) }));
      layer(l.layer).add(line);
    }
    for (const p of SCENE.points) {
      const ball = new THREE.Mesh(new THREE.SphereGeometry(p.radius, 16, 12),
                                  new THREE.MeshPhongMaterial({ color: colour(p.rgb) }));
      ball.position.set(p.position[0], p.position[1], p.position[2]);
      ball.userData.labels = [p.label];
      layer(p.layer).add(ball);
      pickable.push(ball);
    }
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
      label.firstChild.addEventListener("change", (e) => { layers[name].visible = e.target.checked; draw(); });
      panel.appendChild(label);
    }
    const hover = document.getElementById("actpoly-hover");
    const ray = new THREE.Raycaster(), mouse = new THREE.Vector2();
    renderer.domElement.addEventListener("mousemove", (e) => {
      mouse.set((e.clientX / window.innerWidth) * 2 - 1, -(e.clientY / window.innerHeight) * 2 + 1);
      ray.setFromCamera(mouse, camera);
      const hit = ray.intersectObjects(pickable.filter((o) => o.parent.visible), false)[0];
      const labels = hit ? hit.object.userData.labels : null;
      hover.textContent = labels ? (labels.length > 1 ? labels[hit.faceIndex] : labels[0]) || "" : "";
    });
    const draw = () => renderer.render(scene, camera);
    controls.addEventListener("change", draw);
    window.addEventListener("resize", () => {
      camera.aspect = window.innerWidth / window.innerHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(window.innerWidth, window.innerHeight);
      draw();
    });
    draw();
    window.actpolyLayers = layers;
    window.actpolyReady = true;
    status.textContent = "ready";
  } catch (e) {
    fail(e && e.message ? e.message : e);
  }
})();
)js";

}  // namespace actpoly::internal
