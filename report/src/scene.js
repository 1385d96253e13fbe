// The 3-D scene: hull (its mesh, in its body frame), pedestal and boom, rope, load and the
// sea surface, placed from one row of the time series as render/scene_layout.h places
// them; z up, metres, the world frame of timeseries.csv.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { SeaGrid, gridSide } from './sea.js';

const PEDESTAL_HEIGHT_M = 8; // render/scene_layout.h: the boom's foot on top of the pedestal

function cylinderBetween(mesh, a, b, radius) {
  const d = new THREE.Vector3().subVectors(b, a), length = Math.max(d.length(), 1e-6);
  mesh.position.copy(a).addScaledVector(d, 0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.divideScalar(length));
  mesh.scale.set(radius, length, radius);
}

export class Scene {
  constructor(canvas, run, waveSets) {
    this.run = run;
    const c = run.columns;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xbfd6ea);
    this.scene.fog = new THREE.Fog(0xbfd6ea, 300, 900);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.5, 3000);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xeef4ff, 0x334455, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(-60, -80, 120);
    this.scene.add(sun);

    // hull: the body frame's triangles, flat shaded
    const hullGeometry = new THREE.BufferGeometry();
    hullGeometry.setAttribute('position', new THREE.BufferAttribute(run.hullVertices, 3));
    hullGeometry.computeVertexNormals();
    this.hull = new THREE.Group();
    this.hull.add(new THREE.Mesh(hullGeometry, new THREE.MeshStandardMaterial({ color: 0xa8322a, flatShading: true, roughness: 0.7 })));
    const base = new THREE.Vector3(...run.data.hull.crane_base_m);
    const pedestal = new THREE.Mesh(new THREE.CylinderGeometry(1.2, 1.5, PEDESTAL_HEIGHT_M, 16),
      new THREE.MeshStandardMaterial({ color: 0xe0b020 }));
    pedestal.rotation.x = Math.PI / 2;
    pedestal.position.copy(base).add(new THREE.Vector3(0, 0, PEDESTAL_HEIGHT_M / 2));
    this.hull.add(pedestal);
    this.boomFoot = base.clone().add(new THREE.Vector3(0, 0, PEDESTAL_HEIGHT_M));
    this.scene.add(this.hull);

    const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 12);
    this.boom = new THREE.Mesh(unitCylinder, new THREE.MeshStandardMaterial({ color: 0xf0c030 }));
    this.rope = new THREE.Mesh(unitCylinder, new THREE.MeshBasicMaterial({ color: 0x202020 }));
    const size = run.data.payload_size_m;
    this.load = new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]),
      new THREE.MeshStandardMaterial({ color: 0x2a70c8 }));
    this.scene.add(this.boom, this.rope, this.load);

    // sea: a square grid about the hull's mean position, its heights from the components
    const n = gridSide(waveSets.componentCount);
    const half = Math.max(120, 1.5 * run.data.hull.length_m);
    let cx = 0, cy = 0;
    for (let i = 0; i < run.rows; i++) { cx += c.hull_x_m[i]; cy += c.hull_y_m[i]; }
    cx /= run.rows; cy /= run.rows;
    this.seaGeometry = new THREE.PlaneGeometry(2 * half, 2 * half, n - 1, n - 1);
    this.seaGeometry.translate(cx, cy, 0);
    const p = this.seaGeometry.attributes.position;
    const xs = new Float32Array(p.count), ys = new Float32Array(p.count);
    for (let v = 0; v < p.count; v++) { xs[v] = p.getX(v); ys[v] = p.getY(v); }
    this.sea = new SeaGrid(waveSets, xs, ys);
    this.scene.add(new THREE.Mesh(this.seaGeometry, new THREE.MeshStandardMaterial({
      color: 0x1f5f8b, roughness: 0.35, metalness: 0.1, transparent: true, opacity: 0.72, side: THREE.DoubleSide })));

    // the camera looks at the rig from the side and a little above, boom tip to load in view
    const rig = Math.max(run.data.hull.length_m, c.boom_tip_z_m[0] - Math.min(0, c.load_z_m[0]));
    const target = new THREE.Vector3(0.5 * (c.hull_x_m[0] + c.boom_tip_x_m[0]), 0.5 * (c.hull_y_m[0] + c.boom_tip_y_m[0]),
      0.35 * c.boom_tip_z_m[0]);
    this.camera.position.set(target.x + 0.8 * rig, target.y - 2.3 * rig, target.z + 0.7 * rig);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.copy(target);
    this.controls.addEventListener('change', () => this.render());
    this.row = -1;
  }

  /** Places everything at row i. */
  show(i) {
    const c = this.run.columns;
    this.row = i;
    this.hull.position.set(c.hull_x_m[i], c.hull_y_m[i], c.hull_z_m[i]);
    this.hull.rotation.set(c.hull_roll_rad[i], c.hull_pitch_rad[i], c.hull_yaw_rad[i], 'ZYX'); // Rz Ry Rx
    this.hull.updateMatrixWorld();
    const tip = new THREE.Vector3(c.boom_tip_x_m[i], c.boom_tip_y_m[i], c.boom_tip_z_m[i]);
    const load = new THREE.Vector3(c.load_x_m[i], c.load_y_m[i], c.load_z_m[i]);
    cylinderBetween(this.boom, this.hull.localToWorld(this.boomFoot.clone()), tip, 0.45);
    const top = load.clone().add(new THREE.Vector3(0, 0, this.run.data.payload_size_m[2] / 2));
    cylinderBetween(this.rope, tip, top, 0.08);
    this.load.position.copy(load);
    const h = this.sea.update(i, this.run.time[i]);
    const p = this.seaGeometry.attributes.position;
    for (let v = 0; v < p.count; v++) p.setZ(v, h[v]);
    p.needsUpdate = true;
    this.seaGeometry.computeVertexNormals();
    this.render();
  }

  resize(w, h) {
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / Math.max(1, h);
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }
}
