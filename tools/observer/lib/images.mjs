// PNG and JPEG to RGB pixels, in pure JavaScript (no canvas, no native module).
// The decoders are loaded on first use, so that the tool can say "not installed"
// instead of failing on an import.
import { createRequire } from 'node:module';

const require = createRequire(new URL('../package.json', import.meta.url));

/** {width, height, data: Uint8Array of width*height*3 RGB}. */
export function decodeImage(buffer, name) {
  if (buffer.length >= 8 && buffer.readUInt32BE(0) === 0x89504e47) {
    const { PNG } = require('pngjs');
    const png = PNG.sync.read(buffer);
    const rgb = new Uint8Array(png.width * png.height * 3);
    for (let i = 0, j = 0; i < png.data.length; i += 4, j += 3) {
      rgb[j] = png.data[i];
      rgb[j + 1] = png.data[i + 1];
      rgb[j + 2] = png.data[i + 2];
    }
    return { width: png.width, height: png.height, data: rgb };
  }
  if (buffer.length >= 2 && buffer[0] === 0xff && buffer[1] === 0xd8) {
    const img = require('jpeg-js').decode(buffer, { useTArray: true, formatAsRGBA: false, maxMemoryUsageInMB: 1024 });
    return { width: img.width, height: img.height, data: img.data };
  }
  throw new Error(`${name}: neither PNG nor JPEG`);
}
