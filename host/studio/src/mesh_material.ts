// The mesh's materials: a head light plus a key light, both sides lit; small shaders, so they
// compile quickly in a software renderer (MeshStandardMaterial takes seconds in SwiftShader).
// "flat": shading from screen-space derivatives, per pixel (no normals to compute or upload; the
// exact faces of a small mesh). "vertex": lit per vertex from its normal, the pixels only
// interpolate: for a level of detail of a large mesh, redrawn every frame of a run, where the
// per-pixel work is what a software renderer spends most on (a 1000 x 1000 cloth's view drew 10%
// more frames a second without it).

import * as THREE from "three";

const lightOf = /* glsl */ `
  float lightOf(vec3 n) {
    vec3 key = normalize(vec3(0.35, 0.55, 1.0));
    return 0.28 + 0.42 * abs(n.z) + 0.38 * abs(dot(n, key));
  }
`;

const vertexShader = /* glsl */ `
  #ifdef USE_VERTEX_COLOURS
  attribute vec3 color;
  #endif
  uniform vec3 baseColour;
  varying vec3 vViewPosition;
  varying vec3 vColour;
  ${lightOf}
  void main() {
    vec4 mv = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = mv.xyz;
    #ifdef USE_VERTEX_COLOURS
    vColour = color;
    #else
    vColour = baseColour;
    #endif
    #ifdef LIGHT_PER_VERTEX
    vColour *= lightOf(normalize(normalMatrix * normal));
    #endif
    gl_Position = projectionMatrix * mv;
  }
`;

const fragmentShader = /* glsl */ `
  varying vec3 vViewPosition;
  varying vec3 vColour;
  ${lightOf}
  void main() {
    #ifdef LIGHT_PER_VERTEX
    gl_FragColor = vec4(vColour, 1.0);
    #else
    vec3 n = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
    gl_FragColor = vec4(vColour * lightOf(n), 1.0); // colours are display values: no colour-space step
    #endif
  }
`;

export type Lighting = "flat" | "vertex";

export function meshMaterial(vertexColours: boolean, lighting: Lighting, colour = 0xc9b8a0): THREE.ShaderMaterial {
  const defines: Record<string, string> = {};
  if (vertexColours) defines["USE_VERTEX_COLOURS"] = "";
  if (lighting === "vertex") defines["LIGHT_PER_VERTEX"] = "";
  return new THREE.ShaderMaterial({
    vertexShader,
    fragmentShader,
    uniforms: { baseColour: { value: new THREE.Vector3(((colour >> 16) & 255) / 255, ((colour >> 8) & 255) / 255, (colour & 255) / 255) } },
    defines,
    side: THREE.DoubleSide,
  });
}
