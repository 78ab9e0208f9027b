// Bundles the replay page's script (src/main.js with three.js and uPlot from
// node_modules, uPlot's stylesheet as text) into one minified script, with
// the libraries' licence comments kept at its end. Run by the build
// (viewer/CMakeLists.txt): node tools/bundle.mjs OUTFILE
import * as esbuild from 'esbuild';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const outfile = process.argv[2];
if (!outfile) {
  process.stderr.write('usage: node tools/bundle.mjs OUTFILE\n');
  process.exit(2);
}
const root = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
await esbuild.build({
  entryPoints: [path.join(root, 'src', 'main.js')],
  absWorkingDir: root,
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  legalComments: 'eof',
  loader: { '.css': 'text' },
  logLevel: 'warning',
  outfile,
});
