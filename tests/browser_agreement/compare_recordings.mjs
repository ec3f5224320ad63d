// Whether two recordings of record.mjs say the same of every case: each
// stage compiled or not, linked or not, warned or not, and the limits.
// The logs' wording and the browser's version may change; the verdicts may not.
//   node compare_recordings.mjs COMMITTED.json FRESH.json
import fs from 'node:fs';

const [committedFile, freshFile] = process.argv.slice(2);
const committed = JSON.parse(fs.readFileSync(committedFile, 'utf8'));
const fresh = JSON.parse(fs.readFileSync(freshFile, 'utf8'));
const verdict = (r) => JSON.stringify({
  vertex: r.vertex.compiled, fragment: r.fragment.compiled, linked: r.linked,
  warned: /WARNING/.test(r.vertex.log + r.fragment.log), enabled: r.enabled,
});
const before = new Map(committed.results.map((r) => [r.name, r]));
const differences = [];
for (const r of fresh.results) {
  const old = before.get(r.name);
  if (!old) differences.push(`${r.name}: not in the recording`);
  else if (verdict(old) !== verdict(r)) differences.push(`${r.name}: recorded ${verdict(old)}, now ${verdict(r)} (${(r.vertex.log + r.fragment.log + r.linkLog).trim().split('\n')[0]})`);
  before.delete(r.name);
}
for (const name of before.keys()) differences.push(`${name}: recorded, but no longer a case`);
for (const webgl of ['webgl1', 'webgl2'])
  if (JSON.stringify(committed.limits[webgl]) !== JSON.stringify(fresh.limits[webgl]))
    differences.push(`${webgl} limits: recorded ${JSON.stringify(committed.limits[webgl])}, now ${JSON.stringify(fresh.limits[webgl])}`);
console.log(`Chromium ${fresh.chromium} (recorded with ${committed.chromium}): ${fresh.results.length} cases, ${differences.length} differ from the recording`);
for (const d of differences) console.log(`  ${d}`);
if (differences.length) console.log('refresh: node tests/browser_agreement/record.mjs tests/browser_agreement/chromium_answers.json (README, "The browser-agreement test")');
process.exit(differences.length ? 1 : 0);
