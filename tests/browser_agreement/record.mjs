// Compiles and links every case of cases/*.pairs in Debian's Chromium
// (WebGL through ANGLE on SwiftShader, driven by playwright-core) and writes
// what the browser said, for agreement_test.cpp to compare with phongcheck:
//   node record.mjs OUT.json [CASES_DIR]   (refresh: node record.mjs chromium_answers.json)
// CASES_DIR (default cases/) measures agreement on pairs kept elsewhere:
// agreement_test CASES_DIR OUT.json known_differences.toml then compares them.
// Each case gets a fresh canvas, so an extension one page enables is not
// enabled for the next.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readCorpus } from './corpus.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
// playwright-core is installed once, for the HTML report's browser test (tests/browser).
const { chromium } = createRequire(path.join(here, '../browser/package.json'))('playwright-core');
const [out, casesDir = path.join(here, 'cases')] = process.argv.slice(2);
if (!out) { console.error('usage: node record.mjs OUT.json [CASES_DIR]'); process.exit(2); }
const cases = readCorpus(casesDir);
const names = new Set();
for (const c of cases) {
  if (names.has(c.name)) throw new Error(`case ${c.name} given twice`);
  names.add(c.name);
}

const browser = await chromium.launch({
  executablePath: process.env.PHONGCHECK_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const page = await browser.newPage();
await page.setContent('<!doctype html><title>agreement</title>');
const answers = await page.evaluate((cases) => {
  const limitNames = ['MAX_VARYING_VECTORS', 'MAX_VERTEX_UNIFORM_VECTORS', 'MAX_FRAGMENT_UNIFORM_VECTORS', 'MAX_VERTEX_ATTRIBS'];
  const limits = {};
  for (const webgl of [1, 2]) {
    const gl = document.createElement('canvas').getContext(webgl === 1 ? 'webgl' : 'webgl2');
    limits[`webgl${webgl}`] = Object.fromEntries(limitNames.map((n) => [n, gl.getParameter(gl[n])]));
    if (webgl === 1) limits.renderer = gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info').UNMASKED_RENDERER_WEBGL);
  }
  const results = cases.map((c) => {
    const gl = document.createElement('canvas').getContext(c.webgl === 1 ? 'webgl' : 'webgl2');
    const enabled = c.extensions.map((e) => (gl.getExtension(e) ? e : `${e} (unsupported)`));
    const stage = (type, text) => {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, text);
      gl.compileShader(shader);
      return { shader, compiled: gl.getShaderParameter(shader, gl.COMPILE_STATUS) === true, log: gl.getShaderInfoLog(shader) || '' };
    };
    const vertex = stage(gl.VERTEX_SHADER, c.vertex), fragment = stage(gl.FRAGMENT_SHADER, c.fragment);
    let linked = false, linkLog = '';
    if (vertex.compiled && fragment.compiled) {
      const program = gl.createProgram();
      gl.attachShader(program, vertex.shader);
      gl.attachShader(program, fragment.shader);
      gl.linkProgram(program);
      linked = gl.getProgramParameter(program, gl.LINK_STATUS) === true;
      linkLog = gl.getProgramInfoLog(program) || '';
    }
    const strip = ({ compiled, log }) => ({ compiled, log });
    return { name: c.name, enabled, vertex: strip(vertex), fragment: strip(fragment), linked, linkLog, accepted: linked };
  });
  return { limits, results };
}, cases);
const version = browser.version();
await browser.close();

// One case a line, so a refresh shows as a diff of the cases that changed.
const text = `{\n "chromium": ${JSON.stringify(version)},\n "limits": ${JSON.stringify(answers.limits)},\n "results": [\n` +
  answers.results.map((r) => `  ${JSON.stringify(r)}`).join(',\n') + '\n ]\n}\n';
fs.writeFileSync(out, text);
const accepted = answers.results.filter((r) => r.accepted).length;
console.log(`recorded ${answers.results.length} cases (${accepted} accepted) to ${out}`);
