// Opens a generated plan report in Debian's headless Chromium (playwright-core) with the network
// cut off, and checks that the plots are drawn, the 3D replay draws the robot and moves it with the
// slider and when playing, and the console stays free of errors. Keeps a screenshot.
// usage: node report_test.mjs REPORT.html SCREENSHOT.png
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';

const [report, screenshot] = process.argv.slice(2);
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
};

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file://')) return route.continue();
    requests.push(url);
    return route.abort();
  });
  await page.goto(pathToFileURL(report).href);
  await page.waitForFunction(() => window.momentumReport !== undefined, null, { timeout: 20000 });

  const plots = await page.$$eval('figure.plot svg', (svgs) => svgs.map((s) => ({
    title: s.dataset.title,
    points: Array.from(s.querySelectorAll('path.series')).reduce((n, p) => n + (p.getAttribute('d').match(/L/g) || []).length, 0),
  })));
  check(plots.length >= 11, `${plots.length} plots drawn`);
  for (const title of ['right end effector', 'linear momentum', 'angular momentum', 'ball position', 'ball velocity',
    'body lean and yaw', 'left arm', 'contact force (ground on ball)', 'friction-cone margin μF_z − |F_xy|',
    'base inputs', 'right arm inputs']) {
    const p = plots.find((x) => x.title === title);
    check(p !== undefined && p.points >= 40, `plot '${title}' has its curves`);
  }
  check(await page.$eval('#statistics', (t) => t.rows.length) >= 8, 'solve statistics listed');

  // Non-blank 3D canvas: many pixels differ from the background.
  const drawn = () => page.evaluate(() => {
    const c = document.getElementById('replay');
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const g = copy.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, copy.width, copy.height).data;
    let differ = 0;
    for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i] - 244) + Math.abs(px[i + 1] - 244) + Math.abs(px[i + 2] - 244) > 30) ++differ;
    return differ / (px.length / 4);
  });
  const start = await page.evaluate(() => window.momentumReport.visualPosition(0));
  await page.click('#play');
  await page.waitForTimeout(1500);
  const playedTo = await page.evaluate(() => window.momentumReport.time());
  check(playedTo > 0.5, `playing advances time (t = ${playedTo.toFixed(2)} s)`);
  const fraction = await drawn();
  check(fraction > 0.01, `3D canvas drawn after playing (${(100 * fraction).toFixed(1)} % non-background pixels)`);
  await page.click('#play');  // pause

  // The slider moves the robot: the ball travels in every one of the paper's experiments.
  await page.$eval('#time', (s) => { s.value = s.max; s.dispatchEvent(new Event('input')); });
  const end = await page.evaluate(() => window.momentumReport.visualPosition(0));
  const moved = Math.hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
  check(moved > 0.05, `the slider moves the robot (${moved.toFixed(3)} m)`);
  await page.$eval('#time', (s) => { s.value = 0; s.dispatchEvent(new Event('input')); });
  const back = await page.evaluate(() => window.momentumReport.visualPosition(0));
  check(Math.hypot(back[0] - start[0], back[1] - start[1], back[2] - start[2]) < 1e-9, 'and back to the start');
  await page.$eval('#time', (s) => { s.value = s.max / 2; s.dispatchEvent(new Event('input')); });

  check(requests.length === 0, `no network requests (${requests.join(', ') || 'none'})`);
  check(errors.length === 0, `no console errors (${errors.join(' | ') || 'none'})`);
  await page.screenshot({ path: screenshot, fullPage: true });
  console.log(`screenshot: ${screenshot}`);
} finally {
  await browser.close();
}
process.exit(failures.length === 0 ? 0 : 1);
