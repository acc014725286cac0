// SPDX-License-Identifier: BSD-3-Clause
// The HTML replay in headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core; never a downloaded
// browser): opens from file:// with the network off, renders a non-blank WebGL picture, the slider changes it,
// the segment list matches the embedded data and clicking a segment jumps there.
// Environment (set by tests/viewer/tests.cmake): OMPL_MANIP_MAKE_REPLAY (program writing the page),
// OMPL_MANIP_VIEWER_NODE_MODULES (npm install holding playwright-core), OMPL_MANIP_TEST_PROBLEM, OMPL_MANIP_TEST_OUT.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const chromiumPath = process.env.OMPL_MANIP_CHROMIUM || '/usr/bin/chromium';
const nodeModules = process.env.OMPL_MANIP_VIEWER_NODE_MODULES || '';
const makeReplay = process.env.OMPL_MANIP_MAKE_REPLAY || '';
const problem = process.env.OMPL_MANIP_TEST_PROBLEM || '';
const outDir = process.env.OMPL_MANIP_TEST_OUT || path.join(os.tmpdir(), 'ompl_manip_viewer_test');

let skip = false;
if (!existsSync(chromiumPath)) {
  skip = `chromium not found at ${chromiumPath} (scripts/install_deps.sh installs Debian's chromium)`;
} else if (!existsSync(path.join(nodeModules, 'playwright-core'))) {
  skip = `playwright-core not installed in '${nodeModules}' (build ompl_manip_io, which runs npm ci)`;
} else if (!existsSync(makeReplay) || !existsSync(problem)) {
  skip = `make_replay ('${makeReplay}') or the problem ('${problem}') is missing (build make_replay)`;
}
if (skip) console.log(`OMPL_MANIP_VIEWER_SKIP: ${skip}`);

let context;
let page;
let data;
const blocked = [];
const requests = [];
const pageErrors = [];
let userDataDir;

before(async () => {
  if (skip) return;
  mkdirSync(outDir, { recursive: true });
  const html = path.join(outDir, 'replay.html');
  execFileSync(makeReplay, [problem, html], { stdio: 'inherit' });
  const { chromium } = createRequire(path.join(nodeModules, 'noop.js'))('playwright-core');
  userDataDir = mkdtempSync(path.join(os.tmpdir(), 'ompl_manip_chromium_'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      // WebGL without a GPU: Chromium's software rasterizer (SwiftShader) must be allowed explicitly.
      '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
    viewport: { width: 1280, height: 760 },
  });
  await context.setOffline(true);
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    blocked.push(url);
    return route.abort();
  });
  page = context.pages()[0] || await context.newPage();
  page.on('request', (r) => requests.push(r.url()));
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  await page.goto(pathToFileURL(html).href);
  await page.waitForFunction(() => window.omplManipReplay !== undefined, null, { timeout: 60000 });
  data = await page.evaluate(() => window.omplManipReplay.data);
});

after(async () => {
  if (context) await context.close();
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
});

const replay = (fn, arg) => page.evaluate(fn, arg);
const frame = () => replay(() => window.omplManipReplay.getFrame());
const pixels = () => replay(() => window.omplManipReplay.pixelStats());
const moveSlider = (value) => page.locator('#timeline').evaluate((el, v) => {
  el.value = String(v);
  el.dispatchEvent(new Event('input', { bubbles: true }));
}, value);

test('opens from file:// offline and fetches nothing', { skip }, () => {
  assert.deepEqual(blocked, [], `requests to the network: ${blocked.join(', ')}`);
  assert.ok(requests.length >= 1);
  for (const url of requests) assert.ok(url.startsWith('file:'), `non-file request ${url}`);
  assert.deepEqual(pageErrors, []);
  assert.equal(data.format, 'ompl_manip.replay');
  assert.ok(data.frameCount > 10);
});

test('the canvas renders a picture that is not blank', { skip }, async () => {
  const p = await pixels();
  assert.ok(p.width > 100 && p.height > 100, JSON.stringify(p));
  assert.ok(p.distinctColors > 20, `only ${p.distinctColors} distinct colours: ${JSON.stringify(p)}`);
});

test('moving the slider changes the frame and the picture', { skip }, async () => {
  await moveSlider(0);
  assert.equal(await frame(), 0);
  const before0 = await pixels();
  const shot0 = await page.locator('#canvas').screenshot();
  const t = data.segments.findIndex((seg) => seg.kind === 'transfer' && seg.role === 'free');
  assert.ok(t > 0, 'the test path has a free transfer');
  const target = data.segments[t].startFrame + Math.floor(data.segments[t].frames / 2);
  await moveSlider(target);
  assert.equal(await frame(), target);
  const after0 = await pixels();
  assert.notEqual(after0.checksum, before0.checksum, 'the picture did not change');
  const shot1 = await page.locator('#canvas').screenshot();
  assert.ok(!shot0.equals(shot1), 'the screenshot did not change');
  assert.match(await page.locator('#status').textContent(), new RegExp(`segment ${t + 1}/\\d+: transfer`));
});

test('the segment list matches the data, clicking one jumps there', { skip }, async () => {
  const items = page.locator('#segments li');
  assert.equal(await items.count(), data.segments.length);
  const kinds = await items.evaluateAll((lis) => lis.map((li) => li.dataset.kind));
  assert.deepEqual(kinds, data.segments.map((s) => s.kind));
  const badges = await items.evaluateAll((lis) => lis.map((li) => li.querySelector('.badge') !== null));
  assert.deepEqual(badges, data.segments.map((s) => s.regrasp));
  assert.ok(data.segments.some((s) => s.regrasp), 'the test path has a regrasp');
  // approach, retreat, lift and set-down: their role in the list (a labelled badge) and in the status line
  const roles = await items.evaluateAll((lis) => lis.map((li) => li.dataset.role));
  assert.deepEqual(roles, data.segments.map((s) => s.role));
  const roleBadges = await items.evaluateAll((lis) => lis.map((li) => li.querySelector('.role')?.textContent || ''));
  assert.deepEqual(roleBadges, data.segments.map((s) => (s.role === 'free' ? '' : s.role.replace('_', '-'))));
  for (const role of ['approach', 'retreat', 'lift', 'set_down']) {
    assert.ok(data.segments.some((s) => s.role === role), `the test path has a ${role}`);
  }
  assert.equal(await replay(() => window.omplManipReplay.roleLines()),
    data.segments.filter((s) => s.role !== 'free').length);
  const a = data.segments.findIndex((s) => s.role === 'approach');
  await items.nth(a).click();
  assert.match(await page.locator('#status').textContent(), new RegExp(`segment ${a + 1}/\\d+: transit · approach`));
  for (const k of [3, 0, data.segments.length - 1]) {
    await items.nth(k).click();
    assert.equal(await frame(), data.segments[k].startFrame);
    assert.equal(await replay(() => window.omplManipReplay.currentSegment()), k);
    const current = await items.evaluateAll((lis) => lis.map((li) => li.classList.contains('current')));
    assert.deepEqual(current, data.segments.map((_, i) => i === k));
  }
});

test('play advances the frame, pause stops it', { skip }, async () => {
  await items0();
  await page.locator('#play').click();
  await page.waitForFunction(() => window.omplManipReplay.getFrame() > 5, null, { timeout: 20000 });
  await page.locator('#play').click();
  assert.equal(await replay(() => window.omplManipReplay.isPlaying()), false);
  const f = await frame();
  await page.waitForTimeout(300);
  assert.equal(await frame(), f);
  assert.equal(await page.locator('#play').textContent(), 'Play');
});

async function items0() {
  await page.locator('#segments li').nth(0).click();
  assert.equal(await frame(), 0);
}

test('screenshot of a transfer for the README', { skip }, async () => {
  const seg = data.segments[data.segments.findIndex((s) => s.kind === 'transfer' && s.role === 'free')];
  await moveSlider(seg.startFrame + Math.floor(seg.frames * 0.6));
  const png = await page.screenshot();
  writeFileSync(path.join(outDir, 'replay.png'), png);
  assert.equal(png.subarray(1, 4).toString(), 'PNG');
  assert.deepEqual(pageErrors, []);
});
