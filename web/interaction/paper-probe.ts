// What the tools ask of the scene, answered with three.js: the camera ray
// through a screen point, the projection of a world point, the topmost face
// under the cursor, and the vertices and edges that are visible (on top) for
// snapping. Screen points are CSS pixels relative to the canvas.
//
// Visibility is decided by raycasting, so it holds from any camera: a vertex
// (or an edge) is visible when a ray from the eye to a point just inside one
// of its faces, next to it, first hits that very face. Faces lie at their
// layer offsets as drawn (see ../render/paper-geometry.ts), so of two coplanar
// layers the upper one is hit first.
//
// Raycasts go through a BVH (three-mesh-bvh): visibility casts a few rays per
// vertex and edge, which would be a quarter of a second at 500 faces with
// three.js's linear raycast. The BVH is refitted lazily, only when a query
// comes after the positions moved.

import { BufferAttribute, Raycaster, Triangle, Vector2, Vector3, type Camera, type Mesh } from 'three';
import { acceleratedRaycast, MeshBVH } from 'three-mesh-bvh';
import type { ModelBuffers, PaperPose } from '../solver/protocol';
import { edgeFaces, faceLoops, layerOffsets } from '../render/paper-geometry';
import type { Ray } from '../tools/rotation-angle';
import type { ScreenGeometry, ScreenPoint, SnapEdge, SnapVertex } from '../tools/snapping';
import type { PickHit } from '../tools/tool';
import type { Vec3 } from '../tools/vec3';

/** What the probe looks at; PaperScene provides it, unit tests build one by hand. */
export interface ProbeSource {
  readonly camera: Camera;
  /** The sheet as drawn, triangle i of each mesh being entry i of `model.triangles`. */
  readonly sheetMeshes: readonly Mesh[];
  readonly current: ({ model: ModelBuffers } & PaperPose) | null;
  /** Changes whenever the positions, the model or the camera changed. */
  readonly viewVersion: number;
  /** Changes whenever the drawn sheet moved (positions or model), not with the camera. */
  readonly sheetVersion: number;
  /** The canvas size in CSS pixels. */
  viewSize(): { width: number; height: number };
}

/** The probe's source in the page: the scene (PaperScene) as drawn now, on `canvas`. */
export function probeSourceOf(scene: Omit<ProbeSource, 'viewSize'>, canvas: HTMLElement): ProbeSource {
  return {
    camera: scene.camera,
    sheetMeshes: scene.sheetMeshes,
    get current() {
      return scene.current;
    },
    get viewVersion() {
      return scene.viewVersion;
    },
    get sheetVersion() {
      return scene.sheetVersion;
    },
    // The fractional box, as pointer positions and `worldToCss` measure it:
    // clientWidth/clientHeight are rounded, and a canvas 470.64 px high
    // measured as 471 put a line's snapped end 0.2 px off where it was drawn.
    viewSize: () => {
      const box = canvas.getBoundingClientRect();
      return { width: box.width, height: box.height };
    },
  };
}

/** How far into a face, from its vertex or edge towards its centre, visibility is tested (share of the way). */
const insetShare = 0.05;

// Scratch objects: no allocation per event.
const ndc = new Vector2();
const v = new Vector3();
const triangle = new Triangle();
const weights = new Vector3();

export class PaperProbe {
  private readonly raycaster = new Raycaster();
  private cached: { version: number; model: ModelBuffers; geometry: ScreenGeometry } | null = null;
  /** What the BVH was built or refitted for. */
  private bvhFor: { position: BufferAttribute; sheetVersion: number } | null = null;

  constructor(private readonly source: ProbeSource) {
    // Only the nearest hit is ever used.
    this.raycaster.firstHitOnly = true;
    for (const mesh of source.sheetMeshes) mesh.raycast = acceleratedRaycast;
  }

  ray(screen: ScreenPoint): Ray {
    this.aim(screen);
    const { origin, direction } = this.raycaster.ray;
    return { origin: [origin.x, origin.y, origin.z], direction: [direction.x, direction.y, direction.z] };
  }

  project(world: Vec3): ScreenPoint {
    const { width, height } = this.source.viewSize();
    v.set(world[0], world[1], world[2]).project(this.source.camera);
    return { x: ((v.x + 1) / 2) * width, y: ((1 - v.y) / 2) * height };
  }

  /** The camera's forward direction, unit, world space. */
  viewDirection(): Vec3 {
    this.source.camera.getWorldDirection(v);
    return [v.x, v.y, v.z];
  }

  /** The topmost face under the screen point, with the world and crease-pattern points hit. */
  pick(screen: ScreenPoint): PickHit | null {
    const current = this.source.current;
    if (!current) return null;
    this.aim(screen);
    const hit = this.raycaster.intersectObjects(this.source.sheetMeshes as Mesh[], false)[0];
    if (!hit || hit.faceIndex === undefined || hit.faceIndex === null) return null;
    const { model } = current;
    const t = hit.faceIndex;
    const face = model.triangles[t * 4 + 3]!;
    // Faces are rigid, so the hit keeps its barycentric weights in the flat crease pattern.
    const drawn = (this.source.sheetMeshes[0]!.geometry.getAttribute('position').array as Float32Array);
    triangle.a.fromArray(drawn, t * 9);
    triangle.b.fromArray(drawn, t * 9 + 3);
    triangle.c.fromArray(drawn, t * 9 + 6);
    triangle.getBarycoord(hit.point, weights);
    const cp = model.creasePatternPositions;
    const [a, b, c] = [model.triangles[t * 4]!, model.triangles[t * 4 + 1]!, model.triangles[t * 4 + 2]!];
    const creasePattern: [number, number] = [
      weights.x * cp[a * 2]! + weights.y * cp[b * 2]! + weights.z * cp[c * 2]!,
      weights.x * cp[a * 2 + 1]! + weights.y * cp[b * 2 + 1]! + weights.z * cp[c * 2 + 1]!,
    ];
    return { face, world: [hit.point.x, hit.point.y, hit.point.z], creasePattern };
  }

  /** The topmost vertices and edges, projected; cached until something on screen moves. */
  visibleGeometry(): ScreenGeometry {
    const current = this.source.current;
    if (!current) return { vertices: [], edges: [] };
    const version = this.source.viewVersion;
    if (this.cached && this.cached.version === version && this.cached.model === current.model) return this.cached.geometry;
    const geometry = this.computeVisible(current.model, current);
    this.cached = { version, model: current.model, geometry };
    return geometry;
  }

  /** The world positions of an edge's first and second vertex (as the solver numbers them). */
  edgeEndpoints(edge: number): readonly [Vec3, Vec3] | null {
    const current = this.source.current;
    if (!current || edge < 0 || edge >= current.model.edgeCount) return null;
    const { model, positions } = current;
    const at = (vertex: number): Vec3 => [positions[vertex * 3]!, positions[vertex * 3 + 1]!, positions[vertex * 3 + 2]!];
    return [at(model.edges[edge * 3]!), at(model.edges[edge * 3 + 1]!)];
  }

  /** Builds the BVH for a new sheet geometry, or refits it to moved positions. */
  private updateBvh(): void {
    const geometry = this.source.sheetMeshes[0]?.geometry;
    const position = geometry?.getAttribute('position') as BufferAttribute | undefined;
    if (!geometry || !position) return;
    const version = this.source.sheetVersion;
    if (this.bvhFor?.position === position && geometry.boundsTree) {
      if (this.bvhFor.sheetVersion !== version) geometry.boundsTree.refit();
    } else {
      // Indirect: the BVH keeps its own triangle order, so faceIndex still names triangle i of `model.triangles`.
      geometry.boundsTree = new MeshBVH(geometry, { indirect: true });
    }
    this.bvhFor = { position, sheetVersion: version };
  }

  private aim(screen: ScreenPoint): void {
    this.updateBvh();
    const { width, height } = this.source.viewSize();
    ndc.set((screen.x / width) * 2 - 1, 1 - (screen.y / height) * 2);
    this.raycaster.setFromCamera(ndc, this.source.camera);
  }

  /** The face first hit on the way from the eye to (the screen point of) a world point, or −1. */
  private firstFaceToward(model: ModelBuffers, point: Vec3): number {
    this.aim(this.project(point));
    const hit = this.raycaster.intersectObjects(this.source.sheetMeshes as Mesh[], false)[0];
    return hit?.faceIndex !== undefined && hit.faceIndex !== null ? model.triangles[hit.faceIndex * 4 + 3]! : -1;
  }

  private computeVisible(model: ModelBuffers, { positions, faceNormals }: PaperPose): ScreenGeometry {
    const loops = faceLoops(model.faceVertices);
    const offsets = layerOffsets(model, faceNormals);
    const drawnAt = (vertex: number, face: number): Vec3 => [
      positions[vertex * 3]! + offsets[face * 3]!,
      positions[vertex * 3 + 1]! + offsets[face * 3 + 1]!,
      positions[vertex * 3 + 2]! + offsets[face * 3 + 2]!,
    ];
    const centroids = loops.map((loop, face) => {
      const c: [number, number, number] = [0, 0, 0];
      for (const vertex of loop) {
        const p = drawnAt(vertex, face);
        for (let k = 0; k < 3; k++) c[k]! += p[k]! / loop.length;
      }
      return c;
    });
    const inset = (p: Vec3, face: number): Vec3 => {
      const c = centroids[face]!;
      return [p[0] + (c[0] - p[0]) * insetShare, p[1] + (c[1] - p[1]) * insetShare, p[2] + (c[2] - p[2]) * insetShare];
    };
    const cp = model.creasePatternPositions;
    const cpOf = (vertex: number): readonly [number, number] => [cp[vertex * 2]!, cp[vertex * 2 + 1]!];
    // Seen where they are drawn, snapped where they are: a fold line that snaps to a
    // vertex must pass through the vertex itself, not its layer's drawing offset.
    const at = (vertex: number): Vec3 => [positions[vertex * 3]!, positions[vertex * 3 + 1]!, positions[vertex * 3 + 2]!];

    // Vertices: visible on the first of their faces that is seen next to them.
    const facesOfVertex: number[][] = Array.from({ length: model.vertexCount }, () => []);
    loops.forEach((loop, face) => loop.forEach((vertex) => facesOfVertex[vertex]!.push(face)));
    const vertices: SnapVertex[] = [];
    for (let vertex = 0; vertex < model.vertexCount; vertex++) {
      for (const face of facesOfVertex[vertex]!) {
        if (this.firstFaceToward(model, inset(drawnAt(vertex, face), face)) !== face) continue;
        vertices.push({ id: vertex, screen: this.project(at(vertex)), creasePattern: cpOf(vertex) });
        break;
      }
    }

    // Edges: visible when one of their faces is seen next to their midpoint.
    const facesOfEdge = edgeFaces(model);
    const edges: SnapEdge[] = [];
    for (let edge = 0; edge < model.edgeCount; edge++) {
      const [a, b] = [model.edges[edge * 3]!, model.edges[edge * 3 + 1]!];
      for (const face of [facesOfEdge[edge * 2]!, facesOfEdge[edge * 2 + 1]!]) {
        if (face < 0) continue;
        const pa = drawnAt(a, face);
        const pb = drawnAt(b, face);
        const middle: Vec3 = [(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2];
        if (this.firstFaceToward(model, inset(middle, face)) !== face) continue;
        edges.push({
          id: edge,
          a: { vertex: a, screen: this.project(at(a)), creasePattern: cpOf(a), w: this.clipW(at(a)) },
          b: { vertex: b, screen: this.project(at(b)), creasePattern: cpOf(b), w: this.clipW(at(b)) },
        });
        break;
      }
    }
    return { vertices, edges };
  }

  /** Clip-space w: the depth along the view axis under perspective, 1 under an orthographic camera. */
  private clipW(world: Vec3): number {
    const camera = this.source.camera as Camera & { isPerspectiveCamera?: boolean };
    if (!camera.isPerspectiveCamera) return 1;
    v.set(world[0], world[1], world[2]).applyMatrix4(camera.matrixWorldInverse);
    return -v.z;
  }
}
