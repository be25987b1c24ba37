// The prtar web container (prtar.web.container): "PRTW", uint32 version, uint32 JSON length,
// the JSON header, then the textures' bytes (offsets from the header's end, 4-byte aligned).
export const VERSION = 1;

export function parseContainer(buffer, where = "file") {
  const view = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, Math.min(4, buffer.byteLength)));
  if (buffer.byteLength < 12 || magic !== "PRTW") {
    throw new Error(`${where}: not a prtar web file (no PRTW header)`);
  }
  const version = view.getUint32(4, true);
  if (version !== VERSION) {
    throw new Error(`${where}: container version ${version} (this viewer reads ${VERSION})`);
  }
  const length = view.getUint32(8, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 12, length)));
  const base = 12 + length;
  const textures = {};
  for (const [name, entry] of Object.entries(header.textures || {})) {
    const start = base + entry.offset;
    if (start + entry.length > buffer.byteLength) {
      throw new Error(`${where}: truncated (texture ${name})`);
    }
    const data =
      entry.dtype === "float16"
        ? new Uint16Array(buffer, start, entry.length / 2)
        : new Float32Array(buffer, start, entry.length / 4);
    textures[name] = { ...entry, data };
  }
  return { header, textures };
}
