// A screenshot of an eomsim --html page at time T (docs/img/ holds one for the README).
//   node web/screenshot.mjs PAGE.html T OUT.png
import { writeFileSync } from 'node:fs';
import { launchChromium, openPlayer } from './browser.mjs';

const [path, t, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: node web/screenshot.mjs PAGE.html T OUT.png');
  process.exit(2);
}
const errors = [];
const browser = await launchChromium();
try {
  const page = await openPlayer(browser, path, errors);
  await page.evaluate((time) => window.eomAnim.seek(time), Number(t));
  writeFileSync(out, await page.screenshot());
} finally {
  await browser.close();
}
if (errors.length) {
  console.error(`screenshot: ${errors.join('; ')}`);
  process.exit(1);
}
