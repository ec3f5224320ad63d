// Reads the cases of cases/*.pairs (the format is in cases/README.md).
// The C++ side reads the same format (agreement_test.cpp).
import fs from 'node:fs';
import path from 'node:path';

export function readCorpus(folder) {
  const cases = [];
  for (const file of fs.readdirSync(folder).filter((f) => f.endsWith('.pairs')).sort()) {
    const defaults = { vertex: '', fragment: '' };
    let current = null, into = null;
    for (const line of fs.readFileSync(path.join(folder, file), 'utf8').split('\n')) {
      const directive = line.startsWith('@@ ') ? line.slice(3) : null;
      if (directive === null) {
        if (into) into.target[into.stage] += line + '\n';
        continue;
      }
      into = null;
      const [word, ...rest] = directive.split(' ');
      const value = rest.join(' ');
      if (word === 'case') {
        current = { name: value, file, rule: '', webgl: 1, extensions: [], vertex: null, fragment: null };
        cases.push(current);
      } else if (word === 'default') {
        defaults[value] = '';
        into = { target: defaults, stage: value };
      } else if (word === 'vertex' || word === 'fragment') {
        current[word] = '';
        into = { target: current, stage: word };
      } else if (word === 'rule') current.rule = value;
      else if (word === 'webgl') current.webgl = Number(value);
      else if (directive.startsWith('page enables ')) current.extensions.push(directive.slice('page enables '.length));
      else throw new Error(`${file}: unknown directive @@ ${directive}`);
    }
    for (const c of cases.filter((c) => c.file === file)) {
      c.vertex ??= defaults.vertex;
      c.fragment ??= defaults.fragment;
    }
  }
  return cases;
}
