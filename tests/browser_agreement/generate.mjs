// Writes cases/generated.pairs: shaders whose size or depth sits just
// under, at and just over a limit (expression depth, call depth, varying and
// uniform vectors, attributes), too long to write by hand.
//   node generate.mjs      (then node record.mjs chromium_answers.json)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const vertex = `attribute vec4 a_Position;
attribute vec3 a_Normal;
uniform mat4 u_MvpMatrix;
varying vec3 v_Normal;
void main() {
  v_Normal = a_Normal;
  gl_Position = u_MvpMatrix * a_Position;
}
`;
const fragmentWith = (globals, body) => `precision mediump float;
varying vec3 v_Normal;
${globals}void main() {
  vec3 colour = normalize(v_Normal) * 0.5 + 0.5;
${body}  gl_FragColor = vec4(colour, 1.0);
}
`;
const cases = [];
const add = (name, rule, stages) => cases.push({ name, rule, ...stages });
const range = (n) => [...Array(n).keys()];

// ANGLE counts the nodes above the deepest one in its syntax tree (a block,
// an if and its block, an operator...): at most 256. A nested if costs two.
const fragmentOf = (body) => fragmentWith('', body);
for (const depth of [64, 126, 127, 200]) {
  const open = range(depth).map((i) => `  if (colour.x > ${(i / (depth * 2)).toFixed(4)}) {\n`).join('');
  add(`depth-nested-if-${depth}`, `${depth} nested ifs`, { fragment: fragmentOf(open + '  colour *= 0.5;\n' + '  }\n'.repeat(depth)) });
}
for (const depth of [126, 127]) {
  const open = range(depth).map((i) => `  if (colour.x > ${(i / (depth * 2)).toFixed(4)})\n`).join('');
  add(`depth-nested-if-no-braces-${depth}`, `${depth} nested ifs without braces`, { fragment: fragmentOf(open + '    colour *= 0.5;\n') });
}
for (const depth of [126, 127]) {
  const chain = range(depth).map((i) => `${i ? '  else ' : '  '}if (colour.x > ${(i / (depth * 2)).toFixed(4)}) colour *= ${(1 - i / (depth * 2)).toFixed(4)};\n`).join('');
  add(`depth-else-if-${depth}`, `an if with ${depth - 1} else ifs`, { fragment: fragmentOf(chain) });
}
for (const depth of [126, 127]) {
  const open = range(depth).map((i) => `  for (int i${i} = 0; i${i} < 1; i${i}++) {\n`).join('');
  add(`depth-nested-for-${depth}`, `${depth} nested for loops`, { fragment: fragmentOf(open + '  colour *= 0.5;\n' + '  }\n'.repeat(depth)) });
}
for (const depth of [252, 253]) {
  add(`depth-blocks-${depth}`, `${depth} nested blocks`, { fragment: fragmentOf('{\n'.repeat(depth) + '  colour *= 0.5;\n' + '}\n'.repeat(depth)) });
}
for (const terms of [100, 251, 252, 600]) {
  const sum = range(terms).map(() => 'colour.x').join(' + ');
  add(`depth-sum-${terms}`, `a sum of ${terms} terms, declared with it`, { fragment: fragmentOf(`  float s = ${sum};\n  colour *= s;\n`) });
}
for (const terms of [252, 253]) {
  const sum = range(terms).map(() => 'colour.x').join(' + ');
  add(`depth-sum-assigned-${terms}`, `a sum of ${terms} terms, assigned`, { fragment: fragmentOf(`  float s;\n  s = ${sum};\n  colour *= s;\n`) });
}
for (const terms of [251, 252]) {
  const sum = range(terms).map(() => 'colour.x').join(' + ');
  add(`depth-sum-second-declarator-${terms}`, `a sum of ${terms} terms in a declaration's second variable`, { fragment: fragmentOf(`  float r = 0.0, s = ${sum};\n  colour *= s + r;\n`) });
}
for (const depth of [250, 251]) {
  add(`depth-nested-calls-${depth}`, `abs() nested ${depth} deep`, { fragment: fragmentOf(`  float s = ${'abs('.repeat(depth)}colour.x${')'.repeat(depth)};\n  colour *= s;\n`) });
}
for (const depth of [249, 250]) {
  add(`depth-ternary-${depth}`, `${depth} nested ternaries`, { fragment: fragmentOf(`  float s = ${'colour.y > 0.5 ? colour.y : ('.repeat(depth)}colour.x${')'.repeat(depth)};\n  colour *= s;\n`) });
}
for (const depth of [300]) {
  add(`depth-parentheses-${depth}`, `${depth} nested parentheses (not nodes)`,
      { fragment: fragmentOf(`  float s = ${'('.repeat(depth)}colour.x${')'.repeat(depth)};\n  colour *= s;\n`) });
}
// At most 256 functions on the call stack, main included.
for (const depth of [100, 254, 255, 300]) {
  const calls = range(depth).map((i) => `float f${i + 1}(float x) { return f${i}(x) * 0.999; }\n`).join('');
  add(`depth-calls-${depth}`, `main calling a chain of ${depth + 1} functions`,
      { fragment: fragmentWith(`float f0(float x) { return x; }\n${calls}`, `  colour *= f${depth}(1.0);\n`) });
}
{
  const calls = range(300).map((i) => `float f${i + 1}(float x) { return f${i}(x) * 0.999; }\n`).join('');
  add('depth-calls-unused-300', 'a chain of 301 functions main never calls',
      { fragment: fragmentWith(`float f0(float x) { return x; }\n${calls}`, '') });
}

// Varyings, packed by GLSL ES 1.00 Appendix A.7 into rows of four.
const varyingCase = (name, rule, type, count, use) => {
  const decl = range(count).map((i) => `varying ${type} v_${i};\n`).join('');
  const write = range(count).map((i) => `  v_${i} = ${type}(a_Position.x);\n`).join('');
  const read = range(count).map((i) => `  s += ${use(`v_${i}`)};\n`).join('');
  add(name, rule, {
    vertex: `attribute vec4 a_Position;\nuniform mat4 u_MvpMatrix;\n${decl}void main() {\n${write}  gl_Position = u_MvpMatrix * a_Position;\n}\n`,
    fragment: `precision mediump float;\n${decl}void main() {\n  float s = 0.0;\n${read}  gl_FragColor = vec4(vec3(s), 1.0);\n}\n`,
  });
};
for (const n of [8, 9, 31, 32]) varyingCase(`varyings-vec4-${n}`, `${n} vec4 varyings`, 'vec4', n, (v) => `${v}.x`);
for (const n of [31, 32, 33]) varyingCase(`varyings-vec3-${n}`, `${n} vec3 varyings`, 'vec3', n, (v) => `${v}.x`);
for (const n of [62, 63]) varyingCase(`varyings-vec2-${n}`, `${n} vec2 varyings`, 'vec2', n, (v) => `${v}.x`);
for (const n of [124, 125]) varyingCase(`varyings-float-${n}`, `${n} float varyings`, 'float', n, (v) => v);
for (const n of [7, 8]) varyingCase(`varyings-mat4-${n}`, `${n} mat4 varyings`, 'mat4', n, (v) => `${v}[0].x`);
{
  // Declared in both stages, read by the fragment shader only for the first few.
  const decl = range(40).map((i) => `varying vec4 v_${i};\n`).join('');
  add('varyings-declared-unused-40', '40 vec4 varyings declared in both stages, 2 used', {
    vertex: `attribute vec4 a_Position;\nuniform mat4 u_MvpMatrix;\n${decl}void main() {\n  v_0 = a_Position;\n  v_1 = a_Position;\n  gl_Position = u_MvpMatrix * a_Position;\n}\n`,
    fragment: `precision mediump float;\n${decl}void main() {\n  gl_FragColor = v_0 + v_1;\n}\n`,
  });
}

// Uniform vectors: the vertex shader's u_MvpMatrix takes four.
const vertexArray = (n, used) => `attribute vec4 a_Position;
uniform mat4 u_MvpMatrix;
uniform vec4 u_Table[${n}];
varying vec3 v_Normal;
void main() {
  v_Normal = ${used ? `u_Table[${n - 1}].xyz + u_Table[0].xyz` : 'a_Position.xyz'};
  gl_Position = u_MvpMatrix * a_Position;
}
`;
for (const n of [128, 4092, 4093, 100000]) add(`uniforms-vertex-array-${n}`, `uniform vec4 u_Table[${n}] in the vertex shader`, { vertex: vertexArray(n, true) });
add('uniforms-vertex-array-unused-100000', 'uniform vec4 u_Table[100000] declared, never used', { vertex: vertexArray(100000, false) });
const fragmentArray = (type, n) => fragmentWith(`uniform ${type} u_Table[${n}];\n`, `  colour += vec3(u_Table[${n - 1}]${type === 'float' ? '' : '.x'} + u_Table[0]${type === 'float' ? '' : '.x'});\n`);
for (const n of [16, 17, 4095, 4096, 4097]) add(`uniforms-fragment-vec4-${n}`, `uniform vec4 u_Table[${n}] in the fragment shader`, { fragment: fragmentArray('vec4', n) });
for (const n of [4096, 4097]) add(`uniforms-fragment-float-array-${n}`, `uniform float u_Table[${n}] (an array takes a row per element)`, { fragment: fragmentArray('float', n) });
for (const n of [4096, 10000]) {
  const decl = range(n).map((i) => `uniform float u_${i};\n`).join('');
  const sum = range(n).map((i) => `u_${i}`).join(' + ');
  add(`uniforms-fragment-floats-${n}`, `${n} separate uniform floats, all used (four to a row)`,
      { fragment: fragmentWith(decl, `  float s = 0.0;\n${range(Math.ceil(n / 50)).map((k) => `  s += ${range(Math.min(50, n - k * 50)).map((j) => `u_${k * 50 + j}`).join(' + ')};\n`).join('')}  colour *= s;\n`) });
  void sum;
}
for (const n of [2048, 2049]) add(`uniforms-fragment-mat2-${n}`, `uniform mat2 u_Table[${n}]`, { fragment: fragmentWith(`uniform mat2 u_Table[${n}];\n`, `  colour.xy += u_Table[${n - 1}] * colour.xy + u_Table[0][0];\n`) });

// Attributes: 16 in this browser.
for (const n of [16, 17]) {
  const decl = range(n).map((i) => `attribute vec4 a_${i};\n`).join('');
  const sum = range(n).map((i) => `a_${i}`).join(' + ');
  add(`attributes-${n}`, `${n} vec4 attributes`, {
    vertex: `uniform mat4 u_MvpMatrix;\n${decl}varying vec3 v_Normal;\nvoid main() {\n  v_Normal = vec3(1.0);\n  gl_Position = u_MvpMatrix * (${sum});\n}\n`,
  });
}
for (const n of [4, 5]) {
  const decl = range(n).map((i) => `attribute mat4 a_${i};\n`).join('');
  const sum = range(n).map((i) => `a_${i}[0]`).join(' + ');
  add(`attributes-mat4-${n}`, `${n} mat4 attributes (four each)`, {
    vertex: `uniform mat4 u_MvpMatrix;\n${decl}varying vec3 v_Normal;\nvoid main() {\n  v_Normal = vec3(1.0);\n  gl_Position = u_MvpMatrix * (${sum});\n}\n`,
  });
}

const text = ['# Written by ../generate.mjs: edit it, not this file.', '@@ default vertex', vertex.trimEnd(),
  '@@ default fragment', fragmentWith('', '').trimEnd()];
for (const c of cases) {
  text.push(`@@ case ${c.name}`, `@@ rule ${c.rule}`);
  if (c.vertex) text.push('@@ vertex', c.vertex.trimEnd());
  if (c.fragment) text.push('@@ fragment', c.fragment.trimEnd());
}
fs.writeFileSync(path.join(here, 'cases', 'generated.pairs'), text.join('\n') + '\n');
console.log(`wrote ${cases.length} cases to cases/generated.pairs`);
