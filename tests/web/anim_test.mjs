// The eomsim --html page in a real browser (Debian's chromium, headless, driven by
// playwright-core): for the double pendulum and the helicopter, eomsim writes the CSV and the
// page of one run; the page is loaded from file:// with every other request refused, seeked to
// sample times, and screenshotted. At each time the screenshot must show a ball at the
// projection of each named point, the point computed from the CSV's state by hand-written
// kinematics (the double pendulum's two links; the helicopter's positions as printed in the exam
// solution, models.def's expect lines), and no ball where the point is at another time of the
// run. The joints (the origins where a moving rotation acts, eom_model.joint_origins) must show
// their marker at their hand-computed projection where no ball covers them: the double
// pendulum's fixed pivot at the origin, the helicopter's pivot at the origin and its pitch axis,
// Rz(lambda) Rx(epsilon) [0, La, 0], which is no named point; and no marker where the moving
// joints are at other times. The page must report the time it shows and log no console error.
// The spindle (models.def: one body, the uniform ellipsoid of semi-axes 1, 0.1, 0.05, its
// principal axes turned by beta = 0.4 from the body frame, turning freely at q = 0.3 + 0.5 t on
// an arm r = 0.5) must show its ellipsoid's colour along the long axis at angle q + beta from its
// centre r (cos q, sin q) out to 0.85 of the semi-axis, and none beyond its tip (1.25) and across
// it (3 times the short semi-axis), at times where the analytic angle has turned it far from
// where it started.
//   node anim_test.mjs --eomsim PATH --web WEB_DIR --out DIR [--chromium /usr/bin/chromium]
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = {};
for (let i = 2; i + 1 < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
if (!args.eomsim || !args.web || !args.out) {
  console.error('usage: node anim_test.mjs --eomsim PATH --web WEB_DIR --out DIR [--chromium PATH]');
  process.exit(2);
}
const require = createRequire(resolve(args.web, 'package.json'));
const { PNG } = require('pngjs');
const { launchChromium, openPlayer } = await import(pathToFileURL(resolve(args.web, 'browser.mjs')).href);
mkdirSync(args.out, { recursive: true });

// Hand-written kinematics of the models (their defaults from models.def).
function doublePendulum(s) {
  const l1 = 1;
  const l2 = 1;
  const b1 = [l1 * Math.sin(s.q1), -l1 * Math.cos(s.q1), 0];
  return [b1, [b1[0] + l2 * Math.sin(s.q1 + s.q2), b1[1] - l2 * Math.cos(s.q1 + s.q2), 0]];
}
// Its joints not inside a ball: the pivot (the second joint is bob1's ball).
const doublePendulumJoints = () => [[0, 0, 0]];
function helicopter(s) {
  const La = 0.66;
  const Lh = 0.18;
  const Lw = 0.47;
  const { sin, cos } = Math;
  const [l, e, p] = [s.lambda, s.epsilon, s.p];
  const rotor = (h) => [
    h * cos(l) * cos(p) - h * sin(l) * sin(e) * sin(p) - La * sin(l) * cos(e),
    h * sin(l) * cos(p) + h * cos(l) * sin(e) * sin(p) + La * cos(l) * cos(e),
    -h * cos(e) * sin(p) + La * sin(e),
  ];
  return [rotor(Lh), rotor(-Lh), [Lw * sin(l) * cos(e), -Lw * cos(l) * cos(e), -Lw * sin(e)]];
}
// The pivot of travel and elevation, and the pitch axis Rz(lambda) Rx(epsilon) [0, La, 0].
function helicopterJoints(s) {
  const La = 0.66;
  const { sin, cos } = Math;
  return [[0, 0, 0], [-La * sin(s.lambda) * cos(s.epsilon), La * cos(s.lambda) * cos(s.epsilon), La * sin(s.epsilon)]];
}

const cases = [
  {
    model: 'double_pendulum',
    run: ['--h', '0.01', '--t-end', '3'],
    times: [0, 0.8, 2.3],
    points: ['bob1', 'bob2'],
    kinematics: doublePendulum,
    joints: ['pivot'],
    jointKinematics: doublePendulumJoints,
  },
  {
    model: 'helicopter',
    run: ['--h', '0.01', '--t-end', '3', '--x0', 'epsilon=0.3', '--x0', 'p=0.5', '--x0', 'lambda_dot=1.2', '--u', 'F_f=0.5'],
    times: [0, 1.1, 1.8, 2.6],
    points: ['front_rotor', 'back_rotor', 'counterweight'],
    kinematics: helicopter,
    joints: ['pivot', 'pitch axis'],
    jointKinematics: helicopterJoints,
  },
];

// The ball's orange (web/src/player.js BALL_COLOR 0xe8701a), lit: red well above blue, and above
// green; the grey sticks, the white background, the blue paths and the dark labels are not.
function isBall(png, x, y) {
  const i = 4 * (png.width * y + x);
  const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
  return r - b > 80 && r > g + 20;
}
// The joints' purple (player.js JOINT_COLOR 0x7b2fbe), lit: red and blue above green; the ball's
// orange, the grey sticks, the blue paths and axes and the white background are not.
function isJoint(png, x, y) {
  const i = 4 * (png.width * y + x);
  const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
  return b > g + 40 && r > g + 20;
}
function ballFraction(png, x, y, colour = isBall) {
  let hits = 0;
  let all = 0;
  for (let dy = -2; dy <= 2; ++dy)
    for (let dx = -2; dx <= 2; ++dx) {
      const px = Math.round(x) + dx;
      const py = Math.round(y) + dy;
      if (px < 0 || py < 0 || px >= png.width || py >= png.height) continue;
      ++all;
      if (colour(png, px, py)) ++hits;
    }
  return all > 0 ? hits / all : 0;
}
// Pixel of inertial point r under the page's camera (column-major view V and projection P).
function project(cam, r) {
  const mul = (m, v) => [0, 1, 2, 3].map((i) => m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * v[3]);
  const c = mul(cam.P, mul(cam.V, [r[0], r[1], r[2], 1]));
  return [cam.left + ((c[0] / c[3] + 1) / 2) * cam.width, cam.top + ((1 - c[1] / c[3]) / 2) * cam.height];
}

// Every 25th row's places (kinematics) at least `away` px from the pixels `here`, on the image:
// each must not be `colour` (at most 20 % of its 5x5 pixels); returns how many were looked at.
function noneElsewhere(png, cam, rows, kinematics, here, away, colour, what) {
  let probes = 0;
  for (const other of rows.filter((_, i) => i % 25 === 0)) {
    for (const px of kinematics(other).map((r) => project(cam, r))) {
      if (here.some((h) => Math.hypot(h[0] - px[0], h[1] - px[1]) < away)) continue;
      if (px[0] < 0 || px[1] < 0 || px[0] >= png.width || px[1] >= png.height) continue;
      ++probes;
      if (ballFraction(png, px[0], px[1], colour) > 0.2) check(false, what(px, other));
    }
  }
  return probes;
}

function readCsv(text) {
  const lines = text.trim().split('\n');
  const names = lines[0].split(',');
  return lines.slice(1).map((l) => Object.fromEntries(l.split(',').map((v, i) => [names[i], Number(v)])));
}

const failures = [];
const check = (ok, what) => {
  if (!ok) failures.push(what);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
};

const browser = await launchChromium(args.chromium);
const jointsSeen = {}; // model: how many times each joint was looked at (not under a name)
try {
  for (const c of cases) {
    const pagePath = join(args.out, `${c.model}.html`);
    const csv = execFileSync(args.eomsim, [c.model, ...c.run, '--html', pagePath], { encoding: 'utf8' });
    writeFileSync(join(args.out, `${c.model}.csv`), csv);
    const rows = readCsv(csv);
    const errors = [];
    const page = await openPlayer(browser, pagePath, errors);
    for (const want of c.times) {
      const row = rows.reduce((a, b) => (Math.abs(b.t - want) < Math.abs(a.t - want) ? b : a));
      const cam = await page.evaluate((t) => {
        window.eomAnim.seek(t);
        const cv = document.querySelector('canvas').getBoundingClientRect();
        const camera = window.eomAnim.camera;
        return {
          P: camera.projectionMatrix.elements,
          V: camera.matrixWorldInverse.elements,
          left: cv.left, top: cv.top, width: cv.width, height: cv.height,
          text: document.getElementById('time').textContent,
          labels: [...document.querySelectorAll('.label')].map((e) => {
            const b = e.getBoundingClientRect();
            return [b.left, b.top, b.right, b.bottom];
          }),
        };
      }, row.t);
      const shot = await page.screenshot();
      const file = join(args.out, `${c.model}_t${row.t.toFixed(2)}.png`);
      writeFileSync(file, shot);
      const png = PNG.sync.read(shot);
      check(cam.text.startsWith(`t = ${row.t.toFixed(3)} s`), `${c.model} t=${row.t}: the page shows "${cam.text}"`);
      const here = c.kinematics(row).map((r) => project(cam, r));
      here.forEach((px, k) => {
        const f = ballFraction(png, px[0], px[1]);
        check(f >= 0.8, `${c.model} t=${row.t}: ${c.points[k]} at pixel (${px[0].toFixed(0)}, ${px[1].toFixed(0)}) is drawn (${(100 * f).toFixed(0)} % ball) [${file}]`);
      });
      // Where each point is at the run's other times, at least 60 px from every ball: no ball.
      const probes = noneElsewhere(png, cam, rows, c.kinematics, here, 60, isBall,
        (px, other) => `${c.model} t=${row.t}: a ball at pixel (${px[0].toFixed(0)}, ${px[1].toFixed(0)}), where a point is at t=${other.t}`);
      check(probes >= 3, `${c.model} t=${row.t}: ${probes} places the points pass through elsewhere show no ball`);
      const joints = c.jointKinematics(row).map((r) => project(cam, r));
      // a point's name is written over the scene: a joint under it is not looked at
      const labelled = (px) => cam.labels.some((b) => px[0] >= b[0] - 3 && px[0] <= b[2] + 3 && px[1] >= b[1] - 3 && px[1] <= b[3] + 3);
      joints.forEach((px, k) => {
        jointsSeen[c.model] = jointsSeen[c.model] || c.joints.map(() => 0);
        if (labelled(px)) {
          console.log(`skip ${c.model} t=${row.t}: joint ${c.joints[k]} is under a point's name`);
          return;
        }
        ++jointsSeen[c.model][k];
        const f = ballFraction(png, px[0], px[1], isJoint);
        check(f >= 0.8, `${c.model} t=${row.t}: joint ${c.joints[k]} at pixel (${px[0].toFixed(0)}, ${px[1].toFixed(0)}) is drawn (${(100 * f).toFixed(0)} % joint) [${file}]`);
      });
      // Where the joints are at the run's other times, 40 px from every joint: no joint marker.
      const jointProbes = noneElsewhere(png, cam, rows, c.jointKinematics, joints, 40, isJoint,
        (px, other) => `${c.model} t=${row.t}: a joint marker at pixel (${px[0].toFixed(0)}, ${px[1].toFixed(0)}), where a joint is at t=${other.t}`);
      if (c.joints.length > 1) check(jointProbes >= 3, `${c.model} t=${row.t}: ${jointProbes} places the joints pass through elsewhere show no joint`);
    }
    c.joints.forEach((name, k) =>
      check(jointsSeen[c.model][k] >= 2, `${c.model}: joint ${name} looked at ${jointsSeen[c.model][k]} times, not under a name`));
    check(errors.length === 0, `${c.model}: no console errors${errors.length ? ': ' + errors.join('; ') : ''}`);
    await page.close();
  }
  // The spindle's ellipsoid at the analytic pose.
  {
    const pagePath = join(args.out, 'spindle.html');
    execFileSync(args.eomsim, ['spindle', '--h', '0.01', '--t-end', '4', '--html', pagePath], { encoding: 'utf8' });
    const errors = [];
    const page = await openPlayer(browser, pagePath, errors);
    // The body's green (player.js BODY_COLOR 0x2e9e5b, translucent, lit): green well above red and blue.
    const isBody = (png, x, y) => {
      const i = 4 * (png.width * Math.round(y) + Math.round(x));
      const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
      return g > r + 25 && g > b + 10;
    };
    const bodyFraction = (png, x, y) => {
      let hits = 0;
      for (let dy = -1; dy <= 1; ++dy) for (let dx = -1; dx <= 1; ++dx) hits += isBody(png, x + dx, y + dy) ? 1 : 0;
      return hits / 9;
    };
    for (const t of [0, 2.5]) {
      const cam = await page.evaluate((time) => {
        window.eomAnim.seek(time);
        const cv = document.querySelector('canvas').getBoundingClientRect();
        const camera = window.eomAnim.camera;
        return { P: camera.projectionMatrix.elements, V: camera.matrixWorldInverse.elements,
          left: cv.left, top: cv.top, width: cv.width, height: cv.height, planar: window.eomAnim.planar };
      }, t);
      const shot = await page.screenshot();
      const file = join(args.out, `spindle_t${t.toFixed(2)}.png`);
      writeFileSync(file, shot);
      const png = PNG.sync.read(shot);
      check(cam.planar, `spindle t=${t}: a planar view (the body turns about z only)`);
      const q = 0.3 + 0.5 * t;
      const phi = q + 0.4;
      const c = [0.5 * Math.cos(q), 0.5 * Math.sin(q), 0];
      const along = (s) => [c[0] + s * Math.cos(phi), c[1] + s * Math.sin(phi), 0];
      const across = (s) => [c[0] - s * Math.sin(phi), c[1] + s * Math.cos(phi), 0];
      for (const [where, r, inside] of [['0.5 a along', along(0.5), true], ['-0.5 a along', along(-0.5), true],
        ['0.85 a along', along(0.85), true], ['-0.85 a along', along(-0.85), true],
        ['1.25 a along', along(1.25), false], ['-1.25 a along', along(-1.25), false],
        ['3 b across', across(0.3), false], ['-3 b across', across(-0.3), false]]) {
        const px = project(cam, r);
        const f = bodyFraction(png, px[0], px[1]);
        check(inside ? f >= 0.8 : f <= 0.2,
          `spindle t=${t}: ${where} of the centre, pixel (${px[0].toFixed(0)}, ${px[1].toFixed(0)}), is ${inside ? '' : 'not '}the body (${(100 * f).toFixed(0)} %) [${file}]`);
      }
    }
    check(errors.length === 0, `spindle: no console errors${errors.length ? ': ' + errors.join('; ') : ''}`);
    await page.close();
  }
} finally {
  await browser.close();
}
console.log(`${failures.length === 0 ? 'all checks passed' : failures.length + ' checks failed'}`);
process.exit(failures.length === 0 ? 0 : 1);
