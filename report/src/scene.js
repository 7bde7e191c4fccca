// The 3D replay: the robot's URDF visual shapes and its arm links (drawn between their joints),
// posed per knot with our kinematics (computed by `momentum report`); orbit controls; markers for
// the goals the task has, the COM, the contact point and the contact force; the executed motion, when
// a tracking log was given, as an orange ghost drawn over the plan.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const GOAL_COLOR = 0xff00aa;
const EXECUTED_COLOR = 0xff8c00;

function geometry(v) {
  if (v.type === 'box') return new THREE.BoxGeometry(v.size[0], v.size[1], v.size[2]);
  if (v.type === 'sphere') return new THREE.SphereGeometry(v.size[0], 24, 16);
  // URDF cylinders run along their z axis; three.js's along y.
  const g = new THREE.CylinderGeometry(v.size[0], v.size[0], v.size[1], 24);
  g.rotateX(Math.PI / 2);
  return g;
}

// The robot's meshes: visual shapes, then one cylinder per bone (unit length along y, scaled).
function robot(scene, ghost) {
  const group = new THREE.Group();
  const material = (rgba) => (ghost
    ? new THREE.MeshBasicMaterial({ color: EXECUTED_COLOR, wireframe: true, transparent: true, opacity: 0.3 })
    : new THREE.MeshStandardMaterial({ color: new THREE.Color(rgba[0], rgba[1], rgba[2]), roughness: 0.6 }));
  const meshes = scene.visuals.map((v) => {
    const mesh = new THREE.Mesh(geometry(v), material(v.rgba));
    mesh.matrixAutoUpdate = false;
    mesh.name = `visual:${v.link}`;
    group.add(mesh);
    return mesh;
  });
  const bones = scene.bones.map((b) => {
    const mesh = new THREE.Mesh(new THREE.CylinderGeometry(0.8 * b.radius, 0.8 * b.radius, 1, 16), material([0.55, 0.57, 0.62]));
    mesh.name = `link:${b.link}`;
    group.add(mesh);
    return mesh;
  });
  return { group, meshes, bones };
}

const Y = new THREE.Vector3(0, 1, 0);
function pose(r, shapes, bones) {
  shapes.forEach((p, i) => {
    r.meshes[i].matrix.compose(new THREE.Vector3(p[0], p[1], p[2]), new THREE.Quaternion(p[3], p[4], p[5], p[6]), new THREE.Vector3(1, 1, 1));
  });
  bones.forEach((p, i) => {
    const a = new THREE.Vector3(p[0], p[1], p[2]), b = new THREE.Vector3(p[3], p[4], p[5]);
    const d = b.clone().sub(a);
    const m = r.bones[i];
    m.position.copy(a).addScaledVector(d, 0.5);
    m.quaternion.setFromUnitVectors(Y, d.clone().normalize());
    m.scale.set(1, Math.max(d.length(), 1e-6), 1);
  });
}

// Where t falls between samples: index k and weight s of times[k], times[k + 1].
function locate(times, t) {
  if (t <= times[0]) return [0, 0];
  if (t >= times[times.length - 1]) return [times.length - 2, 1];
  let k = 0;
  while (times[k + 1] < t) ++k;
  return [k, (t - times[k]) / (times[k + 1] - times[k])];
}
const lerp = (a, b, s) => a.map((x, i) => x + s * (b[i] - x));
function shapesAt(frames, k, s) {
  return frames[k].map((a, i) => {
    const b = frames[k + 1][i];
    const q = new THREE.Quaternion(a[3], a[4], a[5], a[6]).slerp(new THREE.Quaternion(b[3], b[4], b[5], b[6]), s);
    return [...lerp(a.slice(0, 3), b.slice(0, 3), s), q.x, q.y, q.z, q.w];
  });
}
const bonesAt = (frames, k, s) => frames[k].map((a, i) => lerp(a, frames[k + 1][i], s));

export function createScene(canvas, data) {
  const width = canvas.clientWidth || 640, height = canvas.clientHeight || 480;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const camera = new THREE.PerspectiveCamera(40, width / height, 0.05, 50);
  camera.up.set(0, 0, 1);
  const ball = data.series.ball;
  const cx = (Math.min(...ball.x) + Math.max(...ball.x)) / 2, cy = (Math.min(...ball.y) + Math.max(...ball.y)) / 2;
  const target = new THREE.Vector3(cx, cy, 0.8);
  camera.position.set(cx + 2.6, cy - 3.2, 2.0);
  camera.lookAt(target);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(3, -2, 5);
  scene.add(sun);
  const grid = new THREE.GridHelper(6, 12, 0x999999, 0xcccccc);
  grid.rotateX(Math.PI / 2);
  grid.position.set(Math.round(cx), Math.round(cy), 0);
  scene.add(grid);
  const axes = new THREE.AxesHelper(0.5);  // {I}: x red, y green, z blue
  axes.name = 'world axes';
  scene.add(axes);

  const planned = robot(data.scene, false);
  scene.add(planned.group);
  let executed = null;
  if (data.tracking) {
    executed = robot(data.scene, true);
    scene.add(executed.group);
  }
  // Goal markers: only for the goals the task has.
  const markers = { endEffectorGoals: 0, orientationGoals: 0, baseGoal: 0 };
  for (const goal of data.goals) {
    const marker = new THREE.Mesh(new THREE.SphereGeometry(0.03, 16, 12), new THREE.MeshBasicMaterial({ color: GOAL_COLOR }));
    marker.position.set(goal.position[0], goal.position[1], goal.position[2]);
    marker.name = `goal:${goal.name}`;
    scene.add(marker);
    if (goal.orientation) {
      // The goal orientation as a triad (x red, y green, z blue) at the goal.
      const triad = new THREE.AxesHelper(0.15);
      triad.position.copy(marker.position);
      triad.quaternion.set(goal.orientation[0], goal.orientation[1], goal.orientation[2], goal.orientation[3]);
      triad.name = `goal orientation:${goal.name}`;
      scene.add(triad);
      ++markers.orientationGoals;
    }
    ++markers.endEffectorGoals;
  }
  if (data.base_goal) {
    const ring = new THREE.Mesh(new THREE.RingGeometry(0.08, 0.11, 32), new THREE.MeshBasicMaterial({ color: GOAL_COLOR, side: THREE.DoubleSide }));
    ring.position.set(data.base_goal[0], data.base_goal[1], 0.002);
    ring.name = 'goal:base';
    scene.add(ring);
    ++markers.baseGoal;
  }
  // The COM (yellow) and its ground projection, the contact point (black) and the contact force
  // (an arrow from the contact, 1 m per m g).
  const com = new THREE.Mesh(new THREE.SphereGeometry(0.035, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffc000, depthTest: false }));
  com.renderOrder = 2;
  const comShadow = new THREE.Mesh(new THREE.CircleGeometry(0.03, 24), new THREE.MeshBasicMaterial({ color: 0xffc000 }));
  const contact = new THREE.Mesh(new THREE.CircleGeometry(0.04, 24), new THREE.MeshBasicMaterial({ color: 0x111111 }));
  const force = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0x008800, 0.08, 0.05);
  force.line.material.depthTest = false;  // drawn over the ball and body it points into
  force.cone.material.depthTest = false;
  force.renderOrder = 3;
  for (const o of [com, comShadow, contact, force]) scene.add(o);

  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(target);
  controls.update();

  let current = 0;
  const place = (t) => {
    current = t;
    const [k, s] = locate(data.t, t);
    pose(planned, shapesAt(data.scene.frames, k, s), bonesAt(data.scene.bone_frames, k, s));
    if (executed) {
      const [e, w] = locate(data.tracking.t, t);
      pose(executed, shapesAt(data.tracking.frames, e, w), bonesAt(data.tracking.bone_frames, e, w));
    }
    const c = lerp(data.series.com[k], data.series.com[k + 1], s);
    com.position.set(c[0], c[1], c[2]);
    comShadow.position.set(c[0], c[1], 0.003);
    const p = [ball.x[k] + s * (ball.x[k + 1] - ball.x[k]), ball.y[k] + s * (ball.y[k + 1] - ball.y[k])];
    contact.position.set(p[0], p[1], 0.004);
    const f = new THREE.Vector3(...lerp(data.series.contact_force[k], data.series.contact_force[k + 1], s));
    force.position.set(p[0], p[1], 0.005);
    force.setDirection(f.clone().normalize());
    force.setLength(Math.max(f.length() / data.weight, 0.1), 0.08, 0.05);
  };
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  const setTime = (t) => {
    place(t);
    render();
  };
  setTime(0);

  // A still of the robot at t, from a fixed side view (the filmstrip), as a data URL.
  const still = new THREE.PerspectiveCamera(35, 300 / 240, 0.05, 50);
  still.up.set(0, 0, 1);
  const snapshot = (t, w, h) => {
    place(t);
    const [k, s] = locate(data.t, t);
    const c = [ball.x[k] + s * (ball.x[k + 1] - ball.x[k]), ball.y[k] + s * (ball.y[k + 1] - ball.y[k])];
    still.aspect = w / h;
    still.updateProjectionMatrix();
    still.position.set(c[0] + 1.8, c[1] - 3.0, 1.5);
    still.lookAt(c[0], c[1], 0.85);
    renderer.setSize(w, h, false);
    renderer.render(scene, still);
    const url = canvas.toDataURL('image/png');
    renderer.setSize(width, height, false);
    setTime(current);
    return url;
  };

  return {
    setTime,
    snapshot,
    // For the test: what the scene holds and where things are.
    describe: () => ({
      links: planned.bones.length,
      visuals: planned.meshes.length,
      ghost: executed !== null,
      markers,
      camera: camera.position.toArray(),
      com: com.position.toArray(),
      force: force.visible,
    }),
    // The world position of visual i of the planned robot; bone i's middle with i < 0 as ~i.
    visualPosition: (i) => {
      if (i < 0) return planned.bones[~i].position.toArray();
      const m = planned.meshes[i].matrix.elements;
      return [m[12], m[13], m[14]];
    },
  };
}
