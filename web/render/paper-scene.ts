// The three.js scene: the sheet, its creases, light, shadow, camera and the
// view controls. It draws only when something changed (render on demand).
//
// View controls keep the left button and one-finger touch for the folding
// tools: right-drag orbits, middle-drag or Shift+right-drag pans, the wheel
// zooms; two fingers orbit and pinch-zoom. A left-drag that no tool takes
// (the Fold tool off the paper) orbits too: the page stops the events a tool
// takes before they reach the controls.

import { timed } from '../main-thread-meter';
import {
  BackSide,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  FrontSide,
  HemisphereLight,
  LineSegments,
  Mesh,
  MeshStandardMaterial,
  MOUSE,
  Object3D,
  PCFShadowMap,
  PerspectiveCamera,
  PlaneGeometry,
  Scene,
  ShadowMaterial,
  SRGBColorSpace,
  TOUCH,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { drawnKind, type ModelBuffers, type PaperPose } from '../solver/protocol';
import { backColorHex } from '../paper-colors';
import { ndcToCss, topViewDistance } from './camera-view';
import { createCreaseMaterial } from './crease-material';
import { bounds, creaseSegments, edgeFaces, layerOffsets, sheetTriangles } from './paper-geometry';

const fieldOfViewDegrees = 40;
/** The middle of the unfolded sheet, which the start view looks at. */
const sheetCentre = new Vector3(0.5, 0.5, 0);
/** Between the lowest point of the paper and the table under it (sheet units). */
const tableGap = 0.03;

/** Where the key light sits relative to the middle of the paper. */
const keyLightOffset = new Vector3(-0.6, 0.9, 1.9);

/** How long the camera takes to go round the model when it is turned over (ms). */
const turnDurationMs = 600;

// Scratch objects: no allocation per call.
const scratch = new Vector3();

/** Where the camera is and looks. (Its up stays +y: OrbitControls orbits about that.) */
interface CameraPose {
  position: Vector3;
  target: Vector3;
}

export interface PaperSceneEvents {
  /** Once, when a frame with the paper on it has been drawn. */
  onFirstPaperFrame?: () => void;
  /** Before each frame is drawn (overlays that follow the camera update here). */
  onBeforeRender?: () => void;
}

export class PaperScene {
  readonly renderer: WebGLRenderer;
  readonly camera = new PerspectiveCamera(fieldOfViewDegrees, 1, 0.05, 50);
  readonly controls: OrbitControls;
  private readonly scene = new Scene();
  private readonly sheetGeometry = new BufferGeometry();
  private readonly creaseGeometry = new BufferGeometry();
  private readonly frontMaterial = new MeshStandardMaterial({
    side: FrontSide,
    roughness: 0.92,
    metalness: 0,
    // Push faces a hair back so the crease lines drawn on them win the depth test;
    // far less than the layer gap, so a face still hides the creases beneath it.
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  });
  private readonly backMaterial = new MeshStandardMaterial({
    side: BackSide,
    color: new Color(backColorHex),
    roughness: 0.92,
    metalness: 0,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  });
  private readonly table: Mesh;
  private readonly keyLight = new DirectionalLight(0xffffff, 2.2);
  /** The sheet as drawn (front and back): what picking raycasts against. Triangle i is `model.triangles` entry i. */
  readonly sheetMeshes: readonly Mesh[];
  /** Changes whenever what is on screen moved: new positions, a new model, or the camera. Caches key on it. */
  viewVersion = 0;
  /** Changes whenever the sheet moved (new positions or model), not with the camera: the picking BVH keys on it. */
  sheetVersion = 0;
  /** Frames drawn with new positions on them: how many solver updates reached the screen (the bench reads it). */
  positionFramesDrawn = 0;
  private positionsChanged = false;
  private model: ModelBuffers | null = null;
  private drawnPose: PaperPose = { positions: new Float32Array(0), faceNormals: new Float32Array(0) };
  private animation: { cancel: () => void; done: Promise<void> } | null = null;
  private facesOfEdge: Int32Array = new Int32Array(0);
  private frameRequested = false;
  private firstPaperFrameSeen = false;
  private readonly resizeObserver: ResizeObserver;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly events: PaperSceneEvents = {},
  ) {
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: false });
    this.renderer.outputColorSpace = SRGBColorSpace;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = PCFShadowMap;
    this.renderer.setClearColor(new Color('#e9e4da'));

    this.camera.up.set(0, 1, 0);

    // Soft light: a bright sky over a warm floor, plus one key light from the
    // upper left that casts the gentle shadow.
    this.scene.add(new HemisphereLight(0xffffff, 0xb9ae9c, 1.6));
    this.keyLight.target.position.copy(sheetCentre);
    this.keyLight.position.copy(sheetCentre).add(keyLightOffset);
    this.keyLight.castShadow = true;
    this.keyLight.shadow.mapSize.set(1024, 1024);
    this.keyLight.shadow.radius = 6;
    this.keyLight.shadow.bias = -0.0005;
    this.scene.add(this.keyLight, this.keyLight.target);

    this.table = new Mesh(new PlaneGeometry(40, 40), new ShadowMaterial({ opacity: 0.18 }));
    this.table.receiveShadow = true;
    this.scene.add(this.table);

    const front = new Mesh(this.sheetGeometry, this.frontMaterial);
    const back = new Mesh(this.sheetGeometry, this.backMaterial);
    for (const mesh of [front, back]) {
      mesh.castShadow = true;
      mesh.frustumCulled = false; // bounds change every frame while the paper moves
      this.scene.add(mesh);
    }
    this.sheetMeshes = [front, back];
    const creases = new LineSegments(this.creaseGeometry, createCreaseMaterial());
    creases.frustumCulled = false;
    creases.renderOrder = 1;
    this.scene.add(creases);

    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.mouseButtons = { LEFT: MOUSE.ROTATE, MIDDLE: MOUSE.PAN, RIGHT: MOUSE.ROTATE };
    this.controls.touches = { ONE: null, TWO: TOUCH.DOLLY_ROTATE };
    this.controls.enableDamping = false; // damping needs a render loop; we render on demand
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => {
      this.viewVersion++;
      this.requestRender();
    });

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(canvas);
    this.resize();
    this.resetView();
  }

  /** Compiles the shaders now, while the solver is still loading, rather than at the first frame. */
  warmUp(): void {
    this.renderer.compile(this.scene, this.camera);
  }

  /** Colour of the front of the paper ('#rrggbb'). */
  setFrontColor(hex: string): void {
    this.frontMaterial.color.set(hex);
    this.requestRender();
  }

  /** The model drawn now, and the pose (positions without layer offsets, and their face normals) it is drawn at. */
  get current(): ({ model: ModelBuffers } & PaperPose) | null {
    return this.model ? { model: this.model, ...this.drawnPose } : null;
  }

  /** Adds an overlay object (the rotation disc) to the scene. */
  add(object: Object3D): void {
    this.scene.add(object);
    this.requestRender();
  }

  /** A new model: topology, crease kinds and layers may all have changed. */
  setModel(model: ModelBuffers): void {
    this.model = model;
    this.facesOfEdge = edgeFaces(model);
    const kinds = new Float32Array(model.edges.length / 3 * 2);
    for (let e = 0; e < model.edges.length / 3; e++) kinds[e * 2] = kinds[e * 2 + 1] = drawnKind(model, e);
    this.creaseGeometry.setAttribute('kind', new BufferAttribute(kinds, 1));
    this.setPositions(model, true);
  }

  /** New positions (with their face normals) for the current topology, as the solver relaxes. */
  setPositions({ positions, faceNormals }: PaperPose, topologyChanged = false): void {
    const model = this.model;
    if (!model) return;
    this.drawnPose = { positions, faceNormals };
    this.viewVersion++;
    this.sheetVersion++;
    this.positionsChanged = true;

    const sheetPosition = this.sheetGeometry.getAttribute('position') as BufferAttribute | undefined;
    const sheetNormal = this.sheetGeometry.getAttribute('normal') as BufferAttribute | undefined;
    const sheet = sheetTriangles(
      model,
      this.drawnPose,
      sheetPosition && sheetNormal && !topologyChanged
        ? { position: sheetPosition.array as Float32Array, normal: sheetNormal.array as Float32Array }
        : undefined,
    );
    updateAttribute(this.sheetGeometry, 'position', sheet.position, 3);
    updateAttribute(this.sheetGeometry, 'normal', sheet.normal, 3);
    // three.js computes the bounds a raycast tests first only when they are missing.
    this.sheetGeometry.boundingSphere = null;
    this.sheetGeometry.boundingBox = null;

    const offsets = layerOffsets(model, faceNormals);
    const creasePosition = this.creaseGeometry.getAttribute('position') as BufferAttribute | undefined;
    const creaseDistance = this.creaseGeometry.getAttribute('lineDistance') as BufferAttribute | undefined;
    const lines = creaseSegments(
      model,
      this.facesOfEdge,
      positions,
      offsets,
      creasePosition && creaseDistance && !topologyChanged
        ? { position: creasePosition.array as Float32Array, lineDistance: creaseDistance.array as Float32Array }
        : undefined,
    );
    updateAttribute(this.creaseGeometry, 'position', lines.position, 3);
    updateAttribute(this.creaseGeometry, 'lineDistance', lines.lineDistance, 1);

    this.fitTableAndShadow(positions);
    this.requestRender();
  }

  /**
   * Turns the model over as diagrams do, seen: the camera goes half a turn
   * round the vertical line through `centre` (animated unless the user
   * prefers reduced motion), then `swap` puts the model turned over in its
   * place (the solver turns it about the same line), and the camera comes
   * back in the same frame: the model turned over, seen from where the
   * camera was, is what the camera saw from behind.
   */
  async turnOver(centre: readonly [number, number, number], swap: () => Promise<unknown>): Promise<void> {
    const from = this.pose();
    const axis = new Vector3(0, 1, 0);
    const pivot = new Vector3(centre[0], centre[1], centre[2]);
    const at = (angle: number, point: Vector3) => point.clone().sub(pivot).applyAxisAngle(axis, angle).add(pivot);
    await this.animate((t) => {
      this.controls.target.copy(at(Math.PI * t, from.target));
      this.camera.position.copy(at(Math.PI * t, from.position));
    }).done;
    try {
      await swap();
    } finally {
      this.controls.target.copy(from.target);
      this.camera.position.copy(from.position);
      this.camera.lookAt(this.controls.target);
      this.controls.update();
      this.viewVersion++;
      this.requestRender();
    }
  }

  /** Resolves once no camera animation is running. */
  async viewSettled(): Promise<void> {
    while (this.animation) await this.animation.done;
  }

  get viewAnimating(): boolean {
    return this.animation !== null;
  }

  /** Back to the start view: from above, the whole sheet in view. */
  resetView(): void {
    this.animation?.cancel();
    const distance = topViewDistance(this.camera.fov, this.camera.aspect);
    this.controls.target.copy(sheetCentre);
    this.camera.position.set(sheetCentre.x, sheetCentre.y, sheetCentre.z + distance);
    this.camera.up.set(0, 1, 0);
    this.camera.lookAt(sheetCentre);
    this.controls.update();
    this.requestRender();
  }

  /** Larger for points nearer the camera: how `screenOf` picks the layer seen first. */
  nearness(point: readonly [number, number, number]): number {
    return -scratch.set(point[0], point[1], point[2]).distanceTo(this.camera.position);
  }

  /** CSS-pixel position in the page of a world point. */
  worldToCss(point: readonly [number, number, number]): [number, number] {
    scratch.set(point[0], point[1], point[2]).project(this.camera);
    return ndcToCss(scratch.x, scratch.y, this.canvas.getBoundingClientRect());
  }

  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => timed(() => this.drawFrame()));
  }

  private drawFrame(): void {
    this.frameRequested = false;
    this.events.onBeforeRender?.();
    this.renderer.render(this.scene, this.camera);
    if (this.positionsChanged) this.positionFramesDrawn++;
    this.positionsChanged = false;
    if (!this.firstPaperFrameSeen && this.model) {
      this.firstPaperFrameSeen = true;
      this.events.onFirstPaperFrame?.();
    }
  }

  /**
   * The benchmark's baseline: draws the scene on every animation frame for
   * `ms`, with nothing else going on, and returns the frames per second
   * reached (what this machine's WebGL can show at best).
   */
  async renderRate(ms: number): Promise<number> {
    const start = performance.now();
    let frames = 0;
    while (performance.now() - start < ms) {
      await new Promise((resolve) => requestAnimationFrame(resolve));
      this.renderer.render(this.scene, this.camera);
      frames++;
    }
    return (frames * 1000) / (performance.now() - start);
  }

  /**
   * The view as an image: rendered now and read back in the same task, while
   * the drawing buffer still holds the frame (it is not preserved after).
   */
  toImage(type = 'image/png'): Promise<Blob> {
    this.events.onBeforeRender?.();
    this.renderer.render(this.scene, this.camera);
    return new Promise((resolve, reject) =>
      this.canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the view could not be read back'))), type),
    );
  }

  /** What the renderer holds and drew last (the soak test watches these stay flat). */
  renderInfo(): { geometries: number; textures: number; programs: number; calls: number; triangles: number } {
    const info = this.renderer.info;
    return {
      geometries: info.memory.geometries,
      textures: info.memory.textures,
      programs: info.programs?.length ?? 0,
      calls: info.render.calls,
      triangles: info.render.triangles,
    };
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.sheetGeometry.dispose();
    this.creaseGeometry.dispose();
    this.renderer.dispose();
  }

  private pose(): CameraPose {
    return { position: this.camera.position.clone(), target: this.controls.target.clone() };
  }

  /** Runs a camera motion over `turnDurationMs` (at once with reduced motion): `place(t)` for t from 0 to 1, eased. */
  private animate(place: (t: number) => void): { cancel: () => void; done: Promise<void> } {
    this.animation?.cancel();
    const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
    const start = performance.now();
    let frame = 0;
    let finish: () => void = () => {};
    const done = new Promise<void>((resolve) => (finish = resolve));
    const animation = {
      cancel: () => {
        cancelAnimationFrame(frame);
        if (this.animation === animation) this.animation = null;
        finish();
      },
      done,
    };
    this.animation = animation;
    const step = (): void => {
      const t = reduced ? 1 : Math.min(1, (performance.now() - start) / turnDurationMs);
      place(t * t * (3 - 2 * t));
      this.camera.lookAt(this.controls.target);
      this.controls.update();
      this.viewVersion++;
      this.requestRender();
      if (t < 1) frame = requestAnimationFrame(step);
      else animation.cancel();
    };
    step();
    return animation;
  }

  private resize(): void {
    const width = this.canvas.clientWidth;
    const height = this.canvas.clientHeight;
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    // The aspect of the box as pointer events and `worldToCss` measure it
    // (clientHeight is rounded): otherwise the view is stretched a hair on
    // screen, and a line snapped to halve an angle there misses it on paper.
    const box = this.canvas.getBoundingClientRect();
    this.camera.aspect = box.width > 0 && box.height > 0 ? box.width / box.height : width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** Keeps the table just under the paper and the shadow camera around it. */
  private fitTableAndShadow(positions: Float32Array): void {
    const [minX, minY, minZ, maxX, maxY, maxZ] = bounds(positions);
    this.table.position.set(0.5, 0.5, minZ - tableGap);
    const radius = Math.max(maxX - minX, maxY - minY, maxZ - minZ, 1) * 1.5;
    const shadow = this.keyLight.shadow.camera;
    shadow.left = -radius;
    shadow.right = radius;
    shadow.top = radius;
    shadow.bottom = -radius;
    shadow.near = 0.01;
    shadow.far = 10;
    shadow.updateProjectionMatrix();
    this.keyLight.target.position.set((minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2);
    this.keyLight.position.copy(this.keyLight.target.position).add(keyLightOffset);
  }
}

/** Replaces an attribute when its size changed, otherwise marks it for upload. */
function updateAttribute(geometry: BufferGeometry, name: string, array: Float32Array, itemSize: number): void {
  const current = geometry.getAttribute(name) as BufferAttribute | undefined;
  if (current && current.array === array) {
    current.needsUpdate = true;
  } else {
    geometry.setAttribute(name, new BufferAttribute(array, itemSize));
  }
}
