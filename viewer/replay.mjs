// The 3D replay of report.html (docs/report.md, "report.html"): one InstancedMesh of voxel cubes,
// posed from each frame's positions and quaternions; drag to orbit, wheel to zoom; the camera
// follows the robot. Every box is outlined (so that the yellow box reads as a box beside the
// orange soft muscle), the current target in black and in its full colour, the other boxes greyed
// with a grey outline; a key under the canvas names the colours. `evovox report` inlines this module after three.js (base64 in the
// #three-module element) and the trajectories (script.replay-data); the build embeds this file
// (CMakeLists.txt), and viewer/test/replay.test.mjs runs it in Chromium.
const b64 = document.getElementById('three-module').textContent.trim();
const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
const THREE = await import(URL.createObjectURL(new Blob([bytes], {type: 'text/javascript'})));
const trajectories = [...document.querySelectorAll('script.replay-data')].map((s) => JSON.parse(s.textContent));
const canvas = document.getElementById('replay-canvas');
const slider = document.getElementById('replay-time');
const label = document.getElementById('replay-label');
const playButton = document.getElementById('replay-play');
const speedSelect = document.getElementById('replay-speed');
const pick = document.getElementById('replay-pick');
const renderer = new THREE.WebGLRenderer({canvas, antialias: true});
renderer.setPixelRatio(window.devicePixelRatio || 1);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.001, 100);
camera.up.set(0, 0, 1);
const sky = new THREE.HemisphereLight(0xffffff, 0x555555, 1.6);
sky.position.set(0, 0, 1);
scene.add(sky);
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(0.4, -0.8, 1.0);
scene.add(sun);
let traj = null, mesh = null, grid = null, frame = 0, clock = 0, playing = true, outlines = [], shownTarget = null;
const target = new THREE.Vector3();
let azimuth = -Math.PI / 3, elevation = 0.45, distance = 0.35;
const m = new THREE.Matrix4(), p = new THREE.Vector3(), q = new THREE.Quaternion(), one = new THREE.Vector3(1, 1, 1);

const targetOutline = new THREE.Color(0x000000), otherOutline = new THREE.Color(0x8c8c8c);
const grey = new THREE.Color(0.62, 0.62, 0.62);

// The colour voxel i is drawn in: its material's, a box other than the current target greyed. The
// palette's rgba are sRGB, as on the page (taken for linear, soft muscle's orange looked amber,
// near the box's yellow).
function voxelColour(i, target) {
  const v = traj.voxels[i], c = traj.palette[v.material].rgba;
  const colour = new THREE.Color().setRGB(c[0], c[1], c[2], THREE.SRGBColorSpace);
  return v.part >= 0 && v.part !== target ? colour.lerp(grey, 0.6) : colour;
}

// Box and outline colours for the frame's target (only when it changes); the canvas's
// data-target and data-box-colours say what is shown (the browser test reads them).
function showTarget(target) {
  if (target === shownTarget) return;
  shownTarget = target;
  traj.voxels.forEach((v, i) => { if (v.part >= 0) mesh.setColorAt(i, voxelColour(i, target)); });
  mesh.instanceColor.needsUpdate = true;
  outlines.forEach((o, b) => o.material.color.copy(b === target ? targetOutline : otherOutline));
  canvas.dataset.target = String(target);
  canvas.dataset.boxColours = outlines.map((o, b) => {
    const i = traj.voxels.findIndex((v) => v.part === b);
    return i < 0 ? '' : '#' + voxelColour(i, target).getHexString();
  }).join(' ');
}

// The key: a swatch and a name per material of the recording, the boxes' last.
function showKey() {
  let key = document.getElementById('replay-key');
  if (!key) {
    key = document.createElement('div');
    key.id = 'replay-key';
    key.style.cssText = 'display:flex;flex-wrap:wrap;gap:0.3em 1.2em;margin:0.4em 0;font-size:0.9em';
    canvas.insertAdjacentElement('afterend', key);
  }
  const used = new Set(traj.voxels.map((v) => v.material));
  key.replaceChildren(...traj.palette.map((m, k) => [m, k]).filter(([, k]) => used.has(k)).map(([m]) => {
    const item = document.createElement('span');
    const swatch = document.createElement('span');
    const [r, g, b] = m.rgba.map((x) => Math.round(255 * x));
    swatch.style.cssText = `display:inline-block;width:0.9em;height:0.9em;margin-right:0.3em;vertical-align:-0.1em;` +
                           `background:rgb(${r},${g},${b});border:${m.part === 'box' ? '2px solid #000' : '1px solid #555'}`;
    item.append(swatch, m.part === 'box' ? 'box (outlined; the current target black, others greyed)' : m.name);
    return item;
  }));
}

function load(k) {
  traj = trajectories[k];
  if (mesh) { scene.remove(mesh); mesh.geometry.dispose(); mesh.material.dispose(); }
  if (grid) scene.remove(grid);
  outlines.forEach((o) => { scene.remove(o); o.geometry.dispose(); o.material.dispose(); });
  shownTarget = null;
  const s = traj.voxel_size;
  mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(s * 0.96, s * 0.96, s * 0.96),
                                 new THREE.MeshLambertMaterial(), traj.voxels.length);
  traj.voxels.forEach((v, i) => mesh.setColorAt(i, voxelColour(i, traj.frames[0].target)));
  scene.add(mesh);
  const boxes = 1 + traj.voxels.reduce((n, v) => Math.max(n, v.part), -1);
  outlines = Array.from({length: boxes}, () => new THREE.Box3Helper(new THREE.Box3(), otherOutline.clone()));
  outlines.forEach((o) => scene.add(o));
  showKey();
  scene.background = new THREE.Color(traj.env === 'water' ? 0xcde4f3 : 0xf2f2f2);
  grid = new THREE.GridHelper(100 * s, 100, 0x888888, 0xc8c8c8);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(traj.frames[0].p[0], 0, 0);
  scene.add(grid);
  slider.max = traj.frames.length - 1;
  frame = 0; clock = 0;
  show(0, true);
}

function show(f, jump) {
  frame = f;
  const fr = traj.frames[f];
  let cx = 0, cy = 0, cz = 0, n = 0;
  for (let i = 0; i < traj.voxels.length; ++i) {
    p.set(fr.p[3 * i], fr.p[3 * i + 1], fr.p[3 * i + 2]);
    q.set(fr.q[4 * i + 1], fr.q[4 * i + 2], fr.q[4 * i + 3], fr.q[4 * i]);  // the file: w, x, y, z
    m.compose(p, q, one);
    mesh.setMatrixAt(i, m);
    if (traj.voxels[i].part < 0) { cx += p.x; cy += p.y; cz += p.z; ++n; }
  }
  mesh.instanceMatrix.needsUpdate = true;
  // Each box's outline: the axis-aligned bounds of its voxels' cubes.
  outlines.forEach((o) => o.box.makeEmpty());
  const half = new THREE.Vector3(1, 1, 1).multiplyScalar(traj.voxel_size / 2);
  for (let i = 0; i < traj.voxels.length; ++i) {
    const b = traj.voxels[i].part;
    if (b < 0) continue;
    p.set(fr.p[3 * i], fr.p[3 * i + 1], fr.p[3 * i + 2]);
    outlines[b].box.expandByPoint(p.clone().sub(half)).expandByPoint(p.clone().add(half));
  }
  showTarget(fr.target);
  if (n > 0) {
    const centre = new THREE.Vector3(cx / n, cy / n, cz / n);
    if (jump) target.copy(centre); else target.lerp(centre, 0.1);
  }
  slider.value = f;
  label.textContent = 't = ' + fr.t.toFixed(3) + ' s / ' + traj.frames[traj.frames.length - 1].t.toFixed(3) +
                      ' s (' + traj.env + ', target box ' + fr.target + ')';
}

function place() {
  camera.position.set(target.x + distance * Math.cos(elevation) * Math.cos(azimuth),
                      target.y + distance * Math.cos(elevation) * Math.sin(azimuth),
                      target.z + distance * Math.sin(elevation));
  camera.lookAt(target);
}

let last = performance.now();
function tick(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  if (playing && traj.frames.length > 1) {
    clock += dt * Number(speedSelect.value);
    const end = traj.frames[traj.frames.length - 1].t;
    if (clock > end) { clock = 0; frame = 0; }
    let f = frame;
    while (f + 1 < traj.frames.length && traj.frames[f + 1].t <= clock) ++f;
    if (f !== frame || clock === 0) show(f, false);
  }
  place();
  renderer.render(scene, camera);
  requestAnimationFrame(tick);
}

let dragging = null;
canvas.addEventListener('pointerdown', (e) => { dragging = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
canvas.addEventListener('pointerup', () => { dragging = null; });
canvas.addEventListener('pointermove', (e) => {
  if (!dragging) return;
  azimuth -= (e.clientX - dragging[0]) * 0.01;
  elevation = Math.max(-0.1, Math.min(1.5, elevation + (e.clientY - dragging[1]) * 0.01));
  dragging = [e.clientX, e.clientY];
});
canvas.addEventListener('wheel', (e) => { e.preventDefault(); distance *= Math.exp(e.deltaY * 0.001); }, {passive: false});
playButton.addEventListener('click', () => { playing = !playing; playButton.textContent = playing ? 'pause' : 'play'; });
slider.addEventListener('input', () => { playing = false; playButton.textContent = 'play';
                                         show(Number(slider.value), false); clock = traj.frames[frame].t; });
pick.addEventListener('change', () => load(Number(pick.value)));
load(0);
requestAnimationFrame(tick);
