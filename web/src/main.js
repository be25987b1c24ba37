// prtar's web viewer: the PRT object of `prtar export` drawn by three.js (WebGL2) with the GL
// renderer's own shaders (GLSL ES 3.00 from prtar/render/gl/shaders, in scene.json).
//
// Passes, as prtar.render.gl.GLRenderer draws them:
//   once per light: the floor receivers' RGB shadow ratio (floor.js) into the grid texture;
//   per frame: the object (linear colour, premultiplied; 4 samples of coverage AA or MSAA)
//   into one target, the floor ratio into another (behind the object too: a silhouette
//   pixel's ratio is the floor's own), the adaptive supersampling of the pixels one shading
//   misses (refine.js, on unless ?refine=0), then the display pass composites over the
//   background and encodes sRGB (display.frag).
// Rows: like the GL renderer, targets hold image row 0 at texture row 0 (the projection's y is
// flipped), and display.frag's fullscreen.vert flips back for the canvas.
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { parseContainer } from "./container.js";
import { fullscreenMaterial, fullscreenMesh, material } from "./passes.js";
import { objectBox, RefinePass } from "./refine.js";
import { floorShadowRatio } from "./floor.js";
import { cubeTexture, dataTexture, halfToFloat, levelStack } from "./textures.js";
import { GRAMMAR, parseQuery, QueryError, toneOf } from "./query.js";
import { buildUI } from "./ui.js";
import { startXR, xrSupported } from "./xr.js";

THREE.ColorManagement.enabled = false; // prtar's values are linear already: no conversions

const MAX_LOBES = 16;

async function fetchBuffer(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText}`);
  return response.arrayBuffer();
}

// prtar.cli._common.frame_object + prtar.render.camera.Camera.orbit (degrees, metres)
export function orbitEye(scene, azimuth, elevation, distance, width, height) {
  const lo = new THREE.Vector3(...scene.bounds.min);
  const hi = new THREE.Vector3(...scene.bounds.max);
  const target = lo.clone().add(hi).multiplyScalar(0.5);
  if (distance == null) {
    const radius = 0.5 * hi.distanceTo(lo);
    const fov = scene.fov_deg;
    const half = THREE.MathUtils.degToRad(Math.min(fov, (fov * width) / height)) / 2;
    distance = (1.25 * radius) / Math.sin(half);
  }
  const az = THREE.MathUtils.degToRad(azimuth);
  const el = THREE.MathUtils.degToRad(elevation);
  const eye = new THREE.Vector3(
    Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el),
  ).multiplyScalar(distance).add(target);
  return { eye, target };
}

class Viewer {
  constructor(scene, assetTextures, geometry, options) {
    this.scene = scene;
    this.options = options;
    // drawing-buffer pixels (CSS size × pixel ratio); the targets match them 1:1
    this.width = Math.round(options.width * options.pixelRatio);
    this.height = Math.round(options.height * options.pixelRatio);
    this.canvasWidth = this.width;
    this.canvasHeight = this.height;
    const canvas = options.canvas;
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({
      canvas, antialias: false, alpha: true, preserveDrawingBuffer: true,
    });
    this.renderer.setPixelRatio(options.pixelRatio);
    this.renderer.setSize(options.width, options.height);
    this.renderer.autoClear = false;
    if (!this.renderer.capabilities.isWebGL2) throw new Error("WebGL2 is needed");
    const gl = this.renderer.getContext();
    for (const ext of ["EXT_color_buffer_float", "OES_texture_float_linear"]) {
      if (!gl.getExtension(ext)) throw new Error(`the browser's WebGL2 lacks ${ext}`);
    }
    this.camera = new THREE.PerspectiveCamera(scene.fov_deg, this.width / this.height, 0.01, 10);
    this.camera.up.set(0, 0, 1);

    const t = (name) => assetTextures[name];
    const table = (name) => ({
      [`${name}_table`]: { value: dataTexture(t(`${name}_table`)) },
      [`${name}_range`]: { value: new THREE.Vector4(...scene.tables[name].range) },
      [`${name}_shape`]: { value: new THREE.Vector4(...scene.tables[name].shape) },
    });
    // light uniforms
    this.light = {
      light_lobes: { value: new Float32Array(4 * MAX_LOBES) },
      light_amplitude: { value: new Float32Array(3 * MAX_LOBES) },
      light_count: { value: 0 },
      // what the specular lobes below the horizon reflect (prtar.render.indirect; 0: black)
      floor_radiance: { value: new THREE.Vector3(0, 0, 0) },
    };
    const fh = table("fh");
    this.worldToClip = { value: new THREE.Matrix4() };

    // object pass
    const objectUniforms = {
      ...this.light, ...fh, ...table("cosine"),
      world_to_clip: this.worldToClip,
      eye: { value: new THREE.Vector3() },
      ssdf_at_mean: { value: cubeTexture(t("ssdf_at_mean")) },
      prefiltered_levels: { value: null },
      level_log_sharpness: { value: new Float32Array(scene.levels) },
      level_resolution: { value: new Float32Array(scene.levels) },
      level_padded_size: { value: 1 },
    };
    for (let i = 0; i < scene.ssdf_groups; i++) {
      objectUniforms[`ssdf_at_basis${i}`] = { value: cubeTexture(t(`ssdf_at_basis${i}`)) };
    }
    // one draw per part (prtar.materials.Parts): the light, tables and SSDF uniforms shared
    // (the same {value} objects), each part its own program, material uniforms and textures
    const parts = scene.parts || [{ first: 0, count: Infinity, program: "object",
                                    material: scene.material }];
    this.partUniforms = parts.map((part) => {
      const uniforms = { ...objectUniforms };
      for (const [name, value] of Object.entries(part.material.uniforms)) {
        uniforms[name] = { value: Array.isArray(value) ? uniformVector(value) : value };
      }
      const keys = part.material.texture_keys || {};
      // each texture's glTF sampler (a page exported before samplers: REPEAT, linear)
      const samplers = part.material.samplers || {};
      for (const name of part.material.textures) {
        uniforms[name] = { value: dataTexture(t(keys[name] || name), samplers[name] || {}) };
      }
      return uniforms;
    });
    this.objectUniforms = this.partUniforms[0];
    const materials = parts.map((part, i) => material(scene.programs[part.program],
                                                      this.partUniforms[i]));
    // the refinement's sub-pixel shading: each part's program without specular AA, the same
    // uniforms
    const plainMaterials = parts.map((part, i) => material(
      scene.programs[part.plain_program || "object_plain"], this.partUniforms[i]));
    // groups: only a mesh with an array of materials draws by them (the depth passes, with
    // one material, draw the whole geometry)
    if (parts.length > 1) parts.forEach((part, i) => geometry.addGroup(part.first, part.count, i));
    this.objectMaterial = materials[0];
    this.object = new THREE.Mesh(geometry, parts.length > 1 ? materials : materials[0]);
    this.object.frustumCulled = false;
    // depth first, then shade only the visible fragments (GLRenderer's depth pre-pass: the
    // object shader is the frame's cost, and overdraw would run it for hidden fragments)
    this.object.renderOrder = 1;
    this.objectScene = new THREE.Scene().add(this.object);

    this.objectScene.add(this.depthMesh(geometry, false));
    // floor: the receivers' own mesh (a rectilinear grid, finer near the object) looking the
    // receivers' RGB ratio grid up (floor.vert/floor.frag); the grid is recomputed per light
    // from the asset's occlusion runs (floor.js)
    this.floorScene = new THREE.Scene();
    if (scene.floor) {
      const f = scene.floor;
      const [gx, gy] = f.count;
      this.floorRuns = { indptr: t("floor_run_indptr").data, runs: t("floor_runs").data };
      this.floorGrid = new THREE.DataTexture(new Float32Array(4 * gx * gy), gx, gy,
                                             THREE.RGBAFormat, THREE.FloatType);
      this.floorGrid.minFilter = this.floorGrid.magFilter = THREE.LinearFilter;
      this.floorGrid.generateMipmaps = false;
      const mesh = new THREE.BufferGeometry();
      mesh.setAttribute("in_position", new THREE.BufferAttribute(t("floor_xy").data, 2));
      mesh.setAttribute("in_index", new THREE.BufferAttribute(t("floor_index").data, 2));
      mesh.setIndex(new THREE.BufferAttribute(new Uint32Array(t("floor_triangles").data), 1));
      const floor = new THREE.Mesh(mesh, material(scene.programs.floor, {
        world_to_clip: this.worldToClip,
        floor_count: { value: new THREE.Vector2(gx, gy) },
        floor_ratio_grid: { value: this.floorGrid },
      }));
      floor.frustumCulled = false;
      floor.renderOrder = 1;
      this.floorScene.add(floor);
    }

    // targets and anti-aliasing, as GLRenderer's antialias: "msaa" (4× MSAA of everything)
    // or "coverage" (the object shaded once per pixel centre, its coverage 4× multisampled,
    // combined by coverage.frag; the floor at the pixel centre); "auto": coverage on a
    // software rasteriser (SwiftShader shades every sample under MSAA), msaa on a GPU
    this.antialias = options.antialias === "auto"
      ? (softwareRenderer(gl) ? "coverage" : "msaa") : options.antialias;
    const target = (samples, type = THREE.FloatType, depthTexture = null) =>
      new THREE.WebGLRenderTarget(this.width, this.height, {
        type, format: THREE.RGBAFormat, samples, depthBuffer: true, depthTexture,
        minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, generateMipmaps: false,
      });
    // the window depth at the pixel centres, for the refinement's occlusion-edge test (24 bits,
    // as the desktop's depth textures)
    const centreDepth = () => new THREE.DepthTexture(this.width, this.height,
                                                     THREE.UnsignedIntType);
    const coverage = this.antialias === "coverage";
    const refine = options.refine > 0;
    this.objectTarget = target(coverage ? 0 : 4);
    this.ratioTarget = target(coverage ? 0 : 4);
    if (coverage) {
      // the shading's own depth is the centres' (GLRenderer: CoverageTargets.depth_texture)
      this.shadeTarget = target(0, THREE.FloatType, refine ? centreDepth() : null);
      this.coverTarget = target(4, THREE.UnsignedByteType);
      this.coverScene = new THREE.Scene().add(this.depthMesh(geometry, true));
      this.combineScene = new THREE.Scene().add(fullscreenMesh(fullscreenMaterial(
        scene.programs.coverage, {
          shade: { value: this.shadeTarget.texture },
          cover: { value: this.coverTarget.texture },
        })));
    } else if (refine) {
      // MSAA: the centres' depth drawn by a pass of its own (RefinePass's depth_fbo)
      this.centreTarget = target(0, THREE.UnsignedByteType, centreDepth());
      this.centreScene = new THREE.Scene().add(this.depthMesh(geometry, false));
    }
    this.refinement = null;
    if (refine) {
      const fineObject = new THREE.Mesh(geometry, parts.length > 1 ? plainMaterials
                                                                   : plainMaterials[0]);
      fineObject.frustumCulled = false;
      fineObject.renderOrder = 1;
      const depth = (coverage ? this.shadeTarget : this.centreTarget).depthTexture;
      this.refinement = new RefinePass(
        this.renderer, scene.programs, { ...scene.refine, threshold: options.refine },
        this.width, this.height, this.objectTarget.texture, depth,
        [this.depthMesh(geometry, false), fineObject], this.worldToClip, softwareRenderer(gl));
      // the corners of the object's bounding box (GLRenderer._bounds)
      const { min, max } = scene.bounds;
      this.corners = [0, 1, 2, 3, 4, 5, 6, 7].map((i) => new THREE.Vector3(
        (i & 1 ? max : min)[0], (i & 2 ? max : min)[1], (i & 4 ? max : min)[2]));
    }
    this.display = {
      color_alpha: { value: this.refinement ? this.refinement.texture : this.objectTarget.texture },
      floor_ratio: { value: this.ratioTarget.texture },
      background: { value: new THREE.Vector3() },
      exposure: { value: 1.0 },
      tone_operator: { value: toneOf(scene).operators[options.tonemap] },
    };
    // --exposure auto: each light's metered stops (setLight); a number: those stops
    this.exposureAuto = options.exposure === null;
    this.stops = this.exposureAuto ? 0 : options.exposure;
    // one display pass per backdrop: a uniform grey (plain, none), the photo, or the light's
    // own map drawn per pixel by the backdrop pass (hdri); both maps through BACKGROUND_MAP
    this.photo = options.photo || null;
    this.blur = options.blur ?? 0;
    this.displayScenes = {};
    this.xrDisplayScene = new THREE.Scene().add(fullscreenMesh(fullscreenMaterial(
      scene.programs.display_passthrough, this.display,
      { transparent: true, blending: THREE.NoBlending })));
    this.refining = this.refinement !== null;
    this.setExposure(this.stops);
    this.setBackground(options.background);
    this.dummyCamera = new THREE.Camera();
  }

  // the adaptive supersampling on or off for the frames to come (createViewer draws the
  // first frame without it: its programs' compilation is most of a software rasteriser's
  // first-frame time, and the refined frame follows at once)
  // wait for the GPU to finish what was drawn (a one-pixel read of the canvas)
  finish() {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  // the refinement's programs compiled without blocking (KHR_parallel_shader_compile where
  // the browser has it), while the first frame is drawn
  compileRefinement() {
    if (!this.refinement) return Promise.resolve();
    const f = this.refinement;
    return Promise.all([f.fineScene, f.statsScene, f.totalScene, f.maskScene, f.resolveScene]
      .map((scene) => this.renderer.compileAsync(scene, this.dummyCamera)));
  }

  setRefining(on) {
    this.refining = on && this.refinement !== null;
    this.display.color_alpha.value = this.refining ? this.refinement.texture
                                                   : this.objectTarget.texture;
  }

  displayScene(mode) {
    const key = mode === "photo" || mode === "hdri" ? mode : "plain";
    if (!this.displayScenes[key]) {
      const uniforms = { ...this.display };
      let program = this.scene.programs.display;
      if (key !== "plain") {
        program = this.scene.programs.display_photo;
        const map = key === "photo" ? this.photo : this.backdropTarget().texture;
        uniforms.background_map = { value: map };
      }
      this.displayScenes[key] = new THREE.Scene().add(fullscreenMesh(fullscreenMaterial(
        program, uniforms)));
    }
    return this.displayScenes[key];
  }

  // The light's map behind the object (?background=hdri): its prefiltered levels looked up
  // along each pixel's view ray, at ln λ between the sharpest level (blur 0) and the
  // broadest (blur 1), as prefiltered.glsl interpolates them
  backdropTarget() {
    if (!this.backdrop) {
      const target = new THREE.WebGLRenderTarget(this.width, this.height, {
        type: THREE.HalfFloatType, format: THREE.RGBAFormat, depthBuffer: false,
        minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, generateMipmaps: false,
      });
      const u = this.objectUniforms;
      this.backdropUniforms = {
        clip_to_world: { value: new THREE.Matrix4() },
        eye_position: u.eye,
        prefiltered_levels: u.prefiltered_levels,
        level_log_sharpness: u.level_log_sharpness,
        level_resolution: u.level_resolution,
        level_padded_size: u.level_padded_size,
        blur: { value: this.blur },
      };
      const mat = fullscreenMaterial(this.scene.programs.backdrop, this.backdropUniforms);
      this.backdrop = { target, scene: new THREE.Scene().add(fullscreenMesh(mat)) };
    }
    return this.backdrop.target;
  }

  depthMesh(geometry, color) {
    const mesh = new THREE.Mesh(geometry, material(this.scene.programs.depth, {
      world_to_clip: this.worldToClip }, { colorWrite: color }));
    mesh.frustumCulled = false;
    mesh.renderOrder = 0;
    return mesh;
  }

  setBackground(mode) {
    if (mode === "photo" && !this.photo) throw new Error("this site has no background photo");
    this.backgroundMode = mode;
    const grey = this.scene.plain_grey;
    // the plain backdrop is a display grey: the exposure moves the object, not it
    const g = grey * Math.pow(2, -this.stops);
    this.display.background.value.set(...(mode === "none" ? [0, 0, 0] : [g, g, g]));
    this.floorVisible = mode !== "none";
  }

  // exposure in stops (display.frag's linear scale 2^stops before the tone map)
  setExposure(stops) {
    this.stops = stops;
    this.display.exposure.value = Math.pow(2, stops);
    if (this.backgroundMode !== undefined) this.setBackground(this.backgroundMode);
  }

  setLight(light) {
    const { header } = light;
    const lobes = header.lobes;
    const count = lobes.sharpness.length;
    if (count > MAX_LOBES) throw new Error(`${header.name}: ${count} lobes > ${MAX_LOBES}`);
    const levels = header.sharpness_levels.length;
    if (levels !== this.objectUniforms.level_log_sharpness.value.length) {
      throw new Error(`${header.name}: ${levels} prefiltered levels, the page was made for ` +
        `${this.scene.levels}`);
    }
    // a light exported with another asset (docs/web.md, "A light from another asset"):
    // its lobes and levels are the light's own; the per-vertex hybrid term is recomputed
    // from its SH residual and this asset's transfer vectors; the floor weights need the
    // same direction grid; the floor-bounce light (global illumination) is the other asset's
    const foreign = header.asset_id !== undefined && this.scene.asset_id !== undefined
      ? header.asset_id !== this.scene.asset_id
      : light.textures.residual !== undefined &&
        header.vertices !== this.object.geometry.attributes.in_position.count;
    const run = `prtar export ${this.scene.asset_name || "ASSET.prtar"} --light LIGHT.npz ` +
      "-o SITE (LIGHT.npz: the light this file was exported from)";
    if (this.floorRuns) {
      const r = header.floor_resolution;
      if (!light.textures.floor_weights || r !== this.scene.floor.resolution) {
        throw new Error(`${header.name}: its floor weights are for a direction grid of R = ${r}, ` +
          `this asset's is R = ${this.scene.floor.resolution}; export the light with this ` +
          `asset: ${run}`);
      }
    }
    if (foreign && !header.residual_sh && light.textures.residual) {
      throw new Error(`${header.name}: exported with another asset by an older prtar (no SH ` +
        `residual to recompute its hybrid term from); export it with this asset: ${run}`);
    }
    const axes = this.light.light_lobes.value.fill(0);
    const amp = this.light.light_amplitude.value.fill(0);
    for (let j = 0; j < count; j++) {
      axes.set([...lobes.axes[j], lobes.sharpness[j]], 4 * j);
      amp.set(lobes.amplitude[j], 3 * j);
    }
    this.light.light_count.value = count;
    this.light.floor_radiance.value.fromArray(header.floor_radiance || [0, 0, 0]);
    const note = this.setResidual(light, foreign);
    const { texture, size } = levelStack(light);
    const old = this.objectUniforms.prefiltered_levels.value;
    this.objectUniforms.prefiltered_levels.value = texture;
    if (old) old.dispose();
    this.objectUniforms.level_log_sharpness.value.set(header.sharpness_levels.map(Math.log));
    this.objectUniforms.level_resolution.value.set(header.level_resolution);
    this.objectUniforms.level_padded_size.value = size;
    this.lightName = header.name;
    const metered = toneOf(this.scene).exposure[header.name];
    if (this.exposureAuto && metered !== undefined) this.setExposure(metered);
    if (this.floorRuns) this.updateFloor(light, foreign);
    this.foreignLight = foreign;
    return note;
  }

  // The hybrid diffuse term t · R_lm at every vertex (prtar.web.export.light_container's
  // "residual", the GL renderer's in_transfer attribute); zero for a light without one. A
  // light of another asset: t · R_lm from this asset's transfer vectors (asset.prtw's
  // sh_transfer) and the light's SH residual (its header's residual_sh, truncated to the
  // asset's order as shading.residual_transfer does). → a note for the page, or ""
  setResidual(light, foreign) {
    const geometry = this.object.geometry;
    const count = geometry.attributes.in_position.count;
    const residual = light.textures.residual;
    let data = new Float32Array(3 * count);
    let note = "";
    if (residual && !foreign) {
      data = residual.data;
    } else if (foreign && light.header.residual_sh) {
      const transfer = this.assetTextures && this.assetTextures.sh_transfer;
      if (!transfer) {
        throw new Error(`${light.header.name}: this site has no SH transfer to recompute the ` +
          `light's hybrid term with; export the light with this asset`);
      }
      const [m, c] = transfer.shape;
      const t = transfer.dtype === "float16" ? halfToFloat(transfer.data) : transfer.data;
      const r = light.header.residual_sh;
      for (let i = 0; i < m; i++) {
        for (let k = 0; k < Math.min(c, r.length); k++) {
          const w = t[i * c + k];
          data[3 * i] += w * r[k][0];
          data[3 * i + 1] += w * r[k][1];
          data[3 * i + 2] += w * r[k][2];
        }
      }
      note = "exported with another asset: its hybrid term recomputed for this one" +
        (light.textures.floor_light ? ", the floor's bounce light left out" : "");
    }
    geometry.setAttribute("in_transfer", new THREE.BufferAttribute(data, 3));
    return note;
  }

  // The receivers' ratio for this light (floor.js) into the grid texture (gx, gy), row j =
  // grid row j, as prtar.render.gl.floor.FloorPass.update_light writes it.
  updateFloor(light, foreign = false) {
    const weights = light.textures.floor_weights.data;
    const ratio = floorShadowRatio(this.floorRuns.indptr, this.floorRuns.runs, weights);
    // the object's bounce light on the floor (prtar.render.indirect), when exported with it
    // (another asset's is that asset's: left out)
    const added = foreign ? null : light.textures.floor_light;
    if (added) {
      if (added.data.length !== ratio.length) {
        throw new Error(`${light.header.name}: its floor light is for ${added.data.length / 3} ` +
          `receivers, this asset has ${ratio.length / 3}; export the light with this asset`);
      }
      for (let k = 0; k < ratio.length; k++) ratio[k] = Math.max(ratio[k] + added.data[k], 0);
    }
    this.floorRatio = ratio;
    const data = this.floorGrid.image.data;
    for (let k = 0; k < ratio.length / 3; k++) {
      data.set(ratio.subarray(3 * k, 3 * k + 3), 4 * k);
      data[4 * k + 3] = 1;
    }
    this.floorGrid.needsUpdate = true;
  }

  // a material uniform of one part (0: the first, or the asset's one material)
  setMaterial(name, value, part = 0) {
    const u = this.partUniforms[part][name];
    if (!u) return;
    if (u.value && u.value.isVector4) u.value.set(...value);
    else u.value = value;
  }

  setOrbit(azimuth, elevation, distance) {
    const { eye, target } = orbitEye(this.scene, azimuth, elevation, distance,
                                     this.width, this.height);
    this.camera.position.copy(eye);
    this.target = target;
    this.camera.lookAt(target);
  }

  // prtar.render.gl.layout.depth_range over the object's and the floor grid's bounds
  depthRange() {
    const view = this.camera.matrixWorldInverse;
    const lo = this.scene.bounds.min.slice();
    const hi = this.scene.bounds.max.slice();
    if (this.scene.floor) {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k], this.scene.floor.points_min[k]);
        hi[k] = Math.max(hi[k], this.scene.floor.points_max[k]);
      }
    }
    let zmin = Infinity;
    let zmax = -Infinity;
    const p = new THREE.Vector3();
    for (let i = 0; i < 8; i++) {
      p.set(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
      const z = -p.applyMatrix4(view).z;
      zmin = Math.min(zmin, z);
      zmax = Math.max(zmax, z);
    }
    const extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    const far = Math.max(zmax, 1e-3) * 1.5 + 1e-3;
    const near = Math.max(zmin * 0.5, far * 1e-5, 1e-4 * Math.max(extent, 1e-3));
    return [near, far];
  }

  // base false: the object and floor targets are this camera's already (the refined frame
  // after the first): only the refinement and the display run
  render(base = true) {
    const camera = this.camera;
    camera.updateMatrixWorld();
    const [near, far] = this.depthRange();
    camera.near = near;
    camera.far = far;
    camera.updateProjectionMatrix();
    this.passes(camera.projectionMatrix, camera.matrixWorldInverse, camera.position, base);
    const r = this.renderer;
    if (this.backgroundMode === "hdri") {
      const target = this.backdropTarget();
      this.backdropUniforms.clip_to_world.value.copy(this.worldToClip.value).invert();
      this.backdropUniforms.blur.value = this.blur;
      r.setRenderTarget(target);
      r.render(this.backdrop.scene, this.dummyCamera);
    }
    r.setRenderTarget(null);
    r.setClearColor(0x000000, 0);
    r.clear(true, true, false);
    r.render(this.displayScene(this.backgroundMode), this.dummyCamera);
  }

  // The offscreen passes for a camera: projection and world → eye (4×4, three.js/OpenGL
  // conventions), eye position (world, metres). The targets end up holding the object
  // (premultiplied linear colour, coverage) and the floor ratio, image row 0 first.
  passes(projection, worldToEye, eye, base = true) {
    // the GL renderer's rows-in-image-order projection: y flipped (prtar.render.camera)
    const flip = new THREE.Matrix4().makeScale(1, -1, 1);
    this.worldToClip.value.copy(flip).multiply(projection).multiply(worldToEye);
    this.objectUniforms.eye.value.copy(eye);
    const r = this.renderer;
    const camera = this.dummyCamera; // the shaders take world_to_clip, not three's matrices
    const pass = (target, scene, clear, alpha) => {
      r.setRenderTarget(target);
      r.setClearColor(clear, alpha);
      r.clear(true, true, false);
      if (scene) r.render(scene, camera);
    };
    if (base && this.antialias === "coverage") {
      pass(this.coverTarget, this.coverScene, 0x000000, 0);
      pass(this.shadeTarget, this.objectScene, 0x000000, 0);
      pass(this.objectTarget, this.combineScene, 0x000000, 0);
    } else if (base) {
      pass(this.objectTarget, this.objectScene, 0x000000, 0);
    }
    if (base) pass(this.ratioTarget, this.floorVisible ? this.floorScene : null, 0xffffff, 1);
    if (this.refinement && this.refining) {
      if (this.centreTarget) pass(this.centreTarget, this.centreScene, 0x000000, 0);
      const clip = this.worldToClip.value.clone();
      this.refinement.refine(clip, objectBox(this.corners, clip, this.width, this.height));
    }
  }

  setSize(width, height) {
    if (width === this.width && height === this.height) return;
    this.width = width;
    this.height = height;
    for (const t of [this.objectTarget, this.ratioTarget, this.shadeTarget, this.coverTarget,
                     this.centreTarget, this.backdrop && this.backdrop.target]) {
      if (t) t.setSize(width, height);
    }
    if (this.refinement) this.refinement.setSize(width, height);
  }

  // One WebXR frame (xr.js): the object placed by `objectToView` (its frame, prtar's world,
  // → the XR view), the camera feed seen through where nothing covers it: display.frag's
  // PASSTHROUGH output, α = 1 − ratio (1 − coverage), so the shadow darkens the feed.
  renderXR(projection, objectToView, eye, width, height) {
    const r = this.renderer;
    const xrTarget = r.getRenderTarget();
    this.setSize(width, height);
    r.xr.enabled = false; // offscreen passes: no per-eye camera substitution
    this.passes(projection, objectToView, eye);
    r.xr.enabled = true;
    r.setRenderTarget(xrTarget);
    r.render(this.xrDisplayScene, this.dummyCamera);
  }
}

// Mesa's or ANGLE's CPU rasterisers (prtar.render.gl.GLRenderer.software)
function softwareRenderer(gl) {
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

function uniformVector(values) {
  if (values.length === 4) return new THREE.Vector4(...values);
  if (values.length === 3) return new THREE.Vector3(...values);
  if (values.length === 2) return new THREE.Vector2(...values);
  return new Float32Array(values);
}

async function loadGeometry(url, groups) {
  const gltf = await new GLTFLoader().parseAsync(await fetchBuffer(url), "");
  let mesh = null;
  gltf.scene.traverse((o) => { if (o.isMesh && !mesh) mesh = o; });
  if (!mesh) throw new Error(`${url}: no mesh`);
  const src = mesh.geometry;
  const geometry = new THREE.BufferGeometry();
  const count = src.attributes.position.count;
  geometry.setAttribute("in_position", src.attributes.position);
  geometry.setAttribute("in_normal", src.attributes.normal);
  geometry.setAttribute("in_uv", src.attributes.uv ||
    new THREE.BufferAttribute(new Float32Array(2 * count), 2));
  // a normal-mapped material's tangents (glTF TANGENT convention), zero otherwise as in
  // GLRenderer's vertex buffer
  geometry.setAttribute("in_tangent", src.attributes._tangent ||
    new THREE.BufferAttribute(new Float32Array(4 * count), 4));
  for (let i = 0; i < groups; i++) {
    const a = src.attributes[`_ssdf${i}`];
    if (!a) throw new Error(`${url}: no _SSDF${i} attribute`);
    geometry.setAttribute(`in_c${i}`, a);
  }
  geometry.setIndex(src.index);
  return geometry;
}

async function readLight(buffer, where) {
  const light = await parseContainer(buffer, where);
  if (light.header.format !== "prtar-web-light") throw new Error(`${where}: not a prtar light`);
  return light;
}

function loadImage(url) {
  return new Promise((resolve, reject) => {
    new THREE.TextureLoader().load(url, (tex) => {
      tex.colorSpace = THREE.SRGBColorSpace; // decoded to linear by the sampler
      tex.flipY = false; // row 0 (the photo's top) at t = 0, as the targets hold image rows
      tex.needsUpdate = true;
      resolve(tex);
    }, undefined, () => reject(new Error(`${url}: cannot load the background photo`)));
  });
}

// the viewer's own DOM inside `host`: the canvas, the control panel, the status line and
// the error box (styles in STYLE, once per document); the page's own carry ids
function viewerDom(host, page) {
  if (!document.getElementById("prtar-style")) {
    const style = document.createElement("style");
    style.id = "prtar-style";
    style.textContent = STYLE;
    document.head.append(style);
  }
  host.classList.add("prtar-viewer");
  if (getComputedStyle(host).position === "static") host.style.position = "relative";
  const make = (tag, attrs) => {
    const node = document.createElement(tag);
    if (page) node.id = attrs.class.replace("prtar-", "").replace("canvas", "view");
    for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
    host.append(node);
    return node;
  };
  return {
    canvas: make("canvas", { class: "prtar-canvas", tabindex: "0", role: "img",
                             "aria-label": "3-D view (loading)" }),
    panel: make("div", { class: "prtar-panel" }),
    status: make("div", { class: "prtar-status", role: "status", "aria-live": "polite" }),
    error: make("div", { class: "prtar-error", role: "alert", hidden: "" }),
  };
}

const STYLE = `
.prtar-viewer { overflow: hidden; background: #222; color: #eee;
                font: 13px/1.4 system-ui, sans-serif; }
.prtar-canvas { display: block; outline-offset: -3px; }
.prtar-canvas:focus-visible { outline: 2px solid #fc6; }
.prtar-panel { position: absolute; top: 8px; right: 8px; width: 230px; max-height: calc(100% - 56px);
               overflow: auto; padding: 6px 8px; background: rgba(16, 16, 16, 0.88);
               border-radius: 6px; box-sizing: border-box; }
.prtar-panel.collapsed { width: auto; }
.prtar-panel.collapsed > :not(.prtar-toggle) { display: none; }
.prtar-panel .row { display: flex; justify-content: space-between; align-items: center;
                    margin: 4px 0; gap: 6px; }
.prtar-panel input[type=range] { width: 110px; vertical-align: middle; }
.prtar-panel button { font: inherit; color: #eee; background: #444; border: 1px solid #777;
                      border-radius: 4px; padding: 3px 8px; cursor: pointer; }
.prtar-panel .prtar-toggle { width: 100%; }
.prtar-viewer .drop { margin: 8px 0 4px; padding: 12px 6px; border: 2px dashed #999;
                      border-radius: 6px; text-align: center; color: #ddd; }
.prtar-viewer .drop.over { border-color: #fc6; color: #fc6; }
.prtar-viewer .note, .prtar-viewer .message { color: #ddd; margin-top: 6px; }
.prtar-status { position: absolute; left: 8px; bottom: 6px; padding: 2px 6px; color: #fff;
                background: rgba(0, 0, 0, 0.7); border-radius: 4px; }
.prtar-error { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%);
               width: min(560px, calc(100% - 32px)); max-height: calc(100% - 32px); overflow: auto;
               box-sizing: border-box; padding: 16px 20px; background: #fff; color: #111;
               border-radius: 8px; box-shadow: 0 4px 24px rgba(0, 0, 0, 0.5); }
.prtar-error h2 { margin: 0 0 8px; font-size: 16px; }
.prtar-error table { border-collapse: collapse; margin-top: 8px; font-size: 12px; }
.prtar-error td { padding: 2px 8px 2px 0; vertical-align: top; }
.prtar-error code { font-family: ui-monospace, monospace; }
.prtar-viewer.bare .prtar-panel, .prtar-viewer.bare .prtar-status { display: none; }
`;

// a bad query or option, in the page's centre: what is wrong and the grammar
function showError(dom, error, where) {
  dom.error.replaceChildren();
  const h = document.createElement("h2");
  const p = document.createElement("p");
  if (error instanceof QueryError) {
    h.textContent = `The ${where} has a setting the viewer does not understand`;
    p.textContent = error.message;
    const table = document.createElement("table");
    for (const [key, value, what] of GRAMMAR) {
      const tr = table.insertRow();
      const code = document.createElement("code");
      code.textContent = `${key}=${value}`;
      tr.insertCell().append(code);
      tr.insertCell().textContent = what;
    }
    dom.error.append(h, p, table);
  } else {
    h.textContent = "The viewer could not show this scene";
    p.textContent = error.message;
    dom.error.append(h, p);
  }
  dom.error.hidden = false;
}

// options (createViewer) → the query's grammar: {camera: "orbit:30,25", …} or a query string
function optionsQuery(options) {
  if (typeof options.query === "string") return options.query;
  const q = new URLSearchParams();
  for (const [key] of GRAMMAR) {
    if (options[key] !== undefined && options[key] !== null) q.set(key, String(options[key]));
  }
  return q.toString();
}

// Keyboard orbit and zoom on the focused canvas: ← → azimuth, ↑ ↓ elevation (5° a press),
// + − (or PageUp PageDown) distance (×0.9, ÷0.9), Home the start view
function keyboardOrbit(viewer, controls, home) {
  const offset = new THREE.Vector3();
  viewer.canvas.addEventListener("keydown", (e) => {
    offset.copy(viewer.camera.position).sub(controls.target);
    let distance = offset.length();
    let azimuth = Math.atan2(offset.y, offset.x);
    let elevation = Math.asin(Math.min(Math.max(offset.z / distance, -1), 1));
    const step = THREE.MathUtils.degToRad(5);
    const keys = {
      ArrowLeft: () => { azimuth -= step; },
      ArrowRight: () => { azimuth += step; },
      ArrowUp: () => { elevation = Math.min(elevation + step, 1.5); },
      ArrowDown: () => { elevation = Math.max(elevation - step, -1.5); },
      "+": () => { distance *= 0.9; }, "=": () => { distance *= 0.9; },
      PageUp: () => { distance *= 0.9; },
      "-": () => { distance /= 0.9; }, PageDown: () => { distance /= 0.9; },
    };
    if (e.key === "Home") {
      viewer.setOrbit(...home);
      controls.target.copy(viewer.target);
    } else if (keys[e.key]) {
      keys[e.key]();
      offset.set(Math.cos(elevation) * Math.cos(azimuth), Math.cos(elevation) * Math.sin(azimuth),
                 Math.sin(elevation)).multiplyScalar(distance);
      viewer.camera.position.copy(controls.target).add(offset);
    } else {
      return;
    }
    e.preventDefault();
    controls.update();
    viewer.render();
  });
}

// The viewer inside `element`, as an embedding page calls it (docs/web.md):
//   createViewer(element, { site: "path/to/site/", camera: "orbit:30,25", light: "city",
//                           background: "hdri", material: { roughness: 0.3 }, ui: 0, … })
// options: site (the folder `prtar export` wrote; default the page's own), `query` (a query
// string instead of the keys), any key of GRAMMAR, `material` ({base_color: [r, g, b],
// roughness, metallic}: the first part's uniforms), `page` (the exported page itself: sizes
// follow the window, the controls take their ids). → Promise of the handle (window.prtar's
// shape): {viewer, setLight, screenshot, pixels, render, loadSeconds, …}; on an error the
// element shows it and the promise rejects.
export async function createViewer(element, options = {}) {
  const t0 = performance.now();
  const base = options.site ? String(options.site).replace(/\/?$/, "/") : "";
  const page = !!options.page;
  const dom = viewerDom(element, page);
  const timings = {};
  const mark = (name, since) => { timings[name] = (performance.now() - since) / 1000; };
  dom.status.textContent = "loading…";
  try {
    const sceneStart = performance.now();
    const scene = await (await fetch(`${base}scene.json`)).json();
    const box = page ? null : { width: element.clientWidth || 640,
                                height: element.clientHeight || 480 };
    const query = parseQuery(page ? window.location.search : optionsQuery(options), scene, box);
    if (query.bare) element.classList.add("bare");
    const first = query.light || scene.lights[0];
    // every file at once: the asset's geometry and textures, the first light, the photo
    const fetchStart = performance.now();
    const [assetBuffer, geometry, lightBuffer, photo] = await Promise.all([
      fetchBuffer(`${base}asset.prtw`),
      loadGeometry(`${base}asset.glb`, scene.ssdf_groups),
      fetchBuffer(`${base}lights/${first}.prtw`),
      scene.background ? loadImage(`${base}${scene.background}`) : null,
    ]);
    mark("fetch_s", fetchStart);
    const decodeStart = performance.now();
    const [asset, firstLight] = await Promise.all([
      parseContainer(assetBuffer, "asset.prtw"), readLight(lightBuffer, `lights/${first}.prtw`)]);
    mark("decode_s", decodeStart);
    const lights = { [first]: firstLight };
    const drawStart = performance.now();
    const viewer = new Viewer(scene, asset.textures, geometry, { ...query, photo,
                                                                   canvas: dom.canvas });
    viewer.assetTextures = asset.textures;
    mark("viewer_s", drawStart);
    viewer.setLight(lights[first]);
    mark("light_s", drawStart);
    viewer.setOrbit(...query.orbit);
    if (options.material) {
      const m = options.material;
      if (m.base_color) viewer.setMaterial("m_base_color", [...m.base_color.slice(0, 3), 1]);
      if (m.roughness !== undefined) viewer.setMaterial("m_roughness", +m.roughness);
      if (m.metallic !== undefined) viewer.setMaterial("m_metallic", +m.metallic);
    }
    const controls = new OrbitControls(viewer.camera, viewer.canvas);
    controls.target.copy(viewer.target);
    controls.update();
    controls.addEventListener("change", () => viewer.render());
    keyboardOrbit(viewer, controls, query.orbit);
    if (!query.fixedSize) {
      const resize = () => {
        const width = page ? window.innerWidth : element.clientWidth;
        const height = page ? window.innerHeight : element.clientHeight;
        if (!width || !height) return;
        const ratio = query.pixelRatio;
        viewer.renderer.setSize(width, height);
        viewer.canvasWidth = Math.round(width * ratio);
        viewer.canvasHeight = Math.round(height * ratio);
        viewer.setSize(viewer.canvasWidth, viewer.canvasHeight);
        viewer.camera.aspect = viewer.width / viewer.height;
        viewer.render();
      };
      if (page) window.addEventListener("resize", resize);
      else new ResizeObserver(resize).observe(element);
    }
    // the first frame without the refinement, then the refined one (setRefining)
    // (each timed to a one-pixel read, which waits for the GPU process to finish the frame:
    // the draw calls only queue it)
    const refine = viewer.refining;
    viewer.setRefining(false);
    viewer.render();
    mark("first_draw_s", drawStart);
    const compiled = refine ? viewer.compileRefinement() : null;
    viewer.finish();
    mark("first_finish_s", drawStart);
    timings.scene_s = (fetchStart - sceneStart) / 1000;
    const loadSeconds = (performance.now() - t0) / 1000;
    timings.first_frame_s = loadSeconds;
    timings.navigation_first_frame_s = performance.now() / 1000;
    if (refine) {
      await new Promise((resolve) => setTimeout(resolve, 0)); // the page may show it
      const refineStart = performance.now();
      await compiled;
      mark("refine_compiled_s", refineStart);
      viewer.setRefining(true);
      viewer.render(false);
      viewer.finish();
      mark("refined_draw_s", refineStart);
    }
    timings.complete_s = (performance.now() - t0) / 1000;
    timings.navigation_complete_s = performance.now() / 1000;
    const describe = () => {
      dom.canvas.setAttribute("aria-label", `3-D view of the exported asset lit by the light ` +
        `${viewer.lightName}. Drag, or focus it and use the arrow keys, to orbit; scroll or ` +
        `+ and − to zoom.`);
    };
    const handle = {
      viewer,
      element,
      loadSeconds,
      timings,
      // from the navigation's start (the page, the bundle and all of the above) to the
      // first frame; timings.navigation_complete_s to the refined one
      readySeconds: timings.navigation_first_frame_s,
      render: () => viewer.render(),
      pixels: () => viewer.canvas.toDataURL("image/png"),
      // the canvas at its size as a PNG Blob
      screenshot: () => new Promise((resolve) => viewer.canvas.toBlob(resolve, "image/png")),
      fps: (seconds = 3) => measureFps(viewer, seconds),
      lights,
      setLight: async (name) => {
        lights[name] = lights[name] ||
          await readLight(await fetchBuffer(`${base}lights/${name}.prtw`), `lights/${name}.prtw`);
        viewer.setLight(lights[name]);
        viewer.render();
        handle.status();
      },
      // the status line: the light shown, how many the page has, how long it took to load
      status: (note = "") => {
        const count = Object.keys(lights).length;
        const others = scene.lights.filter((n) => !(n in lights)).length;
        dom.status.textContent = `light: ${viewer.lightName} · ${count + others} light(s) · ` +
          `loaded in ${loadSeconds.toFixed(2)} s${note ? ` · ${note}` : ""}`;
        describe();
      },
    };
    if (page) window.prtar = handle;
    if (!query.bare) {
      buildUI(viewer, scene, lights, dom, handle, {
        readLight, parseContainer, xrSupported, startXR, ids: page,
      });
    }
    handle.status();
    element.dataset.ready = "1";
    if (page) document.body.dataset.ready = "1";
    element.dispatchEvent(new CustomEvent("load", { detail: handle }));
    return handle;
  } catch (error) {
    dom.status.textContent = `error: ${error.message}`;
    showError(dom, error, page ? "page's address (after the ?)" : "viewer's settings");
    element.dataset.ready = "error";
    if (page) document.body.dataset.ready = "error";
    console.error(error);
    element.dispatchEvent(new CustomEvent("error", { detail: error }));
    throw error;
  }
}

// <prtar-viewer src="site/" light="city" camera="orbit:30,25" background="hdri" …>: the
// viewer in an element of its own size (default 640 × 480), its attributes the query's keys;
// `viewer.ready` is the promise of createViewer's handle
class PrtarViewerElement extends HTMLElement {
  connectedCallback() {
    if (this.ready) return;
    if (!this.style.display) this.style.display = "block";
    if (!this.style.width && !this.clientWidth) this.style.width = "640px";
    if (!this.style.height && !this.clientHeight) this.style.height = "480px";
    const options = { site: this.getAttribute("src") || "" };
    for (const [key] of GRAMMAR) {
      if (this.hasAttribute(key)) options[key] = this.getAttribute(key);
    }
    this.ready = createViewer(this, options);
    this.ready.catch(() => {}); // shown in the element; the caller may await ready
  }
}
if (typeof customElements !== "undefined" && !customElements.get("prtar-viewer")) {
  customElements.define("prtar-viewer", PrtarViewerElement);
}

// requestAnimationFrame timing: frames drawn (each a full render) over `seconds`. Each frame
// ends with a one-pixel read of the canvas, which waits for the GPU (process) to finish it:
// without it the browser queues frames faster than a software rasteriser draws them, and the
// count measures the queue, not the drawing.
function measureFps(viewer, seconds) {
  const gl = viewer.renderer.getContext();
  const pixel = new Uint8Array(4);
  return new Promise((resolve) => {
    const times = [];
    const step = (now) => {
      viewer.camera.position.applyAxisAngle(new THREE.Vector3(0, 0, 1), 0.01);
      viewer.camera.lookAt(viewer.target);
      viewer.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      times.push(now);
      if (now - times[0] < seconds * 1000) requestAnimationFrame(step);
      else {
        const dt = (times[times.length - 1] - times[0]) / 1000;
        resolve({ frames: times.length - 1, seconds: dt, fps: (times.length - 1) / dt });
      }
    };
    requestAnimationFrame(step);
  });
}


// the exported page itself (index.html's <div id="prtar-page">)
const pageHost = typeof document !== "undefined" && document.getElementById("prtar-page");
if (pageHost) createViewer(pageHost, { page: true }).catch(() => {});
