// A PNG's image data deflated again at zlib's best compression (level 9; Chromium's encoder, which
// bakes the textures, favours speed). The scanlines and their filters are kept byte for byte, so the
// image decodes to the same pixels: checked here by inflating both streams. The other chunks are
// copied as they are; the image data becomes one IDAT chunk.
import { crc32, deflateSync, inflateSync } from 'node:zlib';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

function chunk(type, body) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(body.length, 0);
  head.write(type, 4, 'latin1');
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), body])), 0);
  return Buffer.concat([head, body, crc]);
}

/** `png` with its image data at level 9; throws if it is not a PNG or would not decode the same. */
export function recompressPng(png) {
  if (png.length < 8 || !png.subarray(0, 8).equals(SIGNATURE)) throw new Error('recompressPng: not a PNG');
  const before = [],
    after = [],
    idat = [];
  for (let at = 8; at + 12 <= png.length;) {
    const length = png.readUInt32BE(at);
    const type = png.toString('latin1', at + 4, at + 8);
    const whole = png.subarray(at, at + 12 + length);
    if (type === 'IDAT') idat.push(png.subarray(at + 8, at + 8 + length));
    else (idat.length ? after : before).push(whole);
    at += 12 + length;
  }
  if (!idat.length) throw new Error('recompressPng: no image data');
  const scanlines = inflateSync(Buffer.concat(idat));
  const packed = deflateSync(scanlines, { level: 9, memLevel: 9 });
  if (!inflateSync(packed).equals(scanlines)) throw new Error('recompressPng: the image data did not survive');
  return Buffer.concat([SIGNATURE, ...before, chunk('IDAT', packed), ...after]);
}
