// The prtar web container (prtar.web.container): "PRTW", uint32 version, uint32 JSON length,
// the JSON header, then the textures' bytes (offsets from the header's end, 4-byte aligned).
// A texture with codec "delta-deflate" is inflated by the browser's DecompressionStream, its
// byte planes joined and its deltas summed back along its axes (lossless).
export const VERSION = 2;
const READABLE = [1, 2];

const TYPES = { float16: Uint16Array, float32: Float32Array, int32: Int32Array };
const UNSIGNED = { 1: Uint8Array, 2: Uint16Array, 4: Uint32Array };

async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// byte planes (all elements' byte 0, then byte 1, …) → little-endian elements
function joinPlanes(planes, size) {
  if (size === 1) return planes;
  const n = planes.length / size;
  const out = new Uint8Array(planes.length);
  for (let b = 0; b < size; b++) {
    const plane = planes.subarray(b * n, (b + 1) * n);
    for (let i = 0; i < n; i++) out[i * size + b] = plane[i];
  }
  return out;
}

// running sums along `axis` of a C-order array of `shape`, in place, wrapping at the
// unsigned type's width (the typed array's own stores wrap)
function prefixSum(values, shape, axis) {
  const n = shape[axis];
  if (n <= 1) return;
  let stride = 1;
  for (let k = axis + 1; k < shape.length; k++) stride *= shape[k];
  const block = n * stride;
  for (let start = 0; start < values.length; start += block) {
    for (let i = start + stride; i < start + block; i += stride) {
      for (let j = 0; j < stride; j++) values[i + j] += values[i + j - stride];
    }
  }
}

async function decode(bytes, entry, where, name) {
  const Type = TYPES[entry.dtype];
  const size = Type.BYTES_PER_ELEMENT;
  let planes;
  try {
    planes = await inflate(bytes);
  } catch (e) {
    throw new Error(`${where}: texture ${name} does not inflate (${e.message})`);
  }
  if (planes.length !== entry.raw_length) throw new Error(`${where}: texture ${name} is damaged`);
  const joined = joinPlanes(planes, size);
  const values = new UNSIGNED[size](joined.buffer, 0, joined.length / size);
  for (const axis of [...entry.axes].reverse()) prefixSum(values, entry.shape, axis);
  return new Type(joined.buffer, 0, joined.length / size);
}

// → Promise of { header, textures: name → {kind, shape, dtype, data} }
export async function parseContainer(buffer, where = "file") {
  const view = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, Math.min(4, buffer.byteLength)));
  if (buffer.byteLength < 12 || magic !== "PRTW") {
    throw new Error(`${where}: not a prtar web file (no PRTW header)`);
  }
  const version = view.getUint32(4, true);
  if (!READABLE.includes(version)) {
    throw new Error(`${where}: container version ${version} (this viewer reads ${VERSION})`);
  }
  const length = view.getUint32(8, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 12, length)));
  const base = 12 + length;
  const textures = {};
  await Promise.all(Object.entries(header.textures || {}).map(async ([name, entry]) => {
    const start = base + entry.offset;
    if (start + entry.length > buffer.byteLength) {
      throw new Error(`${where}: truncated (texture ${name})`);
    }
    const Type = TYPES[entry.dtype];
    if (!Type) throw new Error(`${where}: texture ${name} has dtype ${entry.dtype}`);
    let data;
    if (!entry.codec) {
      data = new Type(buffer, start, entry.length / Type.BYTES_PER_ELEMENT);
    } else if (entry.codec === "delta-deflate") {
      data = await decode(new Uint8Array(buffer, start, entry.length), entry, where, name);
    } else {
      throw new Error(`${where}: texture ${name} has codec ${entry.codec}`);
    }
    textures[name] = { ...entry, data };
  }));
  return { header, textures };
}
