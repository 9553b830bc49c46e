// Bundles the web player (player/main.js and the parts of three.js it imports, from
// node_modules at the versions package-lock.json pins) into one minified script, and
// writes beside it three.js's licence and the versions used:
//   node web/build-player.mjs OUT_DIR
// `make web-player` runs it into embryo_viewer/share/web/, where the package reads it.
import { build } from 'esbuild';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node web/build-player.mjs OUT_DIR');
  process.exit(2);
}
mkdirSync(out, { recursive: true });
const version = (name) =>
  JSON.parse(readFileSync(join(here, 'node_modules', name, 'package.json'), 'utf8')).version;
await build({
  entryPoints: [join(here, 'player', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'none',
  charset: 'utf8',
  outfile: join(out, 'player.js'),
  logLevel: 'warning',
});
writeFileSync(join(out, 'three-LICENSE.txt'), readFileSync(join(here, 'node_modules', 'three', 'LICENSE')));
const versions = { three: version('three'), esbuild: version('esbuild') };
writeFileSync(join(out, 'bundle.json'), JSON.stringify(versions, null, 2) + '\n');
