// The player of eomsim --html pages: draws the named points of a mechanical model as balls, its
// joints (eom_model.joint_origins: the origins of the frames where a moving rotation acts) as
// purple markers (a box for a joint fixed in the base frame, a small sphere for a moving one),
// a stick from each point to the joint it hangs from (eom_model.point_joints) or else to its
// parent (eom_model.point_parents: another point, -1 the inertial origin, -2 none), a stick from
// each joint to its parent joint (eom_model.joint_parents), and each point's path, and plays the
// samples written by eomsim.
//
// Each rigid body is drawn as the translucent ellipsoid of uniform density with its mass and
// inertia (runtime/eom_ellipsoid.h), placed at its centre of mass and turned with its axes.
//
// The data (page <script id="eom-data">): {model, description, method, points: [names],
// parents: [ints], joints: [{name, parent}], point_joints: [ints], samples: [[t, x0, y0, z0,
// x1, ..., then per body c (3), R (9), then per joint its origin (3)], ...],
// bodies: [{name, axes: [a, b, c] or null, principal: [9]}]} (runtime/eom_html.h).
// A model whose points and joints all keep one coordinate constant is planar and gets a fixed camera
// looking along that axis (pan and zoom only); others get a perspective camera, z up, with orbit
// and zoom. The URL's hash may hold `t=T` (start paused at time T).
// window.eomAnim = {seek(t), play(), pause(), time(), camera, data} for scripts and tests.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DRenderer, CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';

const BALL_COLOR = 0xe8701a;
const STICK_COLOR = 0x555555;
const PATH_COLOR = 0x7fa7d9;
const BODY_COLOR = 0x2e9e5b;
const JOINT_COLOR = 0x7b2fbe;
const ORIGIN = -1;
const NONE = -2;

const data = JSON.parse(document.getElementById('eom-data').textContent);
const samples = data.samples;
const n = data.points.length;
const bodies = data.bodies || [];
const joints = data.joints || [];
const pointJoints = data.point_joints || [];
const nj = joints.length;
const jointBase = 1 + 3 * n + 12 * bodies.length; // joint j's origin: samples[i][jointBase + 3 j ..]
// A point with a joint hangs from it; otherwise from its parent point or the origin.
const hangsFromJoint = (k) => pointJoints[k] !== undefined && pointJoints[k] >= 0;
const toOrigin = (k) => !hangsFromJoint(k) && data.parents[k] === ORIGIN;
const t0 = samples[0][0];
const tEnd = samples[samples.length - 1][0];

document.title = `${data.model} - eomsim`;
const title = document.getElementById('title');
title.textContent = `${data.model} `;
const small = document.createElement('small');
small.textContent = `${data.description} (${data.method})`;
title.appendChild(small);

// Extents of every point over the run, and of the origin when a stick goes there.
const lo = [Infinity, Infinity, Infinity];
const hi = [-Infinity, -Infinity, -Infinity];
function extend(v, c) {
  if (v === null) return;
  lo[c] = Math.min(lo[c], v);
  hi[c] = Math.max(hi[c], v);
}
for (const s of samples) for (let k = 0; k < 3 * n; ++k) extend(s[1 + k], k % 3);
for (const s of samples) for (let k = 0; k < 3 * nj; ++k) extend(s[jointBase + k], k % 3);
// A body's ellipsoid reaches at most its largest semi-axis from its centre.
bodies.forEach((b, k) => {
  if (!b.axes) return;
  const reach = Math.max(...b.axes);
  for (const s of samples)
    for (let c = 0; c < 3; ++c) {
      const v = s[1 + 3 * n + 12 * k + c];
      if (v !== null) {
        extend(v - reach, c);
        extend(v + reach, c);
      }
    }
});
if (data.parents.some((_, k) => toOrigin(k))) for (let c = 0; c < 3; ++c) extend(0, c);
for (let c = 0; c < 3; ++c) if (!(lo[c] <= hi[c])) lo[c] = hi[c] = 0;
const size = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
const center = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
// The axis along which no point or joint moves (z first: planar models are mostly written in x-y), and
// about which alone every body turns.
const plo = [Infinity, Infinity, Infinity];
const phi = [-Infinity, -Infinity, -Infinity];
const coordinates = [...Array(3 * n).keys()].map((k) => 1 + k).concat([...Array(3 * nj).keys()].map((k) => jointBase + k));
for (const s of samples)
  for (const i of coordinates)
    if (s[i] !== null) {
      const c = (i - (i < jointBase ? 1 : jointBase)) % 3;
      plo[c] = Math.min(plo[c], s[i]);
      phi[c] = Math.max(phi[c], s[i]);
    }
const turnsOnlyAbout = (c) => samples.every((s) => bodies.every((b, k) => {
  const R = s.slice(4 + 3 * n + 12 * k, 13 + 3 * n + 12 * k);
  return R.includes(null) || Math.abs(Math.abs(R[4 * c]) - 1) <= 1e-9;
}));
const flat = [2, 1, 0].find((c) => !(phi[c] - plo[c] > 1e-9 * size) && turnsOnlyAbout(c));
const planar = flat !== undefined;

const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
const labels = new CSS2DRenderer();
labels.domElement.style.position = 'absolute';
labels.domElement.style.top = '0';
labels.domElement.style.pointerEvents = 'none';
view.appendChild(labels.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xffffff);
scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 1.6));

let camera;
if (planar) {
  camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -100 * size, 100 * size);
  const eye = new THREE.Vector3();
  eye.setComponent(flat, 10 * size);
  if (flat === 1) eye.negate(); // look at the x-z plane from -y, so that x runs to the right
  camera.up.set(0, flat === 2 ? 1 : 0, flat === 2 ? 0 : 1);
  camera.position.copy(center).add(eye);
} else {
  camera = new THREE.PerspectiveCamera(40, 1, size / 100, size * 100);
  camera.up.set(0, 0, 1);
  const dir = new THREE.Vector3(1.0, -1.6, 0.9).normalize();
  camera.position.copy(center).addScaledVector(dir, 1.9 * size);
}
camera.lookAt(center);
const headlight = new THREE.DirectionalLight(0xffffff, 1.4);
headlight.position.set(0.3, 0.5, 1);
camera.add(headlight);
scene.add(camera);

// Fits the view to the window; the planar view shows the whole motion with a margin.
function resize() {
  const w = view.clientWidth;
  const h = view.clientHeight;
  renderer.setSize(w, h);
  labels.setSize(w, h);
  if (planar) {
    const axes = [0, 1, 2].filter((c) => c !== flat);
    const half = 0.7 * Math.max(hi[axes[0]] - lo[axes[0]], (hi[axes[1]] - lo[axes[1]]) * (w / h), 0.1 * size);
    camera.left = -half;
    camera.right = half;
    camera.top = half * (h / w);
    camera.bottom = -half * (h / w);
  } else {
    camera.aspect = w / h;
  }
  camera.updateProjectionMatrix();
  render();
}

const ballRadius = 0.035 * size;
const stickRadius = 0.012 * size;
const ballGeometry = new THREE.SphereGeometry(ballRadius, 32, 16);
const ballMaterial = new THREE.MeshPhongMaterial({ color: BALL_COLOR, shininess: 30 });
const stickGeometry = new THREE.CylinderGeometry(stickRadius, stickRadius, 1, 16);
// The sticks go beneath the balls and joint markers (drawn first, writing no depth): a stick that
// points at the camera would otherwise hide the marker of the joint it starts from.
const stickMaterial = new THREE.MeshPhongMaterial({ color: STICK_COLOR, depthWrite: false });
const balls = [];
const sticks = [];
const tags = []; // the names, placed up and right of the balls on the screen by render()
const screenUp = new THREE.Vector3();
for (let k = 0; k < n; ++k) {
  const ball = new THREE.Mesh(ballGeometry, ballMaterial);
  const label = document.createElement('div');
  const text = document.createElement('div');
  text.className = 'label';
  text.textContent = data.points[k];
  label.appendChild(text);
  const tag = new CSS2DObject(label);
  ball.add(tag);
  tags.push(tag);
  scene.add(ball);
  balls.push(ball);
  const stick = new THREE.Mesh(stickGeometry, stickMaterial);
  stick.renderOrder = -1;
  stick.visible = hangsFromJoint(k) || data.parents[k] !== NONE;
  scene.add(stick);
  sticks.push(stick);
}
// The joints: markers larger than the sticks and smaller than the balls (a joint at a named
// point is inside its ball), and a stick from each joint to its parent joint.
const jointMaterial = new THREE.MeshPhongMaterial({ color: JOINT_COLOR, shininess: 20 });
const fixedGeometry = new THREE.BoxGeometry(1, 1, 1).scale(3.4 * stickRadius, 3.4 * stickRadius, 3.4 * stickRadius);
const movingGeometry = new THREE.SphereGeometry(2.4 * stickRadius, 24, 12);
const jointMarkers = [];
const jointSticks = [];
for (let j = 0; j < nj; ++j) {
  const marker = new THREE.Mesh(joints[j].parent === ORIGIN ? fixedGeometry : movingGeometry, jointMaterial);
  scene.add(marker);
  jointMarkers.push(marker);
  const stick = new THREE.Mesh(stickGeometry, stickMaterial);
  stick.renderOrder = -1;
  stick.visible = false;
  scene.add(stick);
  jointSticks.push(stick);
}
if (data.parents.some((_, k) => toOrigin(k))) {
  const pivot = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1).scale(2.5 * stickRadius, 2.5 * stickRadius, 2.5 * stickRadius),
    new THREE.MeshPhongMaterial({ color: 0x222222 }));
  scene.add(pivot);
}
scene.add(new THREE.AxesHelper(0.15 * size));

// The bodies' ellipsoids; principal[k] turns the unit sphere's axes onto the body's principal axes.
const ellipsoids = [];
const principal = [];
const sphere = new THREE.SphereGeometry(1, 48, 24);
const bodyMaterial = new THREE.MeshPhongMaterial({ color: BODY_COLOR, transparent: true, opacity: 0.55, depthWrite: false });
for (const b of bodies) {
  const mesh = new THREE.Mesh(sphere, bodyMaterial);
  mesh.visible = false;
  if (b.axes) mesh.scale.set(b.axes[0], b.axes[1], b.axes[2]);
  ellipsoids.push(mesh);
  scene.add(mesh);
  const E = b.principal || [1, 0, 0, 0, 1, 0, 0, 0, 1];
  principal.push(new THREE.Matrix4().set(E[0], E[1], E[2], 0, E[3], E[4], E[5], 0, E[6], E[7], E[8], 0, 0, 0, 0, 1));
}

// Each point's whole path, drawn behind the figure.
for (let k = 0; k < n; ++k) {
  const path = [];
  for (const s of samples) {
    const p = s.slice(1 + 3 * k, 4 + 3 * k);
    if (!p.includes(null)) path.push(new THREE.Vector3(p[0], p[1], p[2]));
  }
  const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path),
    new THREE.LineBasicMaterial({ color: PATH_COLOR, transparent: true, opacity: 0.6 }));
  line.renderOrder = -1;
  scene.add(line);
}

const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(center);
controls.enableRotate = !planar;
controls.update();
controls.addEventListener('change', render);

// The index i of the last sample with samples[i][0] <= t.
function sampleBefore(t) {
  let a = 0;
  let b = samples.length - 1;
  while (a < b) {
    const m = (a + b + 1) >> 1;
    if (samples[m][0] <= t) a = m;
    else b = m - 1;
  }
  return a;
}

// The 3 values at samples' index c at time t (point k: c = 1 + 3 k), linear between the samples.
function positionAt(t, c, out) {
  const i = sampleBefore(t);
  const j = Math.min(i + 1, samples.length - 1);
  const a = samples[i];
  const b = samples[j];
  const w = b[0] > a[0] ? Math.min(Math.max((t - a[0]) / (b[0] - a[0]), 0), 1) : 0;
  if (a[c] === null || b[c] === null || a[c + 1] === null || b[c + 1] === null || a[c + 2] === null || b[c + 2] === null)
    return false;
  out.set(a[c] + w * (b[c] - a[c]), a[c + 1] + w * (b[c + 1] - a[c + 1]), a[c + 2] + w * (b[c + 2] - a[c + 2]));
  return true;
}

// Body k at time t: its centre linear between the samples, its rotation R E spherically.
const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();
const turn = new THREE.Matrix4();
function orientation(s, k, q) {
  const c = 4 + 3 * n + 12 * k;
  const R = s.slice(c, c + 9);
  if (R.includes(null)) return false;
  turn.set(R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, 0, 0, 0, 1).multiply(principal[k]);
  q.setFromRotationMatrix(turn);
  return true;
}
function placeBody(t, k) {
  const mesh = ellipsoids[k];
  const i = sampleBefore(t);
  const j = Math.min(i + 1, samples.length - 1);
  const a = samples[i];
  const b = samples[j];
  const w = b[0] > a[0] ? Math.min(Math.max((t - a[0]) / (b[0] - a[0]), 0), 1) : 0;
  const c = 1 + 3 * n + 12 * k;
  const centre = [0, 1, 2].map((d) => (a[c + d] === null || b[c + d] === null ? null : a[c + d] + w * (b[c + d] - a[c + d])));
  mesh.visible = Boolean(bodies[k].axes) && !centre.includes(null) && orientation(a, k, qa) && orientation(b, k, qb);
  if (!mesh.visible) return;
  mesh.position.set(centre[0], centre[1], centre[2]);
  mesh.quaternion.slerpQuaternions(qa, qb, w);
}

const up = new THREE.Vector3(0, 1, 0);
const origin = new THREE.Vector3(0, 0, 0);
const delta = new THREE.Vector3();
// Sets stick between the shown objects a and b (null: nothing to connect).
function connect(stick, a, b) {
  stick.visible = a !== null && b !== null && a.visible && b.visible;
  if (!stick.visible) return;
  delta.subVectors(a.position, b.position);
  const length = delta.length();
  stick.visible = length > 0;
  if (!stick.visible) return;
  stick.position.copy(b.position).addScaledVector(delta, 0.5);
  stick.quaternion.setFromUnitVectors(up, delta.divideScalar(length));
  stick.scale.set(1, length, 1);
}
const originMark = { visible: true, position: origin };
function place(t) {
  for (let k = 0; k < bodies.length; ++k) placeBody(t, k);
  for (let k = 0; k < n; ++k) balls[k].visible = positionAt(t, 1 + 3 * k, balls[k].position);
  for (let j = 0; j < nj; ++j) jointMarkers[j].visible = positionAt(t, jointBase + 3 * j, jointMarkers[j].position);
  for (let k = 0; k < n; ++k) {
    const parent = data.parents[k];
    if (hangsFromJoint(k)) connect(sticks[k], balls[k], jointMarkers[pointJoints[k]]);
    else connect(sticks[k], balls[k], parent === ORIGIN ? originMark : parent === NONE ? null : balls[parent]);
  }
  for (let j = 0; j < nj; ++j)
    connect(jointSticks[j], jointMarkers[j], joints[j].parent >= 0 ? jointMarkers[joints[j].parent] : null);
}

function render() {
  screenUp.set(0.8 * ballRadius, 0.8 * ballRadius, 0).applyQuaternion(camera.quaternion);
  for (const tag of tags) tag.position.copy(screenUp);
  renderer.render(scene, camera);
  labels.render(scene, camera);
}

const slider = document.getElementById('slider');
const timeText = document.getElementById('time');
const playButton = document.getElementById('play');
const speed = document.getElementById('speed');
slider.min = String(t0);
slider.max = String(tEnd);
let now = t0;
let playing = true;
let last = null;

function seek(t) {
  now = Math.min(Math.max(t, t0), tEnd);
  slider.value = String(now);
  timeText.textContent = `t = ${now.toFixed(3)} s / ${tEnd.toFixed(3)} s`;
  place(now);
  render();
}
function play() {
  if (now >= tEnd) seek(t0);
  playing = true;
  last = null;
  playButton.textContent = 'Pause';
}
function pause() {
  playing = false;
  playButton.textContent = 'Play';
}
playButton.addEventListener('click', () => (playing ? pause() : play()));
slider.addEventListener('input', () => {
  pause();
  seek(Number(slider.value));
});

function tick(ms) {
  if (playing) {
    if (last !== null) {
      const t = now + ((ms - last) / 1000) * Number(speed.value);
      seek(t > tEnd ? t0 : t); // loop
    }
    last = ms;
  }
  requestAnimationFrame(tick);
}

window.addEventListener('resize', resize);
resize();
const start = /(?:^#|&)t=([-+0-9.eE]+)/.exec(window.location.hash);
if (start) pause();
seek(start ? Number(start[1]) : t0);
requestAnimationFrame(tick);
window.eomAnim = { seek, play, pause, time: () => now, camera, data, planar };
