// Adaptive supersampling, as the desktop renderer does it (prtar.render.gl.refine.RefinePass,
// the same refine.frag stages, the same constants from scene.json's `refine`): the pixels one
// shading cannot stand for, shaded again on a FACTOR × FACTOR grid.
//   1 stats:   exact sums of |c|² and of the covered pixels of the first resolve over blocks
//              of the object's box (RG32F, renderable with EXT_color_buffer_float, which the
//              page requires), then (stage 5, "total") over the blocks in one texel: the
//              object's mean |c|²;
//   2 mask:    contrast > threshold × that RMS, or an occlusion edge by the pixel centres'
//              depth (a DepthTexture of the single-sample target they were drawn into);
//   3 per tile of the object's box: a fine target FACTOR × the tile, its depth set to 0
//              where the pixel is not refined and 1 where it is, then the object's depth and
//              its plain shading (no specular AA) drawn with the tile's cropped projection;
//   4 resolve: a refined pixel = the mean of its FACTOR² fine texels, the others keep the
//              first resolve.
// On a software rasteriser (SwiftShader) the fine draw's depth rejection saves nothing: it
// shades every fragment it rasterises, rejected or discarded (measured: a 512 × 480-pixel
// tile of the bunny took 1.13–1.18 s with no pixel refined and with all of them, against
// 36 ms for its depth alone). There (`sparse`) the mask is read back and the fine draw is
// scissored to the runs of BLOCK × BLOCK-pixel blocks that hold a refined pixel: the same
// texels shaded, the same picture, a fraction of the rasterised area.
import * as THREE from "three";
import { fullscreenMaterial, fullscreenMesh } from "./passes.js";

// prtar.render.gl.layout.object_box: the framebuffer rectangle [x, y, w, h] (pixels) holding
// the projection of `points` (world, metres; Vector3s) by `clip` (Matrix4, world → clip) plus
// `margin` pixels; the whole image if a point is behind the camera.
export function objectBox(points, clip, width, height, margin = 2) {
  const lo = [Infinity, Infinity];
  const hi = [-Infinity, -Infinity];
  const h = new THREE.Vector4();
  for (const p of points) {
    h.set(p.x, p.y, p.z, 1).applyMatrix4(clip);
    if (h.w <= 1e-9) return [0, 0, width, height];
    const ndc = [h.x / h.w, h.y / h.w];
    for (let k = 0; k < 2; k++) {
      lo[k] = Math.min(lo[k], ndc[k]);
      hi[k] = Math.max(hi[k], ndc[k]);
    }
  }
  const size = [width, height];
  const clamp = (v, k) => Math.min(Math.max(v, 0), size[k]);
  const a = [0, 1].map((k) => clamp(Math.floor(((lo[k] + 1) / 2) * size[k]) - margin, k));
  const b = [0, 1].map((k) => clamp(Math.ceil(((hi[k] + 1) / 2) * size[k]) + margin, k));
  return [a[0], a[1], Math.max(b[0] - a[0], 0), Math.max(b[1] - a[1], 0)];
}

// prtar.render.gl.layout.tile_clip: world → clip of the same camera for a viewport showing
// only `box` [x, y, w, h] of the width × height image (texel centres of an f·w × f·h target at
// x + (i + ½)/f, y + (j + ½)/f: the reference's sample positions).
export function tileClip(clip, box, width, height) {
  const [x, y, w, h] = box;
  const cx = (2 * x + w) / width - 1;
  const hx = w / width;
  const cy = (2 * y + h) / height - 1;
  const hy = h / height;
  const crop = new THREE.Matrix4().set(
    1 / hx, 0, 0, -cx / hx,
    0, 1 / hy, 0, -cy / hy,
    0, 0, 1, 0,
    0, 0, 0, 1,
  );
  return crop.multiply(clip);
}

// prtar.render.gl.layout.tiles: `box` cut into tiles of at most floor(most / factor) pixels a
// side, row-major, covering it once.
export function tiles(box, factor, most) {
  const [x, y, w, h] = box;
  const step = Math.max(1, Math.floor(most / factor));
  const out = [];
  for (let j = 0; j < h; j += step) {
    for (let i = 0; i < w; i += step) {
      out.push([x + i, y + j, Math.min(step, w - i), Math.min(step, h - j)]);
    }
  }
  return out;
}

// pixels a side of the blocks a sparse fine draw is cut into: one draw of the mesh per run
// of blocks, so smaller blocks shade less but draw more. The bunny at 640×480, orbit:30,25,
// city (benchmarks/bench_web.py's view), SwiftShader, a frame: 853 / 689 / 661 / 754 ms
// with blocks of 16 / 8 / 4 / 2 pixels, 1,582 ms dense, 229 ms without the refinement
// (2026-12-16); 8 for fewer draws of a larger mesh at nearly 4's time.
export const BLOCK = 8;

// The blocks of `box` [x, y, w, h] holding a pixel of `mask` (bytes, rows of `box` `stride`
// bytes apart, > 127: refined), merged along each row of blocks into rectangles [x, y, w, h]
// (pixels)
export function refinedRuns(mask, box, stride, block = BLOCK) {
  const [x0, y0, w, h] = box;
  const out = [];
  for (let by = 0; by < h; by += block) {
    const bh = Math.min(block, h - by);
    let start = -1;
    for (let bx = 0; bx <= w; bx += block) {
      let hit = false;
      if (bx < w) {
        const bw = Math.min(block, w - bx);
        for (let j = by; j < by + bh && !hit; j++) {
          for (let i = bx; i < bx + bw; i++) {
            if (mask[j * stride + i] > 127) { hit = true; break; }
          }
        }
      }
      if (hit && start < 0) start = bx;
      if (!hit && start >= 0) {
        out.push([x0 + start, y0 + by, Math.min(bx, w) - start, bh]);
        start = -1;
      }
    }
  }
  return out;
}

function target(width, height, options) {
  return new THREE.WebGLRenderTarget(width, height, {
    type: THREE.FloatType, format: THREE.RGBAFormat, depthBuffer: false,
    minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, generateMipmaps: false,
    ...options,
  });
}

export class RefinePass {
  // renderer : the THREE.WebGLRenderer;  programs : scene.json's programs (refine_*);
  // settings : scene.json's refine ({threshold, same_surface, factor, max_tile}), threshold
  // > 0;  width, height : pixels;  first : the first resolve's texture (premultiplied);
  // depth : the pixel centres' window depth (a DepthTexture; 1 where the centre missed);
  // fineMeshes : what the fine draw renders, in order (renderOrder ≥ 0): the object's depth
  // and its plain shading, taking their world → clip matrix from `worldToClip` ({value}).
  // sparse : scissor the fine draw to the blocks the mask refines (a software rasteriser).
  // `texture` then holds the refined colour (premultiplied, α), valid everywhere.
  constructor(renderer, programs, settings, width, height, first, depth, fineMeshes, worldToClip,
              sparse = false) {
    this.renderer = renderer;
    this.sparse = sparse;
    this.block = BLOCK;
    this.factor = settings.factor;
    this.maxTile = settings.max_tile;
    this.statsBlock = settings.stats_block;
    this.worldToClip = worldToClip;
    this.stats = target(1, 1, { format: THREE.RGFormat }); // the block sums (setSize)
    this.total = target(1, 1, { format: THREE.RGFormat }); // their sum
    this.mask = target(width, height, { format: THREE.RedFormat, type: THREE.UnsignedByteType });
    this.output = target(width, height);
    this.fine = target(1, 1, { depthBuffer: true });
    this.uniforms = {
      color: { value: first },
      stats: { value: this.stats.texture },
      total: { value: this.total.texture },
      box: { value: new THREE.Vector4() },
      count: { value: new THREE.Vector2() },
      depth: { value: depth },
      mask: { value: this.mask.texture },
      fine: { value: this.fine.texture },
      threshold: { value: settings.threshold },
      same_surface: { value: settings.same_surface },
      origin: { value: new THREE.Vector2() },
    };
    const scene = (name, extra) => new THREE.Scene().add(
      fullscreenMesh(fullscreenMaterial(programs[`refine_${name}`], this.uniforms, extra)));
    this.statsScene = scene("stats");
    this.totalScene = scene("total");
    this.maskScene = scene("mask");
    this.resolveScene = scene("resolve");
    // stage 3 writes every texel's depth (0: not refined, the object's draws rejected)
    const depthStage = fullscreenMesh(fullscreenMaterial(programs.refine_depth, this.uniforms,
      { depthTest: true, depthWrite: true, depthFunc: THREE.AlwaysDepth }));
    depthStage.renderOrder = -1;
    this.fineScene = new THREE.Scene().add(depthStage, ...fineMeshes);
    this.camera = new THREE.Camera(); // the programs take their matrices as uniforms
    this.setSize(width, height);
  }

  setSize(width, height) {
    this.width = width;
    this.height = height;
    for (const t of [this.mask, this.output]) t.setSize(width, height);
    this.stats.setSize(Math.ceil(width / this.statsBlock), Math.ceil(height / this.statsBlock));
    const most = Math.max(this.factor, this.maxTile);
    this.fineSize = [Math.min(this.factor * width, most), Math.min(this.factor * height, most)];
    this.fine.setSize(...this.fineSize);
  }

  get texture() {
    return this.output.texture;
  }

  // Render `scene` into `target`, inside `box` [x, y, w, h] (null: all of it)
  pass(target, scene, box) {
    target.scissorTest = box !== null;
    if (box) target.scissor.set(...box);
    this.renderer.setRenderTarget(target);
    this.renderer.render(scene, this.camera);
    target.scissorTest = false;
  }

  clear(target) {
    const r = this.renderer;
    target.scissorTest = false;
    r.setRenderTarget(target);
    r.setClearColor(0x000000, 0);
    r.clear(true, true, false);
  }

  // Refine the frame inside `box` [x, y, w, h] (the object's, objectBox); clip : the frame's
  // world → clip (Matrix4), what worldToClip holds on entry and again on return.
  refine(clip, box) {
    this.clear(this.output);
    if (box[2] <= 0 || box[3] <= 0) return;
    // the statistics: block sums over the box, then their sum
    const blocks = [Math.ceil(box[2] / this.statsBlock), Math.ceil(box[3] / this.statsBlock)];
    this.uniforms.box.value.set(...box);
    this.uniforms.count.value.set(...blocks);
    this.stats.viewport.set(0, 0, ...blocks);
    this.pass(this.stats, this.statsScene, null);
    this.stats.viewport.set(0, 0, this.stats.width, this.stats.height);
    this.pass(this.total, this.totalScene, null);
    this.pass(this.mask, this.maskScene, box);
    let runs = null;
    if (this.sparse) {
      // one byte a pixel, rows padded to WebGL's default pack alignment of 4
      const stride = 4 * Math.ceil(box[2] / 4);
      const mask = new Uint8Array(stride * box[3]);
      this.renderer.readRenderTargetPixels(this.mask, ...box, mask);
      runs = refinedRuns(mask, box, stride, this.block);
    }
    const f = this.factor;
    for (const tile of tiles(box, f, Math.min(...this.fineSize))) {
      this.uniforms.origin.value.set(tile[0], tile[1]);
      const viewport = [0, 0, f * tile[2], f * tile[3]];
      this.fine.viewport.set(...viewport);
      this.worldToClip.value.copy(tileClip(clip, tile, this.width, this.height));
      if (runs === null) this.pass(this.fine, this.fineScene, viewport);
      else {
        // the runs inside this tile, in its fine texels
        for (const [x, y, w, h] of runs) {
          const x0 = Math.max(x, tile[0]);
          const y0 = Math.max(y, tile[1]);
          const x1 = Math.min(x + w, tile[0] + tile[2]);
          const y1 = Math.min(y + h, tile[1] + tile[3]);
          if (x1 <= x0 || y1 <= y0) continue;
          const rect = [f * (x0 - tile[0]), f * (y0 - tile[1]), f * (x1 - x0), f * (y1 - y0)];
          this.pass(this.fine, this.fineScene, rect);
        }
      }
      this.pass(this.output, this.resolveScene, tile);
    }
    this.worldToClip.value.copy(clip);
  }
}
