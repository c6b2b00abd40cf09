// The crease-pattern view: the unfolded sheet beside the 3D view, every crease
// in diagram style (valley dashed, mountain dash-dot, creased-only faint),
// following the fold while it is made, and the fold line being drawn shown on
// every layer it will cut. SVG, so it scales crisply and styles in CSS.

import { DrawnKind, drawnKind, EdgeKind, type ModelBuffers, type PaperPose } from '../solver/protocol';
import { creaseKindsFromPositions } from '../render/crease-kinds';
import { edgeFaces } from '../render/paper-geometry';

const svgNs = 'http://www.w3.org/2000/svg';
/** Sheet units to SVG user units: the sheet is 100 × 100, y up as in the crease pattern. */
const unit = 100;

const kindClass: Record<DrawnKind, string> = {
  [DrawnKind.boundary]: 'cp-boundary',
  [DrawnKind.flat]: 'cp-flat',
  [DrawnKind.mountain]: 'cp-mountain',
  [DrawnKind.valley]: 'cp-valley',
  [DrawnKind.valleyPrecrease]: 'cp-valley-precrease',
  [DrawnKind.mountainPrecrease]: 'cp-mountain-precrease',
};

function line(className: string, x0: number, y0: number, x1: number, y1: number): SVGLineElement {
  const element = document.createElementNS(svgNs, 'line');
  element.setAttribute('class', className);
  element.setAttribute('x1', String(x0 * unit));
  element.setAttribute('y1', String((1 - y0) * unit));
  element.setAttribute('x2', String(x1 * unit));
  element.setAttribute('y2', String((1 - y1) * unit));
  return element;
}

export class CreasePatternView {
  private readonly edgesGroup = document.createElementNS(svgNs, 'g');
  private readonly previewGroup = document.createElementNS(svgNs, 'g');
  private model: ModelBuffers | null = null;
  private facesOfEdge: Int32Array = new Int32Array(0);
  private lines: SVGLineElement[] = [];
  /** The kind each line shows: the solver's, or the last one the positions made clear. */
  private shown: Int8Array = new Int8Array(0);
  private pendingPose: PaperPose | null = null;
  private frame = 0;

  constructor(private readonly svg: SVGSVGElement) {
    svg.setAttribute('viewBox', `-3 -3 ${unit + 6} ${unit + 6}`);
    this.previewGroup.setAttribute('class', 'cp-preview');
    svg.append(this.edgesGroup, this.previewGroup);
  }

  get visible(): boolean {
    return this.svg.getClientRects().length > 0;
  }

  setModel(model: ModelBuffers): void {
    this.model = model;
    this.facesOfEdge = edgeFaces(model);
    const cp = model.creasePatternPositions;
    const edgeCount = model.edges.length / 3;
    this.shown = new Int8Array(edgeCount);
    this.lines = [];
    // Creases first, boundary last, so the outline is never dashed over.
    const order = Array.from({ length: edgeCount }, (_, e) => e).sort(
      (a, b) => Number(model.edges[a * 3 + 2] === EdgeKind.boundary) - Number(model.edges[b * 3 + 2] === EdgeKind.boundary),
    );
    const elements: SVGLineElement[] = new Array<SVGLineElement>(edgeCount);
    for (const e of order) {
      const [a, b] = [model.edges[e * 3]!, model.edges[e * 3 + 1]!];
      const kind = drawnKind(model, e);
      this.shown[e] = kind;
      elements[e] = line(kindClass[kind], cp[a * 2]!, cp[a * 2 + 1]!, cp[b * 2]!, cp[b * 2 + 1]!);
    }
    this.lines = elements;
    this.edgesGroup.replaceChildren(...order.map((e) => elements[e]!));
  }

  /** New positions: crease kinds follow the fold as it is made (at most once a frame). */
  setPositions(pose: PaperPose): void {
    this.pendingPose = pose;
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      const latest = this.pendingPose;
      this.pendingPose = null;
      if (latest && this.model && latest.positions.length === this.model.vertexCount * 3) this.followFold(latest);
    });
  }

  /** The fold line being drawn, as the crease-pattern segments it will make (stride 4); null clears it. */
  showPreview(segments: Float32Array | null): void {
    const lines: SVGLineElement[] = [];
    if (segments) {
      for (let i = 0; i + 3 < segments.length; i += 4) {
        lines.push(line('cp-preview-line', segments[i]!, segments[i + 1]!, segments[i + 2]!, segments[i + 3]!));
      }
    }
    this.previewGroup.replaceChildren(...lines);
  }

  /** The number of preview segments shown (tests). */
  get previewCount(): number {
    return this.previewGroup.childElementCount;
  }

  private followFold(pose: PaperPose): void {
    const model = this.model!;
    const kinds = creaseKindsFromPositions(model, this.facesOfEdge, pose);
    for (let e = 0; e < kinds.length; e++) {
      // Unfolded, a precrease shows its sense.
      const kind = kinds[e] === EdgeKind.flat ? drawnKind(model, e) : kinds[e]!;
      if (kind < 0 || kind === this.shown[e]) continue; // unclear (folded flat): keep what is shown
      this.shown[e] = kind;
      this.lines[e]?.setAttribute('class', kindClass[kind as DrawnKind]);
    }
  }
}
