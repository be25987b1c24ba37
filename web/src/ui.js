// The viewer's controls, in a panel that collapses (collapsed at first on a narrow screen):
// a chooser for every exported light, material sliders (base colour, roughness, metallic:
// uniforms of the ggx material snippet, applied live; for an asset of several parts, those
// of the part a chooser picks), exposure, tone mapping, the background (plain, photo, none,
// hdri: the light's own map, with its blur), a screenshot button, a drop zone for another
// light file, and WebXR where offered.
import { toneOf } from "./query.js";

// the page's controls carry ids (its tests and links use them); an embedded viewer's a
// data-control attribute only, so that two viewers on one page do not share ids
let useIds = true;

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "text") node.textContent = v;
    else if (k === "id") {
      node.dataset.control = v;
      if (useIds) node.id = v;
    } else node.setAttribute(k, v);
  }
  node.append(...children);
  return node;
}

// the first bytes of a dropped file that is not a light in its web form → what to run
const HDR_MAGIC = ["#?RADIANCE", "#?RGBE"];
function notALight(bytes, name, scene) {
  const text = String.fromCharCode(...bytes.subarray(0, 10));
  const stem = name.replace(/\.[^.]*$/, "") || "light";
  const asset = scene.asset_name || "ASSET.prtar";
  const exportIt = (light) => `prtar export ${asset} --light ${light} -o SITE, then drop ` +
    `SITE/lights/${stem}.prtw here`;
  if (HDR_MAGIC.some((m) => text.startsWith(m)) ||
      (bytes[0] === 0x76 && bytes[1] === 0x2f && bytes[2] === 0x31 && bytes[3] === 0x01)) {
    return `${name} is an HDR image, not a light yet: run prtar light ${name} -o ${stem}.npz, ` +
      `then ${exportIt(`${stem}.npz`)}`;
  }
  if (bytes[0] === 0x50 && bytes[1] === 0x4b && bytes[2] === 0x03 && bytes[3] === 0x04) {
    return `${name} is a prtar light file; the page takes its web form: run ${exportIt(name)}` +
      " (any asset's export works)";
  }
  return null;
}

function row(label, control) {
  return el("label", { class: "row" }, el("span", { text: label }), control);
}

const toHex = (rgb) => "#" + rgb.map((v) =>
  Math.round(Math.pow(Math.min(Math.max(v, 0), 1), 1 / 2.2) * 255).toString(16).padStart(2, "0"),
).join("");
const fromHex = (hex) => [1, 3, 5].map((i) => Math.pow(parseInt(hex.slice(i, i + 2), 16) / 255, 2.2));

export function buildUI(viewer, scene, lights, dom, handle, api) {
  useIds = api.ids !== false;
  const panel = dom.panel;
  const message = el("div", { class: "message", "aria-live": "polite" });
  const say = (text) => { message.textContent = text; };

  // the panel's toggle: open on a wide screen, collapsed on a narrow one (a phone)
  const body = el("div", { class: "prtar-body", id: "panel_body" });
  const toggle = el("button", { class: "prtar-toggle", id: "panel_toggle", type: "button",
                                "aria-controls": "panel_body" });
  const setOpen = (open) => {
    panel.classList.toggle("collapsed", !open);
    toggle.setAttribute("aria-expanded", String(open));
    toggle.textContent = open ? "hide controls" : "controls";
  };
  toggle.addEventListener("click", () => setOpen(panel.classList.contains("collapsed")));
  setOpen(!window.matchMedia("(max-width: 600px)").matches);
  panel.append(toggle, body);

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
      await handle.setLight(chooser.value);
      showStops();
      say(`light: ${chooser.value}`);
    } catch (e) { say(e.message); }
  });
  body.append(row("light", chooser));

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
    body.append(row("part", part));
  }
  body.append(sliders);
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
  body.append(row("exposure", el("span", {}, exposure, stops)));

  // tone mapping (prtar render --tonemap)
  const operators = toneOf(scene).operators;
  const tonemap = el("select", { id: "tonemap" });
  for (const name of Object.keys(operators)) tonemap.append(el("option", { value: name, text: name }));
  tonemap.value = Object.keys(operators).find((k) => operators[k] === viewer.display.tone_operator.value);
  tonemap.addEventListener("change", () => {
    viewer.display.tone_operator.value = operators[tonemap.value];
    viewer.render();
  });
  body.append(row("tone", tonemap));

  // background, and the hdri backdrop's blur (shown with it)
  const background = el("select", { id: "background" });
  for (const mode of ["plain", ...(scene.background ? ["photo"] : []), "hdri", "none"]) {
    background.append(el("option", { value: mode, text: mode }));
  }
  background.value = viewer.backgroundMode;
  const blur = el("input", { type: "range", id: "blur", min: 0, max: 1, step: 0.01,
                             value: viewer.blur, "aria-label": "backdrop blur" });
  const blurRow = row("blur", blur);
  blurRow.hidden = viewer.backgroundMode !== "hdri";
  background.addEventListener("change", () => {
    viewer.setBackground(background.value);
    blurRow.hidden = background.value !== "hdri";
    viewer.render();
  });
  blur.addEventListener("input", () => {
    viewer.blur = +blur.value;
    viewer.render();
  });
  body.append(row("background", background), blurRow);

  // screenshot: the canvas at its size as a PNG download
  const shot = el("button", { id: "screenshot", type: "button", text: "screenshot (PNG)" });
  shot.addEventListener("click", async () => {
    const blob = await handle.screenshot();
    const link = el("a", { href: URL.createObjectURL(blob),
                           download: `prtar-${viewer.lightName}.png` });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
    say(`screenshot: ${viewer.canvas.width} × ${viewer.canvas.height} PNG`);
  });
  body.append(shot);

  // drop zone: a light file written by `prtar export` (lights/NAME.prtw), this asset's or
  // another's (viewer.setLight says what it recomputes); other files get what to run
  const zone = el("div", { id: "drop", class: "drop", text: "drop a light file (.prtw) here" });
  const accept = async (file) => {
    try {
      const buffer = await file.arrayBuffer();
      const advice = notALight(new Uint8Array(buffer, 0, Math.min(16, buffer.byteLength)),
                               file.name, scene);
      if (advice) throw new Error(advice);
      const light = await api.parseContainer(buffer, file.name);
      if (light.header.format !== "prtar-web-light") {
        throw new Error(`${file.name} is a prtar web file but not a light (a site's ` +
          "lights/NAME.prtw is one)");
      }
      const name = light.header.name || file.name.replace(/\.prtw$/, "");
      const note = viewer.setLight(light);
      lights[name] = light;
      viewer.render();
      addOption(name);
      chooser.value = name;
      showStops();
      say(`light: ${name} (from ${file.name})${note ? `; ${note}` : ""}`);
      handle.status(`dropped ${file.name}`);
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
  const picker = el("input", { type: "file", id: "light_file",
                               "aria-label": "light file (.prtw)" });
  picker.addEventListener("change", () => picker.files.length && accept(picker.files[0]));
  body.append(zone, picker);
  handle.acceptLight = accept;

  // WebXR immersive-ar, only where the browser offers it
  api.xrSupported().then((ok) => {
    if (!ok) {
      body.append(el("div", { class: "note", text: "WebXR immersive-ar: not offered here" }));
      return;
    }
    const button = el("button", { id: "xr", type: "button", text: "view in AR" });
    button.addEventListener("click", () => api.startXR(viewer).catch((e) => say(e.message)));
    body.insertBefore(button, message);
  });
  body.append(message);
}
