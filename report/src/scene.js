// The 3D replay: the robot's URDF visual shapes posed per knot (poses computed by `momentum report`
// with our kinematics), goal markers, and the executed motion as a translucent ghost when a
// controller tracking log was given.
import * as THREE from 'three';

function geometry(v) {
  if (v.type === 'box') return new THREE.BoxGeometry(v.size[0], v.size[1], v.size[2]);
  if (v.type === 'sphere') return new THREE.SphereGeometry(v.size[0], 24, 16);
  // URDF cylinders run along their z axis; three.js's along y.
  const g = new THREE.CylinderGeometry(v.size[0], v.size[0], v.size[1], 24);
  g.rotateX(Math.PI / 2);
  return g;
}

function robot(visuals, opacity) {
  const group = new THREE.Group();
  const meshes = visuals.map((v) => {
    const color = new THREE.Color(v.rgba[0], v.rgba[1], v.rgba[2]);
    const material = new THREE.MeshStandardMaterial({ color, transparent: opacity < 1, opacity, roughness: 0.6 });
    const mesh = new THREE.Mesh(geometry(v), material);
    mesh.matrixAutoUpdate = false;
    group.add(mesh);
    return mesh;
  });
  return { group, meshes };
}

function pose(meshes, frame) {
  frame.forEach((p, i) => {
    meshes[i].matrix.compose(
      new THREE.Vector3(p[0], p[1], p[2]),
      new THREE.Quaternion(p[3], p[4], p[5], p[6]),
      new THREE.Vector3(1, 1, 1),
    );
  });
}

// Linear interpolation between the two frames around t (positions; orientations by slerp).
function frameAt(times, frames, t) {
  if (t <= times[0]) return frames[0];
  if (t >= times[times.length - 1]) return frames[frames.length - 1];
  let k = 0;
  while (times[k + 1] < t) ++k;
  const s = (t - times[k]) / (times[k + 1] - times[k]);
  return frames[k].map((a, i) => {
    const b = frames[k + 1][i];
    const q = new THREE.Quaternion(a[3], a[4], a[5], a[6]).slerp(new THREE.Quaternion(b[3], b[4], b[5], b[6]), s);
    return [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), q.x, q.y, q.z, q.w];
  });
}

export function createScene(canvas, data) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.clientWidth || 640, canvas.clientHeight || 480, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const camera = new THREE.PerspectiveCamera(40, (canvas.clientWidth || 640) / (canvas.clientHeight || 480), 0.05, 50);
  camera.up.set(0, 0, 1);
  const ball = data.series.ball;
  const cx = (Math.min(...ball.x) + Math.max(...ball.x)) / 2, cy = (Math.min(...ball.y) + Math.max(...ball.y)) / 2;
  camera.position.set(cx + 2.6, cy - 3.2, 2.0);
  camera.lookAt(cx, cy, 0.8);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(3, -2, 5);
  scene.add(sun);
  const grid = new THREE.GridHelper(6, 12, 0x999999, 0xcccccc);
  grid.rotateX(Math.PI / 2);
  grid.position.set(Math.round(cx), Math.round(cy), 0);
  scene.add(grid);

  const planned = robot(data.scene.visuals, 1.0);
  scene.add(planned.group);
  let executed = null;
  if (data.tracking) {
    executed = robot(data.scene.visuals, 0.35);
    scene.add(executed.group);
  }
  for (const goal of data.goals) {
    const marker = new THREE.Mesh(new THREE.SphereGeometry(0.03, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff00aa }));
    marker.position.set(goal.position[0], goal.position[1], goal.position[2]);
    scene.add(marker);
  }
  if (data.base_goal) {
    const ring = new THREE.Mesh(new THREE.RingGeometry(0.08, 0.11, 32), new THREE.MeshBasicMaterial({ color: 0xff00aa, side: THREE.DoubleSide }));
    ring.position.set(data.base_goal[0], data.base_goal[1], 0.002);
    scene.add(ring);
  }

  const setTime = (t) => {
    pose(planned.meshes, frameAt(data.t, data.scene.frames, t));
    if (executed) pose(executed.meshes, frameAt(data.tracking.t, data.tracking.frames, t));
    renderer.render(scene, camera);
  };
  setTime(0);
  return {
    setTime,
    // The world position of visual i of the planned robot (for tests).
    visualPosition: (i) => {
      const m = planned.meshes[i].matrix.elements;
      return [m[12], m[13], m[14]];
    },
  };
}
