#include "report/replay.h"

#include <unistd.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/base64.h"
#include "io/error.h"
#include "io/text_file.h"
#include "report/trajectory_file.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kThreeInViewer = "viewer/node_modules/three/build/three.module.min.js";

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// JSON inside <script type="application/json">: "</" only occurs inside strings, where "<\/" means the same.
std::string script_safe_json(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

// The player: one InstancedMesh of voxel cubes, posed from each frame's positions and quaternions;
// drag to orbit, wheel to zoom; the camera follows the robot.
constexpr const char* kPlayerScript = R"JS(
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
let traj = null, mesh = null, grid = null, frame = 0, clock = 0, playing = true;
const target = new THREE.Vector3();
let azimuth = -Math.PI / 3, elevation = 0.45, distance = 0.35;
const m = new THREE.Matrix4(), p = new THREE.Vector3(), q = new THREE.Quaternion(), one = new THREE.Vector3(1, 1, 1);

function load(k) {
  traj = trajectories[k];
  if (mesh) { scene.remove(mesh); mesh.geometry.dispose(); mesh.material.dispose(); }
  if (grid) scene.remove(grid);
  const s = traj.voxel_size;
  mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(s * 0.96, s * 0.96, s * 0.96),
                                 new THREE.MeshLambertMaterial(), traj.voxels.length);
  const colour = new THREE.Color();
  traj.voxels.forEach((v, i) => {
    const c = traj.palette[v.material].rgba;
    colour.setRGB(c[0], c[1], c[2]);
    mesh.setColorAt(i, colour);
  });
  scene.add(mesh);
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
)JS";

}  // namespace

Replay read_replay(const std::string& path) {
  Replay r;
  r.name = fs::path(path).filename().string();
  r.json = io::read_text_file(path, "the trajectory file");
  const TrajectoryFile checked = parse_trajectory(r.json, path);  // one reader checks every field
  r.env = checked.env;
  r.frames = static_cast<int>(checked.frames.size());
  return r;
}

std::string find_three(const std::string& given) {
  std::error_code ec;
  if (!given.empty()) {
    if (!fs::is_regular_file(given, ec))
      throw io::InputError(given + ": three.js module not found (run `npm ci` in viewer/)");
    return given;
  }
  std::vector<fs::path> tried = {fs::current_path(ec) / kThreeInViewer};
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
      tried.push_back(dir / kThreeInViewer);
  for (const fs::path& p : tried)
    if (fs::is_regular_file(p, ec)) return p.string();
  throw io::InputError(tried.front().string() +
                       ": three.js module not found (run `npm ci` in viewer/, or give --three FILE)");
}

std::string replay_section(const std::vector<Replay>& replays, const std::string& three_module_source) {
  std::ostringstream h;
  h << "<h2>Replay</h2>\n<div id=\"replay\">\n<select id=\"replay-pick\">";
  for (std::size_t i = 0; i < replays.size(); ++i)
    h << "<option value=\"" << i << "\">" << escape(replays[i].name) << " (" << escape(replays[i].env) << ", "
      << replays[i].frames << " frames)</option>";
  h << "</select> <button id=\"replay-play\">pause</button> speed <select id=\"replay-speed\">"
       "<option>0.05</option><option selected>0.25</option><option>1</option></select>\n"
       "<input id=\"replay-time\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" style=\"width:480px\"> "
       "<span id=\"replay-label\"></span><br>\n"
       "<canvas id=\"replay-canvas\" width=\"960\" height=\"540\" style=\"border:1px solid #ccc;cursor:grab\"></canvas>\n"
       "<p>Drag to orbit, scroll to zoom. Colours: hard muscle red, soft muscle orange, bone blue, fat cyan, box yellow.</p>\n"
       "</div>\n";
  for (std::size_t i = 0; i < replays.size(); ++i)
    h << "<script type=\"application/json\" class=\"replay-data\" id=\"replay-data-" << i << "\">"
      << script_safe_json(replays[i].json) << "</script>\n";
  h << "<script type=\"text/plain\" id=\"three-module\">"
    << io::base64_encode({reinterpret_cast<const unsigned char*>(three_module_source.data()), three_module_source.size()})
    << "</script>\n<script type=\"module\">" << kPlayerScript << "</script>\n";
  return h.str();
}

}  // namespace evovox::report
