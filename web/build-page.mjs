// Builds the page template of eomsim --html: bundles src/player.js with three.js (from
// node_modules, the versions of package-lock.json) into one script and inlines it, with
// src/page.css, into src/page.html. The page then needs no network: it works from file://.
//   node web/build-page.mjs OUT.html
import { build } from 'esbuild';
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build-page.mjs OUT.html');
  process.exit(2);
}
const bundle = await build({
  entryPoints: [join(here, 'src', 'player.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'inline',
  write: false,
});
const script = bundle.outputFiles[0].text;
// The script sits in a <script> element and the data line must stay alone on its line.
if (/<\/script/i.test(script) || script.includes('@EOM_DATA@')) {
  console.error('build-page: the bundle contains </script or the data marker');
  process.exit(1);
}
const css = readFileSync(join(here, 'src', 'page.css'), 'utf8');
const html = readFileSync(join(here, 'src', 'page.html'), 'utf8');
const parts = html.split(/^@EOM_(STYLE|SCRIPT)@$/m);
// parts: text, "STYLE", text, "SCRIPT", text
if (parts.length !== 5 || parts[1] !== 'STYLE' || parts[3] !== 'SCRIPT') {
  console.error('build-page: src/page.html needs the lines @EOM_STYLE@ and @EOM_SCRIPT@ in that order');
  process.exit(1);
}
writeFileSync(out, parts[0] + css + parts[2] + script + parts[4]);
