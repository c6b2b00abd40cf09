// What a fold pressed under the cursor would turn, drawn in the scene before
// the press: the faces that would move, tinted (seen through the layers
// above them), and the line they would turn about.

import { BufferGeometry, Color, DoubleSide, Float32BufferAttribute, Group, Mesh, MeshBasicMaterial } from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import type { ModelBuffers } from '../solver/protocol';
import type { FoldHover } from '../tools/tool';

// The hinge line's colour: it shows on every paper colour, front and back.
const hoverColor = new Color('#e0a000');

export class FoldHoverView {
  readonly object = new Group();
  private readonly faces: Mesh;
  private readonly line: Line2;
  private readonly lineMaterial = new LineMaterial({ color: 0xe0a000, linewidth: 3, depthTest: false, transparent: true, opacity: 0.9 });

  constructor() {
    const material = new MeshBasicMaterial({ color: hoverColor, transparent: true, opacity: 0.3, side: DoubleSide, depthTest: false, depthWrite: false });
    this.faces = new Mesh(new BufferGeometry(), material);
    this.faces.renderOrder = 2;
    this.line = new Line2(new LineGeometry(), this.lineMaterial);
    this.line.renderOrder = 3;
    for (const part of [this.faces, this.line]) part.frustumCulled = false;
    this.object.add(this.faces, this.line);
    this.object.visible = false;
  }

  /** The canvas size in device pixels, for the line's width. */
  setResolution(width: number, height: number): void {
    this.lineMaterial.resolution.set(width, height);
  }

  /** Shows a hover over the paper as drawn now (`positions`: xyz per vertex), or hides it. */
  show(hover: FoldHover | null, model: ModelBuffers | null, positions: Float32Array): void {
    this.object.visible = hover !== null && model !== null;
    if (!hover || !model) return;
    const moving = new Set(hover.faces);
    const points: number[] = [];
    const { triangles } = model;
    for (let t = 0; t < triangles.length; t += 4) {
      if (!moving.has(triangles[t + 3]!)) continue;
      for (let k = 0; k < 3; k++) {
        const v = triangles[t + k]!;
        points.push(positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!);
      }
    }
    this.faces.geometry.dispose();
    this.faces.geometry = new BufferGeometry();
    this.faces.geometry.setAttribute('position', new Float32BufferAttribute(points, 3));
    const [a, b] = hover.line;
    (this.line.geometry as LineGeometry).setPositions([...a, ...b]);
    this.line.computeLineDistances();
  }
}
