// SPDX-License-Identifier: BSD-3-Clause
// ompl_manip HTML replay viewer: reads the JSON embedded in the page (see docs/viewer.md) and plays the path
// with three.js. Everything is bundled into the page by esbuild; nothing is fetched.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildGeometry, bodyColor } from './geometry.js';

const data = JSON.parse(document.getElementById('replay-data').textContent);
if (data.format !== 'ompl_manip.replay' || data.version !== 1) {
  throw new Error(`ompl_manip replay: unsupported data format ${data.format} version ${data.version}`);
}

const $ = (id) => document.getElementById(id);
const canvas = $('canvas');
const view = $('view');
$('title').textContent = data.title;
document.title = data.title || 'ompl_manip replay';

// ---- renderer, scene, camera
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(0xf4f5f7, 1);
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d99, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(2, -3, 5);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(45, 1, 0.005, 500);
camera.up.set(0, 0, 1); // robotics convention: z up
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;

// ---- bodies (robot links, object: moving; scene bodies: fixed)
const meshCache = new Map();
const meshGeometry = (index) => {
  if (!meshCache.has(index)) {
    const m = data.meshes[index];
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
    g.setIndex(m.triangles);
    g.computeVertexNormals();
    meshCache.set(index, g);
  }
  return meshCache.get(index);
};
const materials = {};
const material = (kind, flat) => {
  const key = `${kind}/${flat}`;
  if (!materials[key]) {
    materials[key] = new THREE.MeshStandardMaterial({
      color: bodyColor(kind), roughness: 0.65, metalness: kind === 'scene' ? 0.0 : 0.15, flatShading: flat,
      transparent: kind === 'scene', opacity: kind === 'scene' ? 0.85 : 1.0,
    });
  }
  return materials[key];
};
const setPose = (obj, p, offset = 0) => {
  obj.position.set(p[offset], p[offset + 1], p[offset + 2]);
  obj.quaternion.set(p[offset + 3], p[offset + 4], p[offset + 5], p[offset + 6]);
};
const bodyGroups = data.bodies.map((body) => {
  const group = new THREE.Group();
  group.name = body.name;
  for (const g of body.geometries) {
    const isMesh = g.shape === 'mesh';
    const geometry = isMesh ? meshGeometry(g.mesh) : buildGeometry(THREE, g);
    const flat = isMesh && data.meshes[g.mesh].convexHull;
    const mesh = new THREE.Mesh(geometry, material(body.kind, flat));
    setPose(mesh, g.origin);
    mesh.userData.label = g.label;
    group.add(mesh);
  }
  if (body.pose) setPose(group, body.pose);
  scene.add(group);
  return group;
});
const moving = bodyGroups.slice(0, data.movingBodies);

// ---- frames
const frameCount = data.frameCount;
let current = -1;
const applyFrame = (i) => {
  const poses = data.framePoses[i];
  for (let b = 0; b < moving.length; ++b) setPose(moving[b], poses, 7 * b);
};

// ---- camera framing: what moves (robot and object over the whole path, sampled) and the graph; the static
// scene only when nothing else gives a box (a large table would otherwise make the robot tiny).
const box = new THREE.Box3();
const samples = Math.min(frameCount, 24);
for (let k = 0; k < samples; ++k) {
  applyFrame(Math.round((k * (frameCount - 1)) / Math.max(1, samples - 1)));
  for (const g of moving) {
    g.updateMatrixWorld(true);
    box.expandByObject(g);
  }
}
if (data.graph) for (const n of data.graph.nodes) box.expandByPoint(new THREE.Vector3(...n.position));
if (box.isEmpty()) {
  scene.updateMatrixWorld(true);
  for (const g of bodyGroups) box.expandByObject(g);
}
if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
const center = box.getCenter(new THREE.Vector3());
const radius = Math.max(0.1, box.getSize(new THREE.Vector3()).length() / 2);
camera.position.copy(center).add(new THREE.Vector3(1.3, -1.9, 1.1).normalize().multiplyScalar(radius * 2.4));
camera.near = radius / 200;
camera.far = radius * 100;
camera.updateProjectionMatrix();
controls.target.copy(center);
controls.update();

// Ground grid on z = 0 (three's grid lies in x-z; rotate it into x-y).
const sceneBox = box.clone();
scene.updateMatrixWorld(true);
for (const g of bodyGroups) sceneBox.expandByObject(g);
const sceneSize = sceneBox.getSize(new THREE.Vector3());
const gridSize = Math.min(40, Math.max(1, Math.ceil(radius * 3), Math.ceil(2 * Math.max(sceneSize.x, sceneSize.y))));
const grid = new THREE.GridHelper(gridSize, gridSize * 10, 0xb0b4bc, 0xdadde2);
grid.rotation.x = Math.PI / 2;
scene.add(grid);
scene.add(new THREE.AxesHelper(Math.min(0.3, radius / 3)));

// ---- manipulation graph (optional)
let graphGroup = null;
if (data.graph && data.graph.nodes.length > 0) {
  graphGroup = new THREE.Group();
  const nodeGeometry = new THREE.SphereGeometry(radius * 0.012, 12, 8);
  const nodes = new THREE.InstancedMesh(nodeGeometry, new THREE.MeshBasicMaterial(), data.graph.nodes.length);
  const m = new THREE.Matrix4();
  data.graph.nodes.forEach((n, i) => {
    m.makeTranslation(n.position[0], n.position[1], n.position[2]);
    if (n.start || n.goal) m.scale(new THREE.Vector3(2, 2, 2));
    nodes.setMatrixAt(i, m);
    nodes.setColorAt(i, new THREE.Color(data.graph.components[n.component].color));
  });
  graphGroup.add(nodes);
  if (data.graph.edges.length > 0) {
    const positions = [];
    const colors = [];
    for (const [a, b, kind] of data.graph.edges) {
      const c = new THREE.Color(data.graph.edgeKinds[kind] || '#7f7f7f');
      for (const k of [a, b]) {
        positions.push(...data.graph.nodes[k].position);
        colors.push(c.r, c.g, c.b);
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    graphGroup.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true })));
  }
  scene.add(graphGroup);
  $('showGraph').addEventListener('change', (e) => {
    graphGroup.visible = e.target.checked;
    render();
  });
} else {
  $('graphToggle').style.display = 'none';
}

// ---- side panel: summary, segments, legend
const fps = data.samplesPerSecond;
const fmt = (x, d = 2) => Number(x).toFixed(d);
const s = data.summary;
$('summary').textContent = `${s.segments} segments, ${s.transfers} transfers, ${s.regrasps} regrasps; `
  + (s.approachMotions ? `${s.approachMotions} approach motions; ` : '')
  + `${fmt(s.duration, 1)} s at 1x, ${frameCount} frames, joint-space length ${fmt(s.length)}`;
// approach, retreat, lift and set-down segments: a badge in the list, a line in the scene
const roleColors = { approach: '#2ca02c', retreat: '#17becf', lift: '#ff7f0e', set_down: '#8c564b' };
const roleText = (role) => (role === 'set_down' ? 'set-down' : role);
const roleOf = (seg) => seg.role || 'free';
const roleLines = new THREE.Group();
for (const seg of data.segments) {
  if (roleOf(seg) === 'free' || !seg.trace || seg.trace.length < 2) continue;
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(seg.trace.flat(), 3));
  roleLines.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: roleColors[roleOf(seg)] })));
}
scene.add(roleLines);
const segmentItems = data.segments.map((seg, i) => {
  const li = document.createElement('li');
  li.className = seg.kind;
  li.dataset.index = String(i);
  li.dataset.kind = seg.kind;
  li.dataset.role = roleOf(seg);
  const head = document.createElement('div');
  head.textContent = `${i + 1}. ${seg.kind}`;
  if (roleOf(seg) !== 'free') {
    const role = document.createElement('span');
    role.className = 'role';
    role.style.background = roleColors[roleOf(seg)];
    role.textContent = roleText(roleOf(seg));
    head.appendChild(role);
  }
  if (seg.regrasp) {
    const badge = document.createElement('span');
    badge.className = 'badge';
    badge.textContent = 'regrasp';
    head.appendChild(badge);
  }
  const meta = document.createElement('div');
  meta.className = 'meta';
  meta.textContent = `${seg.label} · ${fmt(seg.duration)} s · ${seg.frames} frames · length ${fmt(seg.length)}`;
  li.append(head, meta);
  li.addEventListener('click', () => setFrame(seg.startFrame));
  $('segments').appendChild(li);
  return li;
});
const legendRow = (color, text) => {
  const row = document.createElement('div');
  const sw = document.createElement('span');
  sw.className = 'sw';
  sw.style.background = color;
  row.append(sw, document.createTextNode(text));
  $('legend').appendChild(row);
};
for (const kind of ['robot', 'gripper', 'object', 'scene']) {
  legendRow(`#${bodyColor(kind).toString(16).padStart(6, '0')}`, kind);
}
legendRow('#1f77b4', 'transit segment (object at rest)');
legendRow('#d62728', 'transfer segment (object grasped)');
for (const role of Object.keys(roleColors)) {
  if (data.segments.some((seg) => roleOf(seg) === role)) {
    legendRow(roleColors[role], `${roleText(role)} (${role === 'lift' || role === 'set_down' ? 'object' : 'gripper'} line)`);
  }
}
if (graphGroup) {
  data.graph.components.slice(0, 12).forEach((c) => legendRow(c.color, `graph component ${c.tag}`));
  if (data.graph.components.length > 12) legendRow('#ffffff', `(${data.graph.components.length - 12} more components)`);
  for (const [kind, color] of Object.entries(data.graph.edgeKinds)) legendRow(color, `${kind} edge`);
}
const robotHasMeshes = data.bodies.some((b) => (b.kind === 'robot' || b.kind === 'gripper')
  && b.geometries.some((g) => g.shape === 'mesh'));
$('notes').textContent = !robotHasMeshes ? 'Bodies are drawn as the collision model checks them.'
  : data.robotMeshesAsConvexHulls
    ? 'Robot meshes are drawn as their convex hulls: that is what the collision checker uses.'
    : 'Robot meshes are drawn as triangle meshes, as the collision checker uses them.';

// ---- playback
const slider = $('timeline');
slider.max = String(Math.max(0, frameCount - 1));
let playing = false;
let position = 0; // fractional frame while playing
const segmentOf = (i) => data.frameSegment[i];

function render() {
  renderer.render(scene, camera);
}

function setFrame(i, fromPlayback = false) {
  const f = Math.max(0, Math.min(frameCount - 1, Math.round(i)));
  if (!fromPlayback) position = f;
  if (f !== current) {
    current = f;
    applyFrame(f);
    slider.value = String(f);
    const seg = segmentOf(f);
    segmentItems.forEach((li, k) => li.classList.toggle('current', k === seg));
    const sd = data.segments[seg];
    const role = roleOf(sd) === 'free' ? '' : ` · ${roleText(roleOf(sd))}`;
    $('status').textContent = `segment ${seg + 1}/${data.segments.length}: ${sd.kind}${role}${sd.regrasp ? ' (regrasp)' : ''}`;
    $('time').textContent = `${fmt(f / fps)} / ${fmt((frameCount - 1) / fps)} s · frame ${f}`;
  }
  render();
}

function setPlaying(p) {
  playing = p;
  if (playing && current >= frameCount - 1) position = 0;
  $('play').textContent = playing ? 'Pause' : 'Play';
}

$('play').addEventListener('click', () => setPlaying(!playing));
slider.addEventListener('input', () => setFrame(Number(slider.value)));
window.addEventListener('keydown', (e) => {
  if (e.target && e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
  if (e.code === 'Space') { setPlaying(!playing); e.preventDefault(); }
  if (e.code === 'ArrowRight') setFrame(current + 1);
  if (e.code === 'ArrowLeft') setFrame(current - 1);
});
controls.addEventListener('change', render);

const resize = () => {
  const w = Math.max(1, view.clientWidth);
  const h = Math.max(1, view.clientHeight);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  render();
};
new ResizeObserver(resize).observe(view);
resize();

let last = performance.now();
function tick(now) {
  const dt = Math.min(0.25, (now - last) / 1000);
  last = now;
  if (playing) {
    position += dt * fps * Number($('speed').value);
    if (position >= frameCount - 1) {
      if ($('loop').checked) position = 0;
      else { position = frameCount - 1; setPlaying(false); }
    }
    setFrame(Math.floor(position), true);
  }
  requestAnimationFrame(tick);
}
setFrame(0);
requestAnimationFrame(tick);

// ---- hook for tests and scripting (read-only view of the state + a pixel read of the WebGL canvas)
window.omplManipReplay = {
  data,
  frameCount,
  getFrame: () => current,
  currentSegment: () => segmentOf(current),
  setFrame: (i) => setFrame(i),
  isPlaying: () => playing,
  /** Lines drawn for the approach, retreat, lift and set-down segments. */
  roleLines: () => roleLines.children.length,
  setPlaying,
  /** Renders, then reads the drawing buffer: {width, height, distinctColors, checksum}. */
  pixelStats: () => {
    render();
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const colors = new Set();
    let checksum = 0;
    for (let k = 0; k < px.length; k += 4) {
      const c = (px[k] << 16) | (px[k + 1] << 8) | px[k + 2];
      if (colors.size < 4096) colors.add(c);
      checksum = (Math.imul(checksum, 31) + c + k) | 0;
    }
    return { width: w, height: h, distinctColors: colors.size, checksum };
  },
};
