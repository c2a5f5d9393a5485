// The mesh's material: flat shading from screen-space derivatives (no normals to compute or
// upload each frame), a head light plus a key light, both sides lit. A small shader, so it
// compiles quickly in a software renderer (MeshStandardMaterial takes seconds in SwiftShader).

import * as THREE from "three";

const vertexShader = /* glsl */ `
  #ifdef USE_VERTEX_COLOURS
  attribute vec3 color;
  #endif
  uniform vec3 baseColour;
  varying vec3 vViewPosition;
  varying vec3 vColour;
  void main() {
    vec4 mv = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = mv.xyz;
    #ifdef USE_VERTEX_COLOURS
    vColour = color;
    #else
    vColour = baseColour;
    #endif
    gl_Position = projectionMatrix * mv;
  }
`;

const fragmentShader = /* glsl */ `
  varying vec3 vViewPosition;
  varying vec3 vColour;
  void main() {
    vec3 n = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
    vec3 key = normalize(vec3(0.35, 0.55, 1.0));
    float head = abs(n.z);
    float k = abs(dot(n, key));
    float light = 0.28 + 0.42 * head + 0.38 * k;
    gl_FragColor = vec4(vColour * light, 1.0); // colours are display values: no colour-space step
  }
`;

export function flatMaterial(vertexColours: boolean, colour = 0xc9b8a0): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    vertexShader,
    fragmentShader,
    uniforms: { baseColour: { value: new THREE.Vector3(((colour >> 16) & 255) / 255, ((colour >> 8) & 255) / 255, (colour & 255) / 255) } },
    defines: vertexColours ? { USE_VERTEX_COLOURS: "" } : {},
    side: THREE.DoubleSide,
  });
}
