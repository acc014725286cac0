// SPDX-License-Identifier: BSD-3-Clause
// Bundles viewer/src/main.js (with three.js) into one minified IIFE with esbuild.
// Usage: node build.mjs NODE_MODULES_DIR OUT.js   (NODE_MODULES_DIR holds three and esbuild, from npm ci)
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const [nodeModules, outFile] = process.argv.slice(2);
if (!outFile) {
  console.error('usage: node build.mjs NODE_MODULES_DIR OUT.js');
  process.exit(2);
}
const require = createRequire(path.join(path.resolve(nodeModules), 'noop.js'));
const esbuild = require('esbuild');
const here = path.dirname(fileURLToPath(import.meta.url));
await esbuild.build({
  entryPoints: [path.join(here, '..', 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  platform: 'browser',
  nodePaths: [path.resolve(nodeModules)],
  legalComments: 'eof',
  outfile: outFile,
  logLevel: 'warning',
});
