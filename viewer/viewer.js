// The manipopt viewer: the plan's robot, obstacles, tip paths, manipulability ellipsoid and
// nearest link in 3-D, and m(t), σ_min(t), clearance and joint speeds below, on one time cursor.
// Everything it shows comes from the data block the writer inlined (scene.json, report.json and
// trajectory.csv); it loads nothing.
import * as THREE from "three";

const revision = Number(THREE.REVISION);  // 170 from npm; 111 from Debian's libjs-three

const data = JSON.parse(document.getElementById("manipopt-data").textContent);
const scene = data.scene;
const report = data.report;
const frames = scene.frames;
const series = parseCsv(data.trajectory_csv);
const duration = series.t.length ? series.t[series.t.length - 1] : 0;

function parseCsv(text) {
  const lines = text.trim().split("\n");
  const header = lines[0].split(",");
  const columns = {};
  header.forEach((name) => { columns[name] = []; });
  for (let i = 1; i < lines.length; ++i) {
    const cells = lines[i].split(",");
    header.forEach((name, k) => columns[name].push(Number(cells[k])));
  }
  return columns;
}

// ------------------------------------------------------------------------------ 3-D scene
const view = document.getElementById("view");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const world = new THREE.Scene();
world.background = new THREE.Color(0xf4f5f7);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
camera.up.set(0, 0, 1);  // the robot's base frame is z-up
// Light intensities are physical from r155 on; the legacy ones were π times smaller, and the
// legacy renderer wrote linear colour unless told to gamma-encode it.
const lightScale = revision < 155 ? 1 / Math.PI : 1;
if (revision < 112) Object.assign(renderer, { gammaOutput: true, gammaFactor: 2.2 });
world.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.2 * lightScale));
const sun = new THREE.DirectionalLight(0xffffff, 1.6 * lightScale);
sun.position.set(2, -3, 5);
world.add(sun);

const pose = (p) => ({ position: new THREE.Vector3(p[0], p[1], p[2]),
                       quaternion: new THREE.Quaternion(p[3], p[4], p[5], p[6]) });
function place(object, p) {
  const { position, quaternion } = pose(p);
  object.position.copy(position);
  object.quaternion.copy(quaternion);
}
// The page runs on three.js as viewer/package.json pins it (r170) or on Debian's libjs-three
// (r111), whose buffer geometries carry "Buffer" in their names and whose transform is
// applyMatrix; capsules are lathed here, as r111 has no CapsuleGeometry.
const geometryClass = (name) => THREE[name + "BufferGeometry"] || THREE[name + "Geometry"];
const [Box, Sphere, Cylinder, Lathe] = ["Box", "Sphere", "Cylinder", "Lathe"].map(geometryClass);
const transformed = (g, m) => (g.applyMatrix4 ? g.applyMatrix4(m) : g.applyMatrix(m), g);
function capsule(radius, length) {  // along y: a half circle, a side, a half circle, turned
  const profile = [];
  for (let i = 0; i <= 8; ++i) {
    const a = -Math.PI / 2 + (i / 8) * (Math.PI / 2);
    profile.push(new THREE.Vector2(radius * Math.cos(a), -length / 2 + radius * Math.sin(a)));
  }
  for (let i = 0; i <= 8; ++i) {
    const a = (i / 8) * (Math.PI / 2);
    profile.push(new THREE.Vector2(radius * Math.cos(a), length / 2 + radius * Math.sin(a)));
  }
  return new Lathe(profile, 24);
}
// Our cylinders and capsules lie along z; three.js builds them along y.
const alongZ = new THREE.Matrix4().makeRotationX(Math.PI / 2);
function geometryOf(item) {
  switch (item.shape) {
    case "sphere": return new Sphere(item.radius, 24, 16);
    case "box": return new Box(item.size[0], item.size[1], item.size[2]);
    case "cylinder":
      return transformed(new Cylinder(item.radius, item.radius, item.length, 32), alongZ);
    case "capsule": return transformed(capsule(item.radius, item.length), alongZ);
    case "mesh":
    case "convex": {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(item.vertices, 3));
      g.setIndex(item.triangles);
      const flat = g.toNonIndexed();
      flat.computeVertexNormals();
      return flat;
    }
  }
  throw new Error("unknown shape " + item.shape);
}

// The robot: one group per link, posed from the frame's link poses. A link with <visual>
// elements is drawn from them (its collision bodies behind the "collision bodies" box), any
// other from its collision bodies.
const robotColor = 0xb8bec6, nearColor = 0xe4572e;
const linkGroups = scene.robot.links.map(() => { const g = new THREE.Group(); world.add(g); return g; });
const linkMeshes = scene.robot.links.map(() => []);  // what the nearest-link highlight recolours
const visualLinks = new Set(scene.visuals.map((v) => v.link));
function addToLink(link, geometry, origin, color, opacity) {
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.1,
                                                    transparent: opacity < 1, opacity });
  const mesh = new THREE.Mesh(geometry, material);
  place(mesh, origin);
  mesh.userData.color = color;
  linkGroups[link].add(mesh);
  linkMeshes[link].push(mesh);
  return mesh;
}
for (const visual of scene.visuals) {
  const color = visual.rgba
    ? new THREE.Color().setRGB(visual.rgba[0], visual.rgba[1], visual.rgba[2], THREE.SRGBColorSpace).getHex()
    : robotColor;
  addToLink(visual.link, geometryOf(visual), visual.origin, color, visual.rgba ? Math.max(0.2, visual.rgba[3]) : 1);
}
const hiddenBodies = [];
for (const body of scene.bodies) {
  const drawnAsVisual = visualLinks.has(body.link);
  const mesh = addToLink(body.link, geometryOf(body), body.origin, robotColor, drawnAsVisual ? 0.45 : 1);
  if (drawnAsVisual) { mesh.visible = false; hiddenBodies.push(mesh); }
}
const bodiesBox = document.getElementById("show-bodies");
bodiesBox.parentElement.hidden = hiddenBodies.length === 0;
bodiesBox.addEventListener("change", () => {
  hiddenBodies.forEach((m) => { m.visible = bodiesBox.checked; });
  requestRender();
});
// A chain without collision bodies is drawn as a stick figure through its link origins.
let sticks = null;
if (scene.bodies.length === 0 && scene.visuals.length === 0) {
  sticks = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x444444 }));
  sticks.geometry.setAttribute("position",
    new THREE.Float32BufferAttribute(new Float32Array(3 * scene.robot.links.length), 3));
  world.add(sticks);
}

// Obstacles. Many boxes (a point cloud's voxels) share one instanced mesh; r111's instancing
// does not place its instances, so there every box is a mesh of its own.
const obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x6f8fb5, roughness: 0.8,
                                                          transparent: true, opacity: 0.75 });
const boxes = scene.obstacles.filter((o) => o.shape === "box");
const instancing = boxes.length > 100 && revision >= 130;
if (instancing) {
  const instanced = new THREE.InstancedMesh(new Box(1, 1, 1), obstacleMaterial, boxes.length);
  const m = new THREE.Matrix4();
  boxes.forEach((o, i) => {
    const { position, quaternion } = pose(o.pose);
    m.compose(position, quaternion, new THREE.Vector3(o.size[0], o.size[1], o.size[2]));
    instanced.setMatrixAt(i, m);
  });
  world.add(instanced);
}
for (const o of scene.obstacles) {
  if (o.shape === "box" && instancing) continue;
  const mesh = new THREE.Mesh(geometryOf(o), obstacleMaterial);
  place(mesh, o.pose);
  world.add(mesh);
}

function pathLine(points, color, dashed) {
  const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
  const material = dashed ? new THREE.LineDashedMaterial({ color, dashSize: 0.03, gapSize: 0.02 })
                          : new THREE.LineBasicMaterial({ color });
  const line = new THREE.Line(g, material);
  if (dashed) line.computeLineDistances();
  world.add(line);
  return line;
}
pathLine(frames.map((f) => f.tip), 0x1f77b4, false);
const initialPath = pathLine(scene.initial.tip_path, 0xd62728, true);

// The ellipsoid: a unit sphere scaled by σ_i along the frame's axes, so that the largest
// semi-axis over the plan is an eighth of the scene's size.
const bounds = new THREE.Box3();
for (const f of frames) for (const l of f.links) bounds.expandByPoint(new THREE.Vector3(l[0], l[1], l[2]));
for (const p of scene.initial.tip_path) bounds.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
for (const o of scene.obstacles.slice(0, 2000)) bounds.expandByPoint(new THREE.Vector3(o.pose[0], o.pose[1], o.pose[2]));
const size = Math.max(0.3, bounds.getSize(new THREE.Vector3()).length());
const sigmaPeak = frames.reduce((peak, f) => Math.max(peak, f.ellipsoid[0]), 1e-9);
const ellipsoidScale = 0.12 * size / sigmaPeak;
const ellipsoid = new THREE.Mesh(new Sphere(1, 32, 16),
  new THREE.MeshStandardMaterial({ color: 0x2ca02c, transparent: true, opacity: 0.35, depthWrite: false }));
world.add(ellipsoid);
const nearestLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
  new THREE.LineBasicMaterial({ color: nearColor }));
world.add(nearestLine);
const grid = new THREE.GridHelper(Math.ceil(size * 2), Math.ceil(size * 2) * 4, 0xbbbbbb, 0xdddddd);
grid.rotation.x = Math.PI / 2;  // the xy plane
world.add(grid);
world.add(new THREE.AxesHelper(0.2));

// A small orbit camera about the scene's centre (drag: orbit, shift-drag: pan, wheel: zoom).
const orbit = { target: bounds.getCenter(new THREE.Vector3()),
                radius: 0.4 * size / Math.tan((camera.fov / 2) * Math.PI / 180),
                azimuth: -Math.PI / 3, elevation: 0.45 };
function placeCamera() {
  const c = Math.cos(orbit.elevation);
  camera.position.set(orbit.target.x + orbit.radius * c * Math.cos(orbit.azimuth),
                      orbit.target.y + orbit.radius * c * Math.sin(orbit.azimuth),
                      orbit.target.z + orbit.radius * Math.sin(orbit.elevation));
  camera.lookAt(orbit.target);
}
let drag = null;
renderer.domElement.addEventListener("pointerdown", (e) => {
  drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey };
  renderer.domElement.setPointerCapture(e.pointerId);
});
renderer.domElement.addEventListener("pointermove", (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX; drag.y = e.clientY;
  if (drag.pan) {
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 1);
    const k = orbit.radius / view.clientHeight;
    orbit.target.addScaledVector(right, -dx * k).addScaledVector(up, dy * k);
  } else {
    orbit.azimuth -= dx * 0.008;
    orbit.elevation = Math.min(1.5, Math.max(-1.5, orbit.elevation + dy * 0.008));
  }
  requestRender();
});
renderer.domElement.addEventListener("pointerup", () => { drag = null; });
renderer.domElement.addEventListener("wheel", (e) => {
  e.preventDefault();
  orbit.radius *= Math.exp(e.deltaY * 0.001);
  requestRender();
}, { passive: false });

// ------------------------------------------------------------------------------ time
let now = 0, playing = false, lastTick = 0;
const slider = document.getElementById("slider");
slider.max = String(duration);
function frameAt(t) {  // the last frame at or before t (frames are in time order), if any
  if (frames.length === 0) return undefined;
  let lo = 0, hi = frames.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames[mid].t <= t + 1e-9) lo = mid; else hi = mid - 1;
  }
  return frames[lo];
}
function rowAt(t) {
  let lo = 0, hi = series.t.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (series.t[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
  }
  return lo;
}

const readout = document.getElementById("readout");
const fmt = (v, digits = 4) => (Number.isFinite(v) ? v.toPrecision(digits) : "–");
function showFrame() {
  const f = frameAt(now);
  if (!f) return;  // a plan without samples: nothing to pose
  f.links.forEach((p, l) => place(linkGroups[l], p));
  if (sticks) {
    const a = sticks.geometry.attributes.position;
    f.links.forEach((p, l) => a.setXYZ(l, p[0], p[1], p[2]));
    a.needsUpdate = true;
  }
  const e = f.ellipsoid;
  ellipsoid.position.set(f.tip[0], f.tip[1], f.tip[2]);
  ellipsoid.quaternion.set(e[3], e[4], e[5], e[6]);
  ellipsoid.scale.set(Math.max(e[0] * ellipsoidScale, 1e-4), Math.max(e[1] * ellipsoidScale, 1e-4),
                      Math.max(e[2] * ellipsoidScale, 1e-4));
  linkMeshes.forEach((meshes, l) => meshes.forEach((m) =>
    m.material.color.setHex(f.nearest && f.nearest.link === l ? nearColor : m.userData.color)));
  nearestLine.visible = Boolean(f.nearest);
  if (f.nearest) {
    const a = f.nearest.on_body, b = f.nearest.on_obstacle;
    nearestLine.geometry.setFromPoints([new THREE.Vector3(a[0], a[1], a[2]), new THREE.Vector3(b[0], b[1], b[2])]);
  }
  const r = rowAt(now);
  const rows = [["t", fmt(series.t[r], 4) + " s"], ["m", fmt(series.manipulability[r])],
                ["m / m_max", fmt(series.manipulability[r] / report.m_max, 3)],
                ["σ_min", fmt(series.sigma_min[r])]];
  if (f.nearest) {
    rows.push(["nearest", f.nearest.body + " → " + f.nearest.obstacle],
              ["clearance", fmt(1000 * f.nearest.clearance, 4) + " mm"]);
  }
  readout.replaceChildren(...rows.flatMap(([k, v]) => {
    const dt = document.createElement("dt"); dt.textContent = k;
    const dd = document.createElement("dd"); dd.textContent = v;
    return [dt, dd];
  }));
  slider.value = String(now);
  document.getElementById("time").textContent = now.toFixed(2) + " / " + duration.toFixed(2) + " s";
  document.documentElement.dataset.time = String(f.t);
  charts.forEach((c) => c.draw());
}
function setTime(t) {
  now = Math.min(duration, Math.max(0, Number.isFinite(t) ? t : 0));
  showFrame();
  requestRender();
}
slider.addEventListener("input", () => { playing = false; updatePlay(); setTime(Number(slider.value)); });
const playButton = document.getElementById("play");
function updatePlay() { playButton.textContent = playing ? "Pause" : "Play"; }
playButton.addEventListener("click", () => {
  if (!playing && now >= duration) now = 0;
  playing = !playing;
  lastTick = performance.now();
  updatePlay();
  requestRender();
});
document.getElementById("show-initial").addEventListener("change", (e) => {
  initialPath.visible = e.target.checked; requestRender();
});
document.getElementById("show-ellipsoid").addEventListener("change", (e) => {
  ellipsoid.visible = e.target.checked; requestRender();
});
function timeFromHash() {
  const match = /(?:^#|&)t=([0-9.eE+-]+)/.exec(location.hash);
  return match ? Number(match[1]) : 0;
}
window.addEventListener("hashchange", () => setTime(timeFromHash()));

let renderPending = false;
function requestRender() {
  if (renderPending) return;
  renderPending = true;
  requestAnimationFrame(tick);
}
function tick(stamp) {
  renderPending = false;
  if (playing) {
    const speed = Number(document.getElementById("speed").value);
    now += speed * (stamp - lastTick) / 1000;
    lastTick = stamp;
    if (now >= duration) { now = duration; playing = false; updatePlay(); }
    showFrame();
  }
  render();
  if (playing) requestRender();
}
function render() {
  const w = view.clientWidth, h = view.clientHeight;
  if (renderer.domElement.width !== Math.floor(w * renderer.getPixelRatio()) ||
      renderer.domElement.height !== Math.floor(h * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
  placeCamera();
  renderer.render(world, camera);
  publishRects();
}
// Where the view and the robot are on the page (CSS pixels), on <html> for tests and tools:
// data-view-rect "x,y,width,height", data-robot-rect "x0,y0,x1,y1" (the robot's bounding box
// projected at the current time).
function publishRects() {
  const rect = view.getBoundingClientRect();
  const root = document.documentElement.dataset;
  root.viewRect = [rect.left, rect.top, rect.width, rect.height].map(Math.round).join(",");
  const box = new THREE.Box3();
  linkGroups.forEach((g) => box.expandByObject(g));
  if (sticks) box.expandByObject(sticks);
  if (box.isEmpty()) return;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let k = 0; k < 8; ++k) {
    const corner = new THREE.Vector3(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y,
                                     k & 4 ? box.max.z : box.min.z).project(camera);
    const px = rect.left + (corner.x + 1) / 2 * rect.width, py = rect.top + (1 - corner.y) / 2 * rect.height;
    x0 = Math.min(x0, px); y0 = Math.min(y0, py); x1 = Math.max(x1, px); y1 = Math.max(y1, py);
  }
  const clampX = (v) => Math.round(Math.min(rect.right, Math.max(rect.left, v)));
  const clampY = (v) => Math.round(Math.min(rect.bottom, Math.max(rect.top, v)));
  root.robotRect = [clampX(x0), clampY(y0), clampX(x1), clampY(y1)].join(",");
}
window.addEventListener("resize", () => { charts.forEach((c) => c.resize()); requestRender(); });

// ------------------------------------------------------------------------------ charts
// One chart: named series against time, optional reference lines, and the time cursor.
// A long series drawn at every sample would cost a frame's time: each of kBuckets runs of
// samples keeps its lowest and highest point, which is what a pixel column shows anyway.
const kBuckets = 1500;
function thinned(line) {
  const count = Math.min(line.t.length, line.y.length);
  if (count <= 2 * kBuckets) return line;
  const t = [], y = [];
  for (let b = 0; b < kBuckets; ++b) {
    const from = Math.floor((b * count) / kBuckets), to = Math.floor(((b + 1) * count) / kBuckets);
    let low = from, high = from;
    for (let i = from; i < to; ++i) {
      if (line.y[i] < line.y[low]) low = i;
      if (line.y[i] > line.y[high]) high = i;
    }
    for (const i of low < high ? [low, high] : [high, low]) { t.push(line.t[i]); y.push(line.y[i]); }
  }
  return { ...line, t, y };
}

function chart(title, unit, allLines, references = []) {
  const lines = allLines.map(thinned);
  const canvas = document.createElement("canvas");
  document.getElementById("charts").appendChild(canvas);
  const context = canvas.getContext("2d");
  let yMin = 0, yMax = 0;
  for (const l of [...lines, ...references.map((r) => ({ y: [r.value] }))]) {
    for (const v of l.y) if (Number.isFinite(v)) { yMin = Math.min(yMin, v); yMax = Math.max(yMax, v); }
  }
  if (yMax <= yMin) yMax = yMin + 1;
  yMax += 0.05 * (yMax - yMin);
  const self = {
    canvas,
    resize() {
      const ratio = window.devicePixelRatio || 1;
      canvas.width = Math.max(1, Math.floor(canvas.clientWidth * ratio));
      canvas.height = Math.max(1, Math.floor(canvas.clientHeight * ratio));
      context.setTransform(ratio, 0, 0, ratio, 0, 0);
      self.draw();
    },
    draw() {
      const w = canvas.clientWidth, h = canvas.clientHeight;
      const left = 52, right = 10, top = 20, bottom = 22;
      const x = (t) => left + (w - left - right) * (duration > 0 ? t / duration : 0);
      const y = (v) => top + (h - top - bottom) * (yMax - v) / (yMax - yMin);
      context.clearRect(0, 0, w, h);
      context.font = "11px system-ui, sans-serif";
      context.fillStyle = "#222";
      context.fillText(title + (unit ? " [" + unit + "]" : ""), left, 13);
      context.strokeStyle = "#999";
      context.strokeRect(left, top, w - left - right, h - top - bottom);
      context.fillStyle = "#555";
      for (let i = 0; i <= 2; ++i) {
        const v = yMin + (yMax - yMin) * i / 2;
        context.fillText(v.toPrecision(3), 4, y(v) + 4);
      }
      context.fillText("0", left, h - 6);
      context.fillText(duration.toFixed(1) + " s", w - right - 34, h - 6);
      for (const r of references) {
        context.strokeStyle = r.color;
        context.setLineDash([4, 3]);
        context.beginPath(); context.moveTo(left, y(r.value)); context.lineTo(w - right, y(r.value)); context.stroke();
        context.fillStyle = r.color;
        context.fillText(r.label, w - right - 6 - context.measureText(r.label).width, y(r.value) - 3);
      }
      context.setLineDash([]);
      for (const l of lines) {
        context.strokeStyle = l.color;
        context.lineWidth = l.width || 1.5;
        context.setLineDash(l.dash || []);
        context.beginPath();
        l.y.forEach((v, i) => {
          const px = x(l.t[i]), py = y(Number.isFinite(v) ? v : yMin);
          if (i === 0) context.moveTo(px, py); else context.lineTo(px, py);
        });
        context.stroke();
      }
      context.setLineDash([]);
      context.lineWidth = 1;
      context.strokeStyle = "#000";
      context.beginPath(); context.moveTo(x(now), top); context.lineTo(x(now), h - bottom); context.stroke();
    },
  };
  const seek = (e) => {
    const rect = canvas.getBoundingClientRect();
    const left = 52, right = 10;
    playing = false; updatePlay();
    setTime(duration * (e.clientX - rect.left - left) / Math.max(1, rect.width - left - right));
  };
  canvas.addEventListener("pointerdown", (e) => { seek(e); canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener("pointermove", (e) => { if (e.buttons) seek(e); });
  return self;
}

const palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"];
const charts = [
  chart("manipulability m(t)", scene.robot.manipulability_unit, [
    { t: scene.initial.t, y: scene.initial.manipulability, color: "#d62728", dash: [5, 4] },
    { t: series.t, y: series.manipulability, color: "#1f77b4" }],
    [{ value: report.m_max, label: "m_max", color: "#2ca02c" }]),
  chart("smallest singular value σ_min(t)", "", [{ t: series.t, y: series.sigma_min, color: "#1f77b4" }]),
  // Each joint's speed over its own limit, so that one line marks every limit.
  chart("joint speed over its limit |θ̇_j(t)| / v_max,j", "",
    scene.robot.joints.map((name, j) => ({
      t: series.t, color: palette[j % palette.length], width: 1,
      y: series[name + "_vel"].map((v) => Math.abs(v) / (scene.robot.max_velocity[j] || Infinity)) })),
    [{ value: 1, label: "limit", color: "#d62728" }]),
];
if (series.clearance) {
  charts.push(chart("least clearance to an obstacle", "m",
    [{ t: series.t, y: series.clearance, color: "#e4572e" }],
    [{ value: 0, label: "contact", color: "#d62728" }]));
}

// ------------------------------------------------------------------------------ start
document.getElementById("title").textContent = scene.robot.name + " · manipopt";
const notes = document.getElementById("notes");
notes.textContent = scene.notes.join("\n");
notes.hidden = scene.notes.length === 0;
document.getElementById("summary").textContent =
  report.status + ", m avg " + fmt(report.manipulability.optimized.avg) + " (initial " +
  fmt(report.manipulability.initial.avg) + "), " + duration.toFixed(2) + " s";
charts.forEach((c) => c.resize());
setTime(timeFromHash());
render();
document.documentElement.dataset.status = "ready";
