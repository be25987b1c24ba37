// The page's controls: a chooser for every exported light, material sliders (base colour,
// roughness, metallic: uniforms of the ggx material snippet, applied live; for an asset of
// several parts, those of the part a chooser picks), the background
// (plain, photo, none), a drop zone for another exported light file, and WebXR where offered.
import { toneOf } from "./query.js";

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "text") node.textContent = v;
    else node.setAttribute(k, v);
  }
  node.append(...children);
  return node;
}

function row(label, control) {
  return el("label", { class: "row" }, el("span", { text: label }), control);
}

const toHex = (rgb) => "#" + rgb.map((v) =>
  Math.round(Math.pow(Math.min(Math.max(v, 0), 1), 1 / 2.2) * 255).toString(16).padStart(2, "0"),
).join("");
const fromHex = (hex) => [1, 3, 5].map((i) => Math.pow(parseInt(hex.slice(i, i + 2), 16) / 255, 2.2));

export function buildUI(viewer, scene, lights, api) {
  const panel = document.getElementById("panel");
  const message = el("div", { class: "message" });
  const say = (text) => { message.textContent = text; };

  // lights
  const chooser = el("select", { id: "light" });
  const addOption = (name) => {
    if ([...chooser.options].some((o) => o.value === name)) return;
    chooser.append(el("option", { value: name, text: name }));
  };
  scene.lights.forEach(addOption);
  chooser.value = viewer.lightName;
  chooser.addEventListener("change", async () => {
    try {
      await window.prtar.setLight(chooser.value);
      showStops();
      say(`light: ${chooser.value}`);
    } catch (e) { say(e.message); }
  });
  panel.append(row("light", chooser));

  // material sliders (ggx: glTF metallic-roughness), for one part at a time when the asset
  // has several (a chooser picks the part; the sliders show and set that part's uniforms)
  const parts = (scene.parts || []).length > 1 ? scene.parts : null;
  const sliders = el("div", { id: "material" });
  const showPart = (k) => {
    sliders.replaceChildren();
    const entry = parts ? parts[k].material : scene.material;
    if (entry.model !== "ggx") {
      sliders.append(el("div", { text: `material: ${entry.model} (no sliders)` }));
      return;
    }
    const now = viewer.partUniforms[k];
    const base = now.m_base_color.value;
    const colour = el("input", { type: "color", id: "base_color", value: toHex([base.x, base.y, base.z]) });
    colour.addEventListener("input", () => {
      viewer.setMaterial("m_base_color", [...fromHex(colour.value), 1], k);
      viewer.render();
    });
    sliders.append(row("base colour", colour));
    const [lo, hi] = entry.uniforms.m_ggx_range;
    for (const [name, key, min, max] of [["roughness", "m_roughness", lo, hi],
                                         ["metallic", "m_metallic", 0, 1]]) {
      const value = el("output", { text: now[key].value.toFixed(2) });
      const slider = el("input", { type: "range", id: name, min, max, step: 0.01, value: now[key].value });
      slider.addEventListener("input", () => {
        viewer.setMaterial(key, +slider.value, k);
        value.textContent = (+slider.value).toFixed(2);
        viewer.render();
      });
      sliders.append(row(name, el("span", {}, slider, value)));
    }
  };
  if (parts) {
    const part = el("select", { id: "part" });
    parts.forEach((p, k) => part.append(el("option", { value: k, text: p.name || `part ${k}` })));
    part.addEventListener("change", () => showPart(+part.value));
    panel.append(row("part", part));
  }
  panel.append(sliders);
  showPart(0);

  // exposure (stops; display.frag's linear scale 2^stops before the tone map): the metered
  // stops of each light until the slider moves, then the slider's
  const stops = el("output", { text: viewer.stops.toFixed(2) });
  const exposure = el("input", { type: "range", id: "exposure", min: -16, max: 16, step: 0.05,
                                 value: viewer.stops });
  exposure.addEventListener("input", () => {
    viewer.exposureAuto = false;
    viewer.setExposure(+exposure.value);
    stops.textContent = (+exposure.value).toFixed(2);
    viewer.render();
  });
  const showStops = () => {
    exposure.value = viewer.stops;
    stops.textContent = viewer.stops.toFixed(2);
  };
  panel.append(row("exposure", el("span", {}, exposure, stops)));

  // tone mapping (prtar render --tonemap)
  const operators = toneOf(scene).operators;
  const tonemap = el("select", { id: "tonemap" });
  for (const name of Object.keys(operators)) tonemap.append(el("option", { value: name, text: name }));
  tonemap.value = Object.keys(operators).find((k) => operators[k] === viewer.display.tone_operator.value);
  tonemap.addEventListener("change", () => {
    viewer.display.tone_operator.value = operators[tonemap.value];
    viewer.render();
  });
  panel.append(row("tone", tonemap));

  // background
  const background = el("select", { id: "background" });
  for (const mode of ["plain", ...(scene.background ? ["photo"] : []), "none"]) {
    background.append(el("option", { value: mode, text: mode }));
  }
  background.value = viewer.backgroundMode;
  background.addEventListener("change", () => {
    if ((background.value === "photo") !== (viewer.backgroundMode === "photo")) {
      const q = new URLSearchParams(window.location.search);
      q.set("background", background.value);
      window.location.search = q.toString(); // another display program: reload
      return;
    }
    viewer.setBackground(background.value);
    viewer.render();
  });
  panel.append(row("background", background));

  // drop zone: another light file written by `prtar export` (lights/NAME.prtw)
  const zone = el("div", { id: "drop", class: "drop", text: "drop a light file (.prtw) here" });
  const accept = async (file) => {
    try {
      const light = await api.parseContainer(await file.arrayBuffer(), file.name);
      if (light.header.format !== "prtar-web-light") throw new Error(`${file.name}: not a light`);
      const name = light.header.name || file.name.replace(/\.prtw$/, "");
      lights[name] = light;
      viewer.setLight(light);
      viewer.render();
      addOption(name);
      chooser.value = name;
      say(`light: ${name} (from ${file.name})`);
    } catch (e) { say(e.message); }
  };
  for (const target of [zone, document.body]) {
    target.addEventListener("dragover", (e) => { e.preventDefault(); zone.classList.add("over"); });
    target.addEventListener("dragleave", () => zone.classList.remove("over"));
    target.addEventListener("drop", (e) => {
      e.preventDefault();
      zone.classList.remove("over");
      if (e.dataTransfer.files.length) accept(e.dataTransfer.files[0]);
    });
  }
  const picker = el("input", { type: "file", accept: ".prtw", id: "light_file" });
  picker.addEventListener("change", () => picker.files.length && accept(picker.files[0]));
  panel.append(zone, picker);
  window.prtar.acceptLight = accept;

  // WebXR immersive-ar, only where the browser offers it
  api.xrSupported().then((ok) => {
    if (!ok) {
      panel.append(el("div", { class: "note", text: "WebXR immersive-ar: not offered here" }));
      return;
    }
    const button = el("button", { id: "xr", text: "view in AR" });
    button.addEventListener("click", () => api.startXR(viewer).catch((e) => say(e.message)));
    panel.append(button);
  });
  panel.append(message);
}
