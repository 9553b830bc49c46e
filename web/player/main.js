// The one-file offline player of an embryo-viewer export.
//
// The page holds the glTF binary (base64, <script id="model">); this script reads it with
// three.js's GLTFLoader, frames it with the file's camera, and plays its one animation
// by setting the animation's time from a slider: T in [0, pairs] (T = k + t, pair k at
// its time t, as in the app's chain timeline). Nothing is fetched: the page works from
// file:// with no network. window.player is what the page's tests read and drive.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';

const STEP = 0.02; // an arrow key moves t by this much of a pair
const $ = (id) => document.getElementById(id);

function bytesOf(text) {
  const bin = atob(text.replace(/\s+/g, ''));
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

function fixed(x, digits) {
  return Number(x).toFixed(digits);
}

// What the caption says at T: the stages, age and CRL (linear between stages), as the app.
function caption(info, T) {
  const n = info.pairs.length;
  const k = Math.min(Math.floor(T), n - 1);
  const t = T - k;
  if (!info.stages.length) return `t = ${fixed(t, 2)}`;
  const a = info.stages[k];
  const b = info.stages[k + 1];
  let where = `Carnegie stage ${a.stage} → ${b.stage} (t = ${fixed(t, 2)})`;
  if (t <= 1e-9) where = `Carnegie stage ${a.stage}`;
  else if (t >= 1 - 1e-9) where = `Carnegie stage ${b.stage}`;
  const parts = [where];
  if (a.age_days != null && b.age_days != null) {
    parts.push(`≈ ${fixed(a.age_days + t * (b.age_days - a.age_days), 1)} days`);
  }
  const ca = a.crown_rump_length_mm;
  const cb = b.crown_rump_length_mm;
  if (ca != null && cb != null) parts.push(`CRL ≈ ${fixed(ca + t * (cb - ca), 1)} mm`);
  return parts.join(' · ');
}

class Player {
  constructor(gltf) {
    // (a writer may leave out empty lists and strings)
    const defaults = { stages: [], methods: [], notice: '', description: '', title: '' };
    this.info = { ...defaults, ...gltf.parser.json.asset.extras.embryo_viewer };
    this.span = this.info.pairs.length;
    this.T = 0;
    this.playing = false;
    this.shown = 'all';
    this.view = $('view');
    this.setUpRenderers();
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xffffff);
    this.scene.add(gltf.scene);
    this.setUpCamera(gltf);
    this.mixer = new THREE.AnimationMixer(gltf.scene);
    this.action = this.mixer.clipAction(gltf.animations[0]);
    this.action.setLoop(THREE.LoopOnce, 1);
    this.action.clampWhenFinished = true;
    this.action.play();
    this.action.paused = true;
    this.groups = gltf.scene.children.filter((o) => o.userData.method !== undefined);
    this.addLabels(gltf.scene);
    this.setUpControls();
    this.resize();
    window.addEventListener('resize', () => this.resize());
    this.setT(0);
    this.last = performance.now();
    this.renderer.setAnimationLoop(() => this.frame());
  }

  setUpRenderers() {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.view.appendChild(this.renderer.domElement);
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = 'labels';
    this.view.appendChild(this.labels.domElement);
  }

  // The file's camera (framing every stage at every time) with a headlight, and
  // orbit/zoom about the point it looks at.
  setUpCamera(gltf) {
    gltf.scene.updateMatrixWorld(true);
    const framing = gltf.cameras[0];
    const camera = new THREE.PerspectiveCamera(framing.fov, 1, framing.near, framing.far);
    framing.getWorldPosition(camera.position);
    framing.getWorldQuaternion(camera.quaternion);
    const { target, up } = framing.userData;
    camera.up.set(up[0], up[1], up[2]);
    this.camera = camera;
    this.target = new THREE.Vector3(target[0], target[1], target[2]);
    this.scene.add(camera);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 1.2));
    const light = new THREE.DirectionalLight(0xffffff, 1.8);
    light.position.set(0.3, 0.4, 1);
    camera.add(light);
    camera.add(light.target);
    light.target.position.set(0, 0, -1);
    this.orbit = new OrbitControls(camera, this.renderer.domElement);
    this.orbit.target.copy(this.target);
    this.orbit.update();
  }

  addLabels(root) {
    this.labelObjects = [];
    root.traverse((o) => {
      if (o.userData.landmark === undefined) return;
      const div = document.createElement('div');
      div.className = 'landmark';
      div.textContent = o.userData.landmark;
      const label = new CSS2DObject(div);
      label.center.set(0, 1);
      label.userData = { mesh: o.parent, vertex: o.userData.vertex };
      o.add(label);
      this.labelObjects.push(label);
    });
  }

  // The surface normal (world) at a landmark's vertex as the morph shows it now: the
  // base normal plus the targets' by their weights (glTF's targets are relative).
  normalAt(mesh, v, out) {
    const geometry = mesh.geometry;
    out.fromBufferAttribute(geometry.attributes.normal, v);
    const targets = geometry.morphAttributes.normal || [];
    const weights = mesh.morphTargetInfluences || [];
    for (let i = 0; i < targets.length; i++) {
      const w = weights[i];
      if (w) {
        out.x += w * targets[i].getX(v);
        out.y += w * targets[i].getY(v);
        out.z += w * targets[i].getZ(v);
      }
    }
    return out.transformDirection(mesh.matrixWorld);
  }

  // A label whose point faces away from the camera (more than a grazing look at the
  // outline) is on the far side: drawn faint.
  shadeLabels() {
    const n = new THREE.Vector3();
    const p = new THREE.Vector3();
    for (const label of this.labelObjects) {
      if (!label.visible) continue;
      label.getWorldPosition(p);
      this.normalAt(label.userData.mesh, label.userData.vertex, n);
      const facing = n.normalize().dot(p.sub(this.camera.position).negate().normalize()) > -0.25;
      label.element.classList.toggle('behind', !facing);
    }
  }

  setUpControls() {
    const slider = $('time');
    slider.max = String(this.span);
    slider.addEventListener('input', () => this.setT(Number(slider.value)));
    $('play').addEventListener('click', () => this.toggle());
    $('labels').addEventListener('change', () => this.refresh());
    const methods = this.info.methods;
    const select = $('method');
    if (methods.length > 1) {
      for (const m of ['all', ...methods]) {
        const option = document.createElement('option');
        option.value = m;
        option.textContent = m === 'all' ? 'side by side' : m;
        select.appendChild(option);
      }
      select.addEventListener('change', () => this.showMethod(select.value));
      select.hidden = false;
    }
    const ticks = $('stages');
    this.info.stages.forEach((s, i) => {
      const option = document.createElement('option');
      option.value = String(i);
      option.label = String(s.stage);
      ticks.appendChild(option);
      const tick = document.createElement('span');
      tick.textContent = String(s.stage);
      $('ticks').appendChild(tick);
    });
    $('notice').textContent = this.info.notice;
    $('notice').hidden = !this.info.notice;
    $('title').textContent = this.info.description || this.info.title;
    document.addEventListener('keydown', (e) => this.key(e));
  }

  key(e) {
    if (e.target.tagName === 'SELECT') return;
    const moves = {
      ArrowRight: STEP, ArrowUp: STEP, ArrowLeft: -STEP, ArrowDown: -STEP,
      PageUp: 0.25, PageDown: -0.25,
    };
    if (e.key === ' ') {
      this.toggle();
    } else if (e.key in moves) {
      this.pause();
      this.setT(this.T + moves[e.key] * (e.shiftKey ? 5 : 1));
    } else if (e.key === 'Home' || e.key === 'End') {
      this.pause();
      this.setT(e.key === 'Home' ? 0 : this.span);
    } else {
      return;
    }
    e.preventDefault();
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  play() {
    if (this.T >= this.span) this.setT(0);
    this.playing = true;
    this.last = performance.now();
    $('play').textContent = '⏸';
    $('play').setAttribute('aria-label', 'Pause');
  }

  pause() {
    this.playing = false;
    $('play').textContent = '▶';
    $('play').setAttribute('aria-label', 'Play');
  }

  showMethod(method) {
    this.shown = method;
    this.refresh();
  }

  // The animation at T: every pair's weights, landmarks and visibility from the file.
  setT(T) {
    this.T = Math.min(Math.max(T, 0), this.span);
    this.action.time = this.T * this.info.duration;
    this.mixer.update(0);
    $('time').value = String(this.T);
    const text = caption(this.info, this.T);
    $('caption').textContent = text;
    $('time').setAttribute('aria-valuetext', text);
    this.refresh();
  }

  refresh() {
    for (const g of this.groups) {
      const method = this.shown === 'all' || g.userData.method === this.shown;
      g.visible = method && g.scale.x > 0;
    }
    const on = $('labels').checked;
    for (const label of this.labelObjects) label.visible = on;
  }

  frame() {
    const now = performance.now();
    if (this.playing) {
      const T = this.T + (now - this.last) / 1000 / this.info.duration;
      if (T >= this.span) {
        if ($('loop').checked) this.setT(T - this.span);
        else {
          this.setT(this.span);
          this.pause();
        }
      } else this.setT(T);
    }
    this.last = now;
    this.orbit.update();
    this.renderer.render(this.scene, this.camera);
    this.shadeLabels();
    this.labels.render(this.scene, this.camera);
  }

  resize() {
    const w = this.view.clientWidth;
    const h = this.view.clientHeight;
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }
}

function fail(message) {
  $('caption').textContent = `This file could not be shown: ${message}`;
  window.player = { ready: false, error: String(message) };
}

const bytes = bytesOf($('model').textContent);
new GLTFLoader().parse(
  bytes.buffer,
  '',
  (gltf) => {
    try {
      const player = new Player(gltf);
      window.player = {
        ready: true,
        get T() { return player.T; },
        get playing() { return player.playing; },
        get span() { return player.span; },
        setT: (T) => player.setT(T),
        visible: () => player.groups.filter((g) => g.visible).map((g) => `${player.info.pairs[g.userData.pair]}:${g.userData.method}`),
        caption: () => document.getElementById('caption').textContent,
        size: () => [player.renderer.domElement.width, player.renderer.domElement.height],
      };
    } catch (e) {
      fail(e.message);
      throw e;
    }
  },
  (e) => fail(e.message || e),
);
