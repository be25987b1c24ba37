// WebXR immersive-ar (where the browser offers it): hit-test the floor, place the object there
// on select, and draw it lit by the exported light, its shadow darkening the camera's view.
// Not testable in headless Chromium (no XR device): docs/web.md says what was and was not run.
import * as THREE from "three";

export async function xrSupported() {
  try {
    return !!(navigator.xr && await navigator.xr.isSessionSupported("immersive-ar"));
  } catch {
    return false;
  }
}

// +Z up (prtar's world) → +Y up (XR's local-floor space): −90° about x (prtar.web.gltf)
const Z_UP_TO_Y_UP = new THREE.Matrix4().makeRotationX(-Math.PI / 2);

export async function startXR(viewer) {
  const session = await navigator.xr.requestSession("immersive-ar", {
    requiredFeatures: ["hit-test", "local-floor"],
  });
  const renderer = viewer.renderer;
  renderer.xr.enabled = true;
  renderer.xr.setReferenceSpaceType("local-floor");
  await renderer.xr.setSession(session);
  const space = await session.requestReferenceSpace("viewer");
  const hitSource = await session.requestHitTestSource({ space });
  const placement = new THREE.Matrix4().copy(Z_UP_TO_Y_UP);
  let hit = null;
  let placed = false;
  session.addEventListener("select", () => {
    if (hit) {
      placement.fromArray(hit.transform.matrix).multiply(Z_UP_TO_Y_UP);
      placed = true;
    }
  });
  viewer.setBackground("plain"); // the floor pass on: its ratio becomes the feed's α
  renderer.setAnimationLoop((time, frame) => {
    if (!frame) return;
    const refSpace = renderer.xr.getReferenceSpace();
    const hits = frame.getHitTestResults(hitSource);
    if (hits.length) hit = hits[0].getPose(refSpace);
    if (!placed && hit) placement.fromArray(hit.transform.matrix).multiply(Z_UP_TO_Y_UP);
    const pose = frame.getViewerPose(refSpace);
    if (!pose) return;
    const view = pose.views[0];
    // object frame (prtar world) → clip: projection × view × placement
    const toView = new THREE.Matrix4().fromArray(view.transform.inverse.matrix).multiply(placement);
    const projection = new THREE.Matrix4().fromArray(view.projectionMatrix);
    const eye = new THREE.Vector3(0, 0, 0).applyMatrix4(new THREE.Matrix4().copy(toView).invert());
    const layer = session.renderState.baseLayer;
    const viewport = layer.getViewport(view);
    viewer.renderXR(projection, toView, eye, viewport.width, viewport.height);
  });
  session.addEventListener("end", () => {
    renderer.setAnimationLoop(null);
    renderer.xr.enabled = false;
    viewer.setSize(viewer.canvasWidth, viewer.canvasHeight);
    viewer.render();
  });
}
