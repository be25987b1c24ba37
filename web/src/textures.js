// three.js textures from prtar web container entries (layouts in prtar.web.container).
import * as THREE from "three";

function typeOf(entry) {
  return entry.dtype === "float16" ? THREE.HalfFloatType : THREE.FloatType;
}

// IEEE half bits → float32: the SSDF maps and the prefiltered levels travel as half floats
// and are uploaded as FLOAT (SwiftShader samples half-float textures markedly slower)
let HALF_TABLE = null;
export function halfToFloat(bits) {
  if (!HALF_TABLE) {
    HALF_TABLE = new Float32Array(1 << 16);
    for (let h = 0; h < 1 << 16; h++) {
      const e = (h >> 10) & 0x1f;
      const f = h & 0x3ff;
      const v = e === 0 ? f * 2 ** -24
        : e === 31 ? (f ? NaN : Infinity) : (1 + f / 1024) * 2 ** (e - 15);
      HALF_TABLE[h] = h & 0x8000 ? -v : v;
    }
  }
  const out = new Float32Array(bits.length);
  for (let i = 0; i < bits.length; i++) out[i] = HALF_TABLE[bits[i]];
  return out;
}

function asFloat(entry) {
  return entry.dtype === "float16" ? { ...entry, dtype: "float32", data: halfToFloat(entry.data) }
                                   : entry;
}

function linear(texture) {
  texture.minFilter = THREE.LinearFilter;
  texture.magFilter = THREE.LinearFilter;
  texture.wrapS = THREE.ClampToEdgeWrapping;
  texture.wrapT = THREE.ClampToEdgeWrapping;
  texture.generateMipmaps = false;
  texture.flipY = false;
  texture.needsUpdate = true;
  return texture;
}

// (..., C) with C in 1..4 → RGBA (three.js has no RGB float format); 1 channel stays red.
function toRGBA(data, channels) {
  if (channels === 4 || channels === 1) return data;
  const n = data.length / channels;
  const out = new data.constructor(n * 4);
  const one = data instanceof Uint16Array ? 0x3c00 : 1.0;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < channels; c++) out[4 * i + c] = data[channels * i + c];
    out[4 * i + 3] = one;
  }
  return out;
}

function formatOf(channels) {
  return channels === 1 ? THREE.RedFormat : THREE.RGBAFormat;
}

// cube: (6, R, R, C), faces +X −X +Y −Y +Z −Z, row 0 first (texImage2D's order)
export function cubeTexture(entry) {
  entry = asFloat(entry);
  const [, r, , c] = entry.shape;
  const data = toRGBA(entry.data, c);
  const per = data.length / 6;
  const faces = [];
  for (let f = 0; f < 6; f++) {
    const face = new THREE.DataTexture(
      data.subarray(f * per, (f + 1) * per), r, r, formatOf(c), typeOf(entry));
    faces.push(face);
  }
  const cube = new THREE.CubeTexture(faces);
  cube.format = formatOf(c);
  cube.type = typeOf(entry);
  return linear(cube);
}

// glTF sampler values (the GL enums)
const GLTF_REPEAT = 10497;
const GLTF_NEAREST = 9728;

// 2d: (H, W, C), row 0 at t = 0; a material texture's glTF sampler ({wrapS, wrapT, magFilter},
// scene.json) sets its wrap and filter as prtar.render.gl.materials.gl_wrap does on the
// desktop: REPEAT repeats, CLAMP_TO_EDGE and MIRRORED_REPEAT clamp (the shaders' mirror_uv
// reflects the coordinate first); NEAREST both ways, else linear; no mipmaps
export function dataTexture(entry, sampler = null) {
  const [h, w, c] = entry.shape;
  const texture = linear(
    new THREE.DataTexture(toRGBA(entry.data, c), w, h, formatOf(c), typeOf(entry)));
  if (sampler) {
    const wrap = (mode) => ((mode ?? GLTF_REPEAT) === GLTF_REPEAT
      ? THREE.RepeatWrapping : THREE.ClampToEdgeWrapping);
    texture.wrapS = wrap(sampler.wrapS);
    texture.wrapT = wrap(sampler.wrapT);
    const filter = sampler.magFilter === GLTF_NEAREST ? THREE.NearestFilter : THREE.LinearFilter;
    texture.magFilter = filter;
    texture.minFilter = filter;
  }
  return texture;
}

// The prefiltered levels (ascending λ, each (6, R+2, R+2, 3) seam-padded) as one 2-D array
// texture of 6L layers, P = max R + 2, level i's faces in layers 6i … 6i + 5 at the top-left
// corner: prtar.render.gl.layout.level_layers, which the shader prefiltered.glsl reads.
export function levelStack(light) {
  const names = Object.keys(light.textures).filter((n) => /^level\d+$/.test(n));
  const count = names.length;
  const levels = [];
  for (let i = 0; i < count; i++) levels.push(light.textures[`level${i}`]);
  const size = Math.max(...levels.map((e) => e.shape[1]));
  const half = false; // uploaded as FLOAT (asFloat)
  const stack = half ? new Uint16Array(6 * count * size * size * 4)
                     : new Float32Array(6 * count * size * size * 4);
  levels.forEach((entry, i) => {
    const n = entry.shape[1];
    const c = entry.shape[3];
    const values = entry.dtype === "float16" ? halfToFloat(entry.data) : entry.data;
    for (let f = 0; f < 6; f++) {
      const layer = 6 * i + f;
      for (let row = 0; row < n; row++) {
        for (let col = 0; col < n; col++) {
          const src = ((f * n + row) * n + col) * c;
          const dst = ((layer * size + row) * size + col) * 4;
          for (let k = 0; k < c; k++) stack[dst + k] = values[src + k];
        }
      }
    }
  });
  const tex = new THREE.DataArrayTexture(stack, size, size, 6 * count);
  tex.format = THREE.RGBAFormat;
  tex.type = half ? THREE.HalfFloatType : THREE.FloatType;
  return { texture: linear(tex), size };
}
