// The pieces every pass of the page is made of: a prtar program (GLSL ES 3.00 from
// scene.json) as a three.js RawShaderMaterial, and the one-triangle full-screen mesh
// (fullscreen.vert draws it from gl_VertexID).
import * as THREE from "three";

export function material(program, uniforms, extra = {}) {
  const strip = (s) => s.replace(/^#version[^\n]*\n/, "");
  return new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: strip(program.vertex),
    fragmentShader: strip(program.fragment),
    uniforms,
    side: THREE.DoubleSide,
    ...extra,
  });
}

export function fullscreenMesh(mat) {
  const geometry = new THREE.BufferGeometry();
  geometry.setDrawRange(0, 3); // one triangle from gl_VertexID (fullscreen.vert)
  const mesh = new THREE.Mesh(geometry, mat);
  mesh.frustumCulled = false;
  return mesh;
}

// A full-screen pass's material: no depth test or write, unless `extra` says otherwise
export function fullscreenMaterial(program, uniforms, extra = {}) {
  return material(program, uniforms, { depthTest: false, depthWrite: false, ...extra });
}
