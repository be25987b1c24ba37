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
    const Type = { float16: Uint16Array, float32: Float32Array, int32: Int32Array }[entry.dtype];
    if (!Type) throw new Error(`${where}: texture ${name} has dtype ${entry.dtype}`);
    const data = new Type(buffer, start, entry.length / Type.BYTES_PER_ELEMENT);
    textures[name] = { ...entry, data };
  }
  return { header, textures };
}
