// Crease lines in diagram convention: valley dashed, mountain dash-dot, flat
// (creased but not folded) faint and solid, the boundary solid and dark.
// three.js's LineDashedMaterial has no dash-dot, hence this small shader; the
// pattern is measured along each segment from its own start (`lineDistance`).

import { ShaderMaterial } from 'three';
import { DrawnKind, EdgeKind } from '../solver/protocol';
import { layerGap } from './paper-geometry';

/** Dash pattern lengths, in sheet units (the sheet is 1 wide). */
export const dashPattern = {
  valleyDash: 0.03,
  valleyGap: 0.018,
  mountainDash: 0.03,
  mountainGap: 0.012,
  mountainDot: 0.006,
} as const;

const vertexShader = /* glsl */ `
  attribute float lineDistance;
  attribute float kind;
  varying float vLineDistance;
  varying float vKind;
  uniform float lift;
  void main() {
    vLineDistance = lineDistance;
    vKind = kind;
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    // Towards the camera (view space looks down −z), so a crease is drawn on
    // the face it lies on rather than fighting it for depth.
    mvPosition.z += lift;
    gl_Position = projectionMatrix * mvPosition;
  }
`;

const fragmentShader = /* glsl */ `
  uniform float valleyDash;
  uniform float valleyGap;
  uniform float mountainDash;
  uniform float mountainGap;
  uniform float mountainDot;
  varying float vLineDistance;
  varying float vKind;
  void main() {
    int kind = int(vKind + 0.5);
    vec4 color;
    if (kind == ${EdgeKind.boundary}) {
      color = vec4(0.16, 0.15, 0.14, 1.0);
    } else if (kind == ${EdgeKind.flat}) {
      color = vec4(0.25, 0.25, 0.25, 0.35);
    } else if (kind == ${EdgeKind.valley} || kind == ${DrawnKind.valleyPrecrease}) {
      float m = mod(vLineDistance, valleyDash + valleyGap);
      if (m > valleyDash) discard;
      // An unfolded precrease shows its sense, faintly.
      color = kind == ${EdgeKind.valley} ? vec4(0.10, 0.24, 0.55, 1.0) : vec4(0.10, 0.24, 0.55, 0.45);
    } else {
      // dash, gap, dot, gap
      float period = mountainDash + 2.0 * mountainGap + mountainDot;
      float m = mod(vLineDistance, period);
      bool onDash = m < mountainDash;
      bool onDot = m > mountainDash + mountainGap && m < mountainDash + mountainGap + mountainDot;
      if (!onDash && !onDot) discard;
      color = kind == ${EdgeKind.mountain} ? vec4(0.60, 0.14, 0.12, 1.0) : vec4(0.60, 0.14, 0.12, 0.45);
    }
    gl_FragColor = color;
  }
`;

export function createCreaseMaterial(): ShaderMaterial {
  return new ShaderMaterial({
    vertexShader,
    fragmentShader,
    uniforms: {
      ...Object.fromEntries(Object.entries(dashPattern).map(([name, value]) => [name, { value }])),
      // Lines sit midway between the layers beside them: lifting them by ¾ of a gap puts them
      // just above the upper face, and still under the layer above that.
      lift: { value: 0.75 * layerGap },
    },
    transparent: true,
    depthWrite: false,
  });
}
