// A still of the HTML replay for the README: opens PAGE.html in Debian's headless Chromium,
// moves to STEP (optionally with side states or trails shown) and saves a screenshot.
// Usage (through run.sh): node still.mjs PAGE.html STEP OUT.png [sides] [trails]

import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [page_file, step, out, ...flags] = process.argv.slice(2);
if (!page_file || !step || !out) {
  console.error('usage: node still.mjs PAGE.html STEP OUT.png [sides] [trails]');
  process.exit(2);
}
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'swarmbuild-chromium-')), {
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  viewport: { width: 1200, height: 720 },
});
try {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(pathToFileURL(resolve(page_file)).href);
  await page.evaluate(() => window.swarmbuild.ready);
  if (flags.includes('sides') && !(await page.isChecked('#toggle-sides'))) await page.click('#toggle-sides');
  if (flags.includes('trails')) await page.click('#toggle-trails');
  await page.locator('#scrubber').fill(String(step));
  await page.screenshot({ path: resolve(out) });
  if (errors.length) throw new Error('the page reported errors: ' + errors.join('; '));
  console.log('wrote ' + out);
} finally {
  await context.close();
}
