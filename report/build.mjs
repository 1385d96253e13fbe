// Bundles the page: src/main.js and three.js through esbuild (minified, one IIFE), inlined
// into src/template.html with three's version and licence. The output keeps the data slot
// that `heavesim report` fills (src/report/report.cc). Usage: node build.mjs OUT.html
import { build } from 'esbuild';
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) { console.error('usage: node build.mjs OUT.html'); process.exit(2); }

const three = JSON.parse(readFileSync(join(here, 'node_modules/three/package.json'), 'utf8'));
const licence = readFileSync(join(here, 'node_modules/three/LICENSE'), 'utf8').replaceAll('--', '- -');
const result = await build({
  entryPoints: [join(here, 'src/main.js')], bundle: true, minify: true, format: 'iife',
  target: 'es2020', write: false, legalComments: 'none', logLevel: 'warning',
});
// a "</script" inside the code would end the element early
const code = result.outputFiles[0].text.replaceAll('</script', '<\\/script');
// split/join, not String.replace: the minified code holds "$&"-like sequences
const fill = (text, slot, value) => text.split(slot).join(value);
let page = readFileSync(join(here, 'src/template.html'), 'utf8');
page = fill(page, '@THREE_VERSION@', `r${three.version.split('.')[1]} (${three.version})`);
page = fill(page, '@THREE_LICENSE@', licence.trim());
page = fill(page, '/*@BUNDLE@*/', code);
writeFileSync(`${out}.partial`, page);
renameSync(`${out}.partial`, out);
console.log(`wrote ${out} (${(page.length / 1024).toFixed(0)} KiB, three ${three.version})`);
