// The page's query, the grammar of `prtar render` (GRAMMAR, shown with a bad query's error):
//   ?camera=orbit:AZ,EL[,DIST]&size=WxH&background=plain|none|photo|hdri&blur=B&light=NAME
//   &antialias=auto|msaa|coverage&refine=T&exposure=auto|STOPS&tonemap=neutral|agx|clip|reinhard
//   &ui=0
// exposure auto: the stops `prtar export` metered for each light (scene.json's tone.exposure).
// An embedding page (createViewer, <prtar-viewer>) gives the same keys as options or
// attributes; `box` is then its element's size in CSS pixels (the window's for the page).
export const GRAMMAR = [
  ["camera", "orbit:AZ,EL[,DIST]", "azimuth and elevation in degrees, distance in metres"],
  ["size", "WxH", "a fixed canvas of W × H pixels, e.g. 640x480 (default: the window)"],
  ["background", "plain | none | photo | hdri", "backdrop (hdri: the light's own map)"],
  ["blur", "0 … 1", "the hdri backdrop's blur: 0 the light's sharpest level, 1 its broadest"],
  ["light", "NAME", "one of the exported lights"],
  ["antialias", "auto | msaa | coverage", "anti-aliasing"],
  ["refine", "T ≥ 0", "adaptive supersampling threshold (0: off)"],
  ["exposure", "auto | STOPS", "auto: the metered exposure; else stops within ±64"],
  ["tonemap", "neutral | agx | clip | reinhard", "tone mapping (default: the export's)"],
  ["ui", "0", "hide the controls"],
];

export class QueryError extends Error {}

export function parseQuery(search, scene, box = null) {
  try {
    return parse(search, scene, box);
  } catch (e) {
    throw new QueryError(e.message);
  }
}

function parse(search, scene, box) {
  const q = new URLSearchParams(search);
  const out = { orbit: [30, 25, null], background: scene.background ? "photo" : "plain" };
  const camera = q.get("camera");
  if (camera !== null) {
    const m = /^orbit:(.*)$/.exec(camera);
    const values = m ? m[1].split(",").map(Number) : [];
    if (!m || ![2, 3].includes(values.length) || values.some((v) => !Number.isFinite(v)) ||
        (values.length === 3 && !(values[2] > 0))) {
      throw new Error(`camera must be orbit:AZ,EL[,DIST] with DIST > 0, got ${camera}`);
    }
    out.orbit = [values[0], values[1], values.length === 3 ? values[2] : null];
  }
  const size = q.get("size");
  if (size !== null) {
    const m = /^(\d+)x(\d+)$/i.exec(size);
    if (!m || +m[1] < 1 || +m[2] < 1 || +m[1] * +m[2] > 8192 * 8192) {
      throw new Error(`size must be WxH, e.g. 640x480, got ${size}`);
    }
    out.width = +m[1];
    out.height = +m[2];
    out.fixedSize = true;
    out.pixelRatio = 1; // WxH canvas pixels, as `prtar render --size`
  } else {
    out.width = box ? box.width : window.innerWidth;
    out.height = box ? box.height : window.innerHeight;
    out.fixedSize = false; // follows the window
    out.pixelRatio = window.devicePixelRatio || 1;
  }
  const background = q.get("background");
  if (background !== null) {
    if (!["plain", "none", "photo", "hdri"].includes(background)) {
      throw new Error(`background must be plain, none, photo or hdri, got ${background}`);
    }
    if (background === "photo" && !scene.background) {
      throw new Error("background=photo: the site was exported without --background");
    }
    out.background = background;
  }
  const blur = q.get("blur");
  out.blur = 0;
  if (blur !== null) {
    if (!/^\d+(\.\d*)?$|^\.\d+$/.test(blur) || +blur > 1) {
      throw new Error(`blur must be a number from 0 to 1, got ${blur}`);
    }
    out.blur = +blur;
  }
  const light = q.get("light");
  if (light !== null) {
    if (!scene.lights.includes(light)) {
      throw new Error(`light ${light} is not one of ${scene.lights.join(", ")}`);
    }
    out.light = light;
  }
  out.antialias = q.get("antialias") || "auto";
  if (!["auto", "msaa", "coverage"].includes(out.antialias)) {
    throw new Error(`antialias must be auto, msaa or coverage, got ${out.antialias}`);
  }
  // prtar render --refine T: the adaptive supersampling's threshold (0: off)
  const refine = q.get("refine");
  out.refine = scene.refine.threshold;
  if (refine !== null) {
    if (!/^\d+(\.\d*)?$|^\.\d+$/.test(refine)) {
      throw new Error(`refine must be a number ≥ 0 (0: off), got ${refine}`);
    }
    out.refine = +refine;
  }
  // prtar render --exposure auto|STOPS, --tonemap OPERATOR
  const exposure = q.get("exposure");
  out.exposure = null; // auto
  if (exposure !== null && exposure !== "auto") {
    const stops = Number(exposure);
    if (exposure.trim() === "" || !Number.isFinite(stops) || Math.abs(stops) > 64) {
      throw new Error(`exposure must be auto or a number of stops within ±64, got ${exposure}`);
    }
    out.exposure = stops;
  }
  const operators = Object.keys(toneOf(scene).operators);
  out.tonemap = q.get("tonemap") || toneOf(scene).operator;
  if (!operators.includes(out.tonemap)) {
    throw new Error(`tonemap must be ${operators.join(", ")}, got ${out.tonemap}`);
  }
  out.bare = q.get("ui") === "0";
  return out;
}

// scene.json's tone (prtar.web.export: the operator, display.frag's index of each, and each
// light's metered exposure in stops); a site without one is clipped at 0 stops
export function toneOf(scene) {
  return scene.tone || { operator: "clip", operators: { clip: 0, reinhard: 1 }, exposure: {} };
}
