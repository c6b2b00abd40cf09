// The crease pattern as an SVG file, in the line styles of folding diagrams
// (and of the crease-pattern view on screen, web/style.css `.cp-*`): valley
// dashed, mountain dash-dot, creased-but-flat faint, the paper's edge solid.
// Presentation attributes rather than CSS, so every SVG reader (Inkscape,
// Illustrator, browsers, cutters) draws the same lines.

import { DrawnKind, drawnKind, EdgeKind, type ModelBuffers } from '../solver/protocol';

/** Sheet units to SVG user units: the sheet is 100 × 100, y up as in the crease pattern. */
const unit = 100;
/** Room around the sheet for the outline's stroke (user units). */
const margin = 3;

export interface LineStyle {
  name: 'boundary' | 'flat' | 'mountain' | 'valley' | 'mountain-precrease' | 'valley-precrease';
  stroke: string;
  /** User units (the sheet is 100 wide). */
  width: number;
  /** stroke-dasharray, user units; null for solid. */
  dash: string | null;
  opacity: number;
}

/** The diagram line style of each edge kind; the same values as `.cp-*` in web/style.css. */
export const lineStyles: Record<DrawnKind, LineStyle> = {
  [DrawnKind.boundary]: { name: 'boundary', stroke: '#29261f', width: 0.8, dash: null, opacity: 1 },
  [DrawnKind.flat]: { name: 'flat', stroke: '#29261f', width: 0.4, dash: null, opacity: 0.3 },
  [DrawnKind.valley]: { name: 'valley', stroke: '#1a3d8c', width: 0.6, dash: '3 1.8', opacity: 1 },
  [DrawnKind.mountain]: { name: 'mountain', stroke: '#9a2420', width: 0.6, dash: '3 1.2 0.6 1.2', opacity: 1 },
  [DrawnKind.valleyPrecrease]: { name: 'valley-precrease', stroke: '#1a3d8c', width: 0.45, dash: '3 1.8', opacity: 0.5 },
  [DrawnKind.mountainPrecrease]: { name: 'mountain-precrease', stroke: '#9a2420', width: 0.45, dash: '3 1.2 0.6 1.2', opacity: 0.5 },
};

const coordinate = (value: number) => String(Number((value * unit).toFixed(4)));

function escapeXml(text: string): string {
  return text.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** The model's crease pattern as a standalone SVG document. */
export function creasePatternSvg(model: ModelBuffers, title = 'Crease pattern'): string {
  const cp = model.creasePatternPositions;
  const edgeCount = model.edges.length / 3;
  // Creases first, the outline last, so the outline is never dashed over.
  const order = Array.from({ length: edgeCount }, (_, e) => e).sort(
    (a, b) => Number(model.edges[a * 3 + 2] === EdgeKind.boundary) - Number(model.edges[b * 3 + 2] === EdgeKind.boundary),
  );
  const lines = order.map((e) => {
    const [a, b] = [model.edges[e * 3]!, model.edges[e * 3 + 1]!];
    const style = lineStyles[drawnKind(model, e)];
    const attributes = [
      `class="${style.name}"`,
      `x1="${coordinate(cp[a * 2]!)}"`,
      `y1="${coordinate(1 - cp[a * 2 + 1]!)}"`,
      `x2="${coordinate(cp[b * 2]!)}"`,
      `y2="${coordinate(1 - cp[b * 2 + 1]!)}"`,
      `stroke="${style.stroke}"`,
      `stroke-width="${style.width}"`,
      ...(style.dash ? [`stroke-dasharray="${style.dash}"`] : []),
      ...(style.opacity < 1 ? [`stroke-opacity="${style.opacity}"`] : []),
    ];
    return `    <line ${attributes.join(' ')}/>`;
  });
  const size = unit + 2 * margin;
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${-margin} ${-margin} ${size} ${size}" width="${size * 4}" height="${size * 4}">`,
    `  <title>${escapeXml(title)}</title>`,
    '  <g fill="none" stroke-linecap="round">',
    ...lines,
    '  </g>',
    '</svg>',
    '',
  ].join('\n');
}
