// The 3D view: renderer, camera, orbit/pan/zoom, fit, render on demand, and
// the projection helpers the tools (and the test hook) use.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

export type FrameListener = (time: number) => void;

export class Viewer {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly perspective: THREE.PerspectiveCamera;
  readonly orthographic = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 1e5);
  /** The camera in use: perspective, or orthographic (axis views for box selections). */
  camera: THREE.PerspectiveCamera | THREE.OrthographicCamera;
  readonly controls: OrbitControls;
  readonly canvas: HTMLCanvasElement;
  /** Called after each rendered frame (with the frame's rAF time). */
  private afterFrame: FrameListener[] = [];
  private pending = false;
  private continuous = 0;
  frames = 0;
  lastFrameMs = 0;
  /** Benchmark: gl.finish() after each render, timed (rasterisation that the render call only queued). */
  measureFinish = false;
  lastFinishMs = 0;
  private light = new THREE.DirectionalLight(0xffffff, 1.6);
  readonly bounds = new THREE.Box3(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));

  constructor(private container: HTMLElement, beforeControls: (canvas: HTMLCanvasElement) => void) {
    // ?aa=0|1 forces multisampling off/on; by default it is off on a software
    // rasteriser (SwiftShader: 4x MSAA costs several times the frame there).
    const aa = new URLSearchParams(location.search).get("aa");
    this.renderer = new THREE.WebGLRenderer({ antialias: aa === null ? !Viewer.softwareGL() : aa === "1" });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0x20242b);
    this.canvas = this.renderer.domElement;
    this.canvas.tabIndex = 0;
    container.appendChild(this.canvas);
    this.perspective = new THREE.PerspectiveCamera(35, 1, 0.01, 1e5);
    this.camera = this.perspective;
    this.camera.up.set(0, 0, 1);
    this.orthographic.up.set(0, 0, 1);
    this.camera.position.set(60, -90, 60);
    this.scene.add(this.perspective, this.orthographic);
    this.camera.add(this.light);
    this.light.position.set(0.4, 0.6, 1);
    this.scene.add(new THREE.HemisphereLight(0xdde6ff, 0x403830, 1.1));
    // The tools' pointer listeners go first so they can claim a press before the orbit does.
    beforeControls(this.canvas);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener("change", () => this.requestRender());
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** True when WebGL runs on a software rasteriser (SwiftShader, llvmpipe). */
  static softwareGL(): boolean {
    try {
      const gl = document.createElement("canvas").getContext("webgl2");
      if (!gl) return false;
      const ext = gl.getExtension("WEBGL_debug_renderer_info");
      const r = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      gl.getExtension("WEBGL_lose_context")?.loseContext();
      return /swiftshader|llvmpipe|software/i.test(r);
    } catch { return false; }
  }

  resize(): void {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, true);
    this.perspective.aspect = w / h;
    this.perspective.updateProjectionMatrix();
    this.updateOrthoFrustum();
    this.requestRender();
  }

  /** The orthographic frustum matching the perspective one at the target's distance. */
  private updateOrthoFrustum(): void {
    const o = this.orthographic, p = this.perspective;
    const d = this.camera.position.distanceTo(this.controls?.target ?? new THREE.Vector3());
    const hh = Math.max(1e-6, d * Math.tan(THREE.MathUtils.degToRad(p.fov) / 2));
    o.top = hh; o.bottom = -hh; o.left = -hh * p.aspect; o.right = hh * p.aspect;
    o.near = p.near; o.far = p.far;
    o.updateProjectionMatrix();
  }

  get isOrtho(): boolean { return this.camera === this.orthographic; }

  /** Switches between perspective and orthographic, keeping the view. */
  setOrtho(on: boolean): void {
    if (on === this.isOrtho) return;
    const from = this.camera, to = on ? this.orthographic : this.perspective;
    if (on) { this.camera = to; this.orthographic.zoom = 1; to.position.copy(from.position); to.quaternion.copy(from.quaternion); to.up.copy(from.up); this.updateOrthoFrustum(); }
    else {
      // Keep the apparent size: move the perspective camera to the distance the zoom implies.
      const t = this.controls.target, dir = from.position.clone().sub(t);
      to.position.copy(t).addScaledVector(dir, 1 / this.orthographic.zoom);
      to.quaternion.copy(from.quaternion); to.up.copy(from.up);
      this.camera = to;
    }
    to.add(this.light);
    to.updateProjectionMatrix();
    this.controls.object = to;
    this.controls.update();
    this.requestRender();
  }

  get width(): number { return this.canvas.clientWidth; }
  get height(): number { return this.canvas.clientHeight; }

  requestRender(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Render every frame while n > 0 (orbit benchmark, flights). */
  setContinuous(on: boolean): void {
    this.continuous += on ? 1 : -1;
    if (this.continuous > 0) this.requestRender();
  }

  onAfterFrame(f: FrameListener): () => void {
    this.afterFrame.push(f);
    return () => { this.afterFrame = this.afterFrame.filter((g) => g !== f); };
  }

  /** Resolves at the frame after the next one is rendered (the new content is then on screen). */
  nextFrame(): Promise<number> {
    return new Promise((resolve) => {
      const off = this.onAfterFrame(() => { off(); requestAnimationFrame((t) => resolve(t)); });
      this.requestRender();
    });
  }

  private frame(t: number): void {
    this.pending = false;
    const t0 = performance.now();
    this.renderer.render(this.scene, this.camera);
    this.lastFrameMs = performance.now() - t0;
    if (this.measureFinish) {
      const t1 = performance.now();
      this.renderer.getContext().finish();
      this.lastFinishMs = performance.now() - t1;
    }
    this.frames++;
    for (const f of [...this.afterFrame]) f(t);
    if (this.continuous > 0) this.requestRender();
  }

  /** Fits the camera to a box, keeping the view direction. */
  fit(box: THREE.Box3 = this.bounds): void {
    if (box.isEmpty()) return;
    const c = box.getCenter(new THREE.Vector3());
    const r = Math.max(1e-6, box.getSize(new THREE.Vector3()).length() / 2);
    const dir = this.camera.position.clone().sub(this.controls.target).normalize();
    if (!isFinite(dir.x) || dir.lengthSq() === 0) dir.set(0.5, -0.7, 0.5).normalize();
    const p = this.perspective;
    const fov = THREE.MathUtils.degToRad(p.fov);
    const d = r / Math.sin(Math.min(fov, fov * p.aspect) / 2);
    this.controls.target.copy(c);
    this.camera.position.copy(c).addScaledVector(dir, d);
    p.near = d / 100; p.far = d * 100;
    p.updateProjectionMatrix();
    this.orthographic.zoom = 1;
    this.updateOrthoFrustum();
    this.controls.update();
    this.requestRender();
  }

  /** Looks along an axis ("+x" looks from +x towards the centre). */
  viewAlong(axis: string): void {
    const c = this.controls.target;
    const d = this.camera.position.distanceTo(c);
    const v = new THREE.Vector3();
    const i = "xyz".indexOf(axis[1]);
    v.setComponent(i, axis[0] === "-" ? -1 : 1);
    this.camera.up.set(0, 0, 1);
    if (i === 2) this.camera.up.set(0, 1, 0);
    this.camera.position.copy(c).addScaledVector(v, d);
    this.camera.lookAt(c);
    this.controls.update();
    this.camera.up.set(0, 0, 1);
    this.requestRender();
  }

  /** Flies the camera's target to a point, at distance d (animated over ~0.4 s). */
  flyTo(p: THREE.Vector3, d: number): Promise<void> {
    const startT = this.controls.target.clone(), startP = this.camera.position.clone();
    const dir = startP.clone().sub(startT).normalize();
    const endP = p.clone().addScaledVector(dir, d);
    const t0 = performance.now();
    this.setContinuous(true);
    return new Promise((resolve) => {
      const off = this.onAfterFrame(() => {
        const s = Math.min(1, (performance.now() - t0) / 400);
        const e = s * s * (3 - 2 * s);
        this.controls.target.lerpVectors(startT, p, e);
        this.camera.position.lerpVectors(startP, endP, e);
        this.camera.updateMatrixWorld();
        if (s >= 1) { off(); this.setContinuous(false); this.controls.update(); resolve(); }
      });
    });
  }

  /** CSS pixel position of a world point in the canvas (y down), and its NDC depth. */
  project(p: THREE.Vector3 | [number, number, number]): { x: number; y: number; z: number } {
    const v = Array.isArray(p) ? new THREE.Vector3(...p) : p.clone();
    v.project(this.camera);
    return { x: (v.x + 1) / 2 * this.width, y: (1 - v.y) / 2 * this.height, z: v.z };
  }

  /** NDC of a pointer event. */
  ndc(ev: { clientX: number; clientY: number }): THREE.Vector2 {
    const r = this.canvas.getBoundingClientRect();
    return new THREE.Vector2((ev.clientX - r.left) / r.width * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
  }

  /** Canvas-relative CSS pixels of a pointer event. */
  local(ev: { clientX: number; clientY: number }): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    return { x: ev.clientX - r.left, y: ev.clientY - r.top };
  }

  ray(ev: { clientX: number; clientY: number }): THREE.Raycaster {
    const rc = new THREE.Raycaster();
    this.camera.updateMatrixWorld();
    rc.setFromCamera(this.ndc(ev), this.camera);
    return rc;
  }

  /** The point where the pointer's ray meets the plane through p facing the camera. */
  viewPlanePoint(ev: { clientX: number; clientY: number }, through: THREE.Vector3): THREE.Vector3 | null {
    this.camera.updateMatrixWorld();
    const n = this.camera.getWorldDirection(new THREE.Vector3());
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(n, through);
    return this.ray(ev).ray.intersectPlane(plane, new THREE.Vector3());
  }

  /** Camera state for the test hook: position, basis, fov, canvas size. */
  cameraState() {
    this.camera.updateMatrixWorld();
    const e = this.camera.matrixWorld.elements;
    return {
      position: this.camera.position.toArray(), target: this.controls.target.toArray(),
      right: [e[0], e[1], e[2]], up: [e[4], e[5], e[6]], forward: [-e[8], -e[9], -e[10]],
      ortho: this.isOrtho, fov: this.perspective.fov, aspect: this.perspective.aspect, width: this.width, height: this.height,
      orthoHeight: (this.orthographic.top - this.orthographic.bottom) / this.orthographic.zoom,
      viewProjection: this.camera.projectionMatrix.clone().multiply(this.camera.matrixWorldInverse).toArray(),
    };
  }
}
