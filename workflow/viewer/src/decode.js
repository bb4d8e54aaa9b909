// Arrays in the page are {dtype, shape, gz}: little-endian bytes, gzip, base64 (pipeline.viewer.encode).
// The browser's own DecompressionStream inflates them: no library, no fetch.

const TYPES = {
  uint8: Uint8Array,
  int16: Int16Array,
  uint16: Uint16Array,
  uint32: Uint32Array,
  float32: Float32Array,
};

function base64Bytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

async function gunzip(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

export function isPacked(value) {
  return value !== null && typeof value === "object" && typeof value.gz === "string" && value.dtype in TYPES;
}

export async function decodeArray(packed) {
  const bytes = await gunzip(base64Bytes(packed.gz));
  const Type = TYPES[packed.dtype];
  const array = new Type(bytes.buffer, bytes.byteOffset, bytes.byteLength / Type.BYTES_PER_ELEMENT);
  const expected = packed.shape.reduce((a, b) => a * b, 1);
  if (array.length !== expected) throw new Error(`array of ${array.length} values, expected ${expected}`);
  array.shape = packed.shape;
  return array;
}

// Replace every packed array in a JSON tree by its typed array (in place), all in parallel.
export async function decodeTree(tree) {
  const jobs = [];
  const walk = (node) => {
    if (Array.isArray(node)) {
      node.forEach((value, i) => (isPacked(value) ? jobs.push(decodeArray(value).then((a) => (node[i] = a))) : walk(value)));
    } else if (node !== null && typeof node === "object") {
      for (const [key, value] of Object.entries(node)) {
        if (isPacked(value)) jobs.push(decodeArray(value).then((a) => (node[key] = a)));
        else walk(value);
      }
    }
  };
  walk(tree);
  await Promise.all(jobs);
  return tree;
}
