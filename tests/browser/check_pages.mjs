// Opens phongcheck's HTML reports in a real browser (Debian's Chromium,
// driven by playwright-core) and checks what a student would see:
//   node check_pages.mjs OUT_DIR PAGE:KIND ...   (KIND: passing, failing, hostile, versions, class)
// For every page: no console error (a CSP violation is one), no request
// but the page itself, every image decoded, the status badges there. A
// failing page has findings, three images per failing scene and the worst
// pixel framed; the hostile page ran nothing; the versions page has its
// table and the diff of the break; the class page its causes and grid, every
// link to a submission's report a file that is there. A full-page screenshot of each
// goes to OUT_DIR, for CI to keep.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { pathToFileURL } from 'node:url';

const [outDir, ...pages] = process.argv.slice(2);
const failures = [];
const expect = (ok, what) => { if (!ok) failures.push(what); };

const browser = await chromium.launch({
  executablePath: process.env.PHONGCHECK_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox'],
});
try {
  for (const spec of pages) {
    const [file, kind] = spec.split(':');
    const url = pathToFileURL(path.resolve(file)).href;
    const context = await browser.newContext({ javaScriptEnabled: true });
    const page = await context.newPage();
    const consoleErrors = [], requests = [], dialogs = [];
    page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    page.on('request', (r) => { if (r.url() !== url && !r.url().startsWith('data:')) requests.push(r.url()); });
    page.on('dialog', async (d) => { dialogs.push(d.message()); await d.dismiss(); });
    await page.goto(url, { waitUntil: 'load' });

    const seen = await page.evaluate(() => ({
      title: document.title,
      scripts: document.scripts.length,
      images: [...document.images].map((i) => ({ ok: i.complete && i.naturalWidth > 0, alt: i.alt })),
      statuses: [...document.querySelectorAll('summary .status, table.versions .status, table.grid .status')].map((s) => s.textContent),
      reportLinks: [...document.querySelectorAll('table.grid a, table.index li a')].map((a) => a.href),
      causes: document.querySelectorAll('table.index li').length,
      diffLines: [...document.querySelectorAll('pre.diff span')].map((s) => s.className),
      findings: document.querySelectorAll('li.finding').length,
      figures: [...document.querySelectorAll('.pictures')].map((p) => p.querySelectorAll('img').length),
      marks: document.querySelectorAll('.frame .mark').length,
      namedLines: document.querySelectorAll('pre.source span.line.named').length,
      pwned: window.pwned !== undefined || document.title.includes('pwned'),
    }));
    const name = `${path.basename(file)} (${kind})`;
    expect(consoleErrors.length === 0, `${name}: console errors: ${consoleErrors.join(' | ')}`);
    expect(requests.length === 0, `${name}: network requests: ${requests.join(' ')}`);
    expect(seen.images.every((i) => i.ok), `${name}: images not decoded: ${seen.images.filter((i) => !i.ok).length}`);
    expect(seen.statuses.length > 0, `${name}: no step status shown`);
    expect(seen.scripts === 0 && dialogs.length === 0 && !seen.pwned, `${name}: something ran: ${JSON.stringify({ scripts: seen.scripts, dialogs, title: seen.title })}`);
    if (kind === 'class') {
      for (const s of ['pass', 'fail', 'invalid']) expect(seen.statuses.includes(s), `${name}: no ${s} in the grid: ${seen.statuses}`);
      expect(seen.causes > 0, `${name}: no cause listed`);
      const targets = seen.reportLinks.map((href) => fileURLToPath(href.split('#')[0]));
      expect(targets.length > 0 && targets.every((t) => fs.existsSync(t)), `${name}: links to reports that are not there: ${targets.filter((t) => !fs.existsSync(t))}`);
    } else if (kind === 'versions') {
      expect(seen.statuses.includes('pass') && seen.statuses.includes('fail'), `${name}: statuses ${seen.statuses}`);
      expect(seen.diffLines.includes('removed') && seen.diffLines.includes('added'), `${name}: no diff of the break shown`);
    } else if (kind === 'passing') {
      expect(seen.statuses.every((s) => s === 'pass'), `${name}: statuses ${seen.statuses}`);
      expect(seen.images.length === 0, `${name}: a passing run shows images`);
    } else {
      expect(seen.statuses.includes('fail'), `${name}: no failing step shown: ${seen.statuses}`);
      expect(seen.findings > 0, `${name}: no finding shown`);
      expect(seen.figures.length > 0 && seen.figures.every((n) => n === 3), `${name}: images per failing scene: ${seen.figures}`);
      expect(seen.marks === seen.images.length, `${name}: ${seen.marks} worst-pixel marks for ${seen.images.length} images`);
      expect(seen.namedLines > 0, `${name}: no source line highlighted`);
    }
    await page.screenshot({ path: path.join(outDir, `${path.basename(file, '.html')}.png`), fullPage: true });
    console.log(`${name}: ${seen.statuses.length} steps, ${seen.images.filter((i) => i.ok).length} of ${seen.images.length} images decoded, ${seen.findings} findings, ` +
                `${consoleErrors.length} console errors, ${requests.length} requests`);
    await context.close();
  }
} finally {
  await browser.close();
}
if (failures.length) {
  for (const f of failures) console.error(`FAIL ${f}`);
  process.exit(1);
}
console.log(`browser: ${pages.length} pages as expected`);
