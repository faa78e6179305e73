// Headless Debian chromium through playwright-core, for the page's test and for screenshots:
// WebGL on SwiftShader (no GPU in CI), every request other than file: and data: refused, and the
// console errors, page errors and refused requests collected.
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const require = createRequire(join(dirname(fileURLToPath(import.meta.url)), 'package.json'));
const { chromium } = require('playwright-core');

export function launchChromium(executablePath = '/usr/bin/chromium') {
  return chromium.launch({
    executablePath,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
}

// Opens the eomsim --html page at `path` paused; errors (an array) receives what goes wrong.
export async function openPlayer(browser, path, errors, viewport = { width: 900, height: 600 }) {
  const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
    errors.push(`request to ${url}`);
    return route.abort();
  });
  await page.goto(pathToFileURL(path).href);
  await page.waitForFunction(() => window.eomAnim !== undefined, null, { timeout: 20000 });
  await page.evaluate(() => window.eomAnim.pause());
  return page;
}
