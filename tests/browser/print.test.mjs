// The printed handout: a page break before each section after the first, each panel kept whole,
// "Print this question" printing its panel alone, and each worked solution's "Symbols" list
// (the glossary's symbols it uses, with their quantity and unit) on screen and on paper.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, sel, open, openAll } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());

test('print: sections start pages, a part that fits stays whole, a longer one breaks between its steps', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  // Printing marks the parts short enough to keep whole (web/printing.mjs), once every chapter
  // is built.
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await page.waitForFunction(() => document.querySelectorAll('section.topic:not([data-built])').length === 0 && document.querySelector('[data-print-whole]'));
  await page.emulateMedia({ media: 'print' });
  const styles = await page.evaluate(() => [...document.querySelectorAll('section.topic')].map((s) => [s.id, getComputedStyle(s).breakBefore]));
  assert.deepEqual(styles.slice(0, 2), [['orbits', 'auto'], ['launch', 'page']]);
  assert.ok(styles.slice(1).every(([, b]) => b === 'page'), JSON.stringify(styles));
  const breaks = (s) => page.locator(s).evaluate((e) => getComputedStyle(e).breakInside);
  // Questions 1–2 take two pages: kept whole, the panel was pushed off page 1, which then held
  // only the header. Each of its steps, and its inputs, stay whole.
  assert.equal(await breaks(sel('orbit.shape')), 'auto');
  assert.equal(await breaks(sel('orbit.shape', 'form.inputs')), 'avoid');
  assert.equal(await breaks(sel('orbit.shape', 'li.step >> nth=0')), 'avoid');
  assert.equal(await page.locator(sel('orbit.shape', 'h3')).evaluate((e) => getComputedStyle(e).breakAfter), 'avoid');
  // The transfers table and the inclination chart fit in half a page: kept whole.
  assert.equal(await breaks('[data-part="table:transfers"]'), 'avoid');
  assert.equal(await breaks('[data-part="plot:inclination"]'), 'avoid');
  await p.close();
});

test('"Print this question" prints that panel alone', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  // The print dialog is stubbed; the print view is checked while the panel's flag is set.
  await page.evaluate(() => { window.print = () => { window.__printCalls = (window.__printCalls ?? 0) + 1; }; });
  await page.locator(sel('orbit.two_points', 'button.print-one')).click();
  assert.equal(await page.evaluate(() => window.__printCalls), 1);
  await page.emulateMedia({ media: 'print' });
  const shown = await page.evaluate(() => [...document.querySelectorAll('[data-problem], .block, header.site')].filter((e) => getComputedStyle(e).display !== 'none').map((e) => e.dataset.problem ?? e.className));
  assert.deepEqual(shown, ['orbit.two_points']);
  await page.evaluate(() => dispatchEvent(new Event('afterprint')));
  const after = await page.evaluate(() => [...document.querySelectorAll('[data-problem]')].filter((e) => getComputedStyle(e).display !== 'none').length);
  assert.ok(after > 5, 'every panel prints again after');
  await p.close();
});

test('a worked solution lists its symbols, with their quantity and unit, and the handout prints them', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  await open(page, 'transfer.hohmann');
  await page.locator(sel('transfer.hohmann', 'details.work > summary')).click();
  const box = page.locator(sel('transfer.hohmann', 'details.symbols'));
  await box.locator('summary').click();
  const rows = await box.locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [tr.dataset.symbol, ...[...tr.cells].map((c) => c.textContent.trim())]));
  const of = (tex) => rows.find((r) => r[0] === tex);
  // The phase angle is θ_ph in degrees (it was ϕ, the azimuth's letter), the periapsis speed
  // of the transfer v_(p,t) alone; every symbol once, each with a quantity and a unit.
  assert.deepEqual(of('\\theta_{ph}')?.slice(2), ["phase angle: the target's lead over the spacecraft at departure", '°']);
  assert.match(of('v_{p,t}')?.[2] ?? '', /periapsis/);
  assert.ok(!rows.some((r) => r[0] === '\\phi' || r[0] === 'v_{t1}'), JSON.stringify(rows.map((r) => r[0])));
  assert.equal(new Set(rows.map((r) => r[0])).size, rows.length);
  assert.ok(rows.length >= 15 && rows.every((r) => r[2] && r[3]), JSON.stringify(rows));
  // Each symbol as the formulas draw it: MathML.
  assert.equal(await box.locator('tbody th math').count(), rows.length);
  // On paper every panel's work and symbols are open, the list under its caption.
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await page.emulateMedia({ media: 'print' });
  const printed = await page.locator(sel('orbit.shape', 'details.symbols')).evaluate((d) => ({
    open: d.open, shown: getComputedStyle(d).display !== 'none', caption: getComputedStyle(d.querySelector('caption')).position,
    rows: d.querySelectorAll('tbody tr').length }));
  assert.deepEqual({ ...printed, rows: printed.rows > 10 }, { open: true, shown: true, caption: 'static', rows: true });
  await p.close();
});

test('Ctrl+P prints every chapter, those not opened yet too', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  const parts = await page.locator('#toc-list a[data-go]').evaluateAll((as) => as.map((a) => a.dataset.go).filter((k) => !document.querySelector(`section.topic[id="${k}"]`)));
  const unbuilt = await page.locator('section.topic:not([data-built])').evaluateAll((s) => s.map((e) => e.id));
  assert.ok(unbuilt.length >= 3, `chapters not built before printing: ${unbuilt}`);
  // What the page held when the print was laid out: afterprint follows the layout.
  await page.evaluate(() => addEventListener('afterprint', () => {
    window.__printed = [...document.querySelectorAll('#toc-list a[data-go]')].map((a) => a.dataset.go)
      .filter((k) => !document.querySelector(`section.topic[id="${k}"]`) && !document.querySelector(`[data-problem="${k}"], [data-part="${k}"]`));
  }));
  // Chromium prints (a PDF here, as the print dialog's preview does) with beforeprint and
  // afterprint around the layout.
  const pdf = await page.pdf({ format: 'A4' });
  assert.deepEqual(await page.evaluate(() => window.__printed), [], 'parts missing from the printed page');
  assert.ok(parts.length >= 20, `${parts.length} parts in the contents`);
  // Each chapter starts a page (the print stylesheet): as many pages at least as chapters.
  const pages = pdf.toString('latin1').match(/\/Type\s*\/Page(?!s)/g)?.length ?? 0;
  const chapters = await page.locator('section.topic').count();
  assert.ok(pages >= chapters, `${pages} pages for ${chapters} chapters`);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('every drawing prints at its screen shape', async () => {
  // A wide, low screen: the drawings' boxes are clamped in height there (max-height 78vh), and
  // printed at their CSS aspect-ratio they came out of shape (the Earth a tall oval).
  const p = await openPage(env, env.url, { viewport: { width: 1280, height: 720 } });
  const { page } = p;
  await ready(page);
  await openAll(page);
  const shapes = () => page.locator('canvas[data-plot]').evaluateAll((cs) => cs.filter((c) => c.getClientRects().length).map((c) => {
    const r = c.getBoundingClientRect();
    return { plot: c.dataset.plot, ratio: r.width / r.height, bitmap: c.width / c.height };
  }));
  const screen = await shapes();
  assert.ok(screen.length >= 8, `${screen.length} drawings`);
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await page.emulateMedia({ media: 'print' });
  const printed = await shapes();
  for (const s of screen) {
    const q = printed.find((x) => x.plot === s.plot);
    assert.ok(q && Math.abs(q.ratio / s.ratio - 1) < 0.02, `${s.plot}: ${s.ratio.toFixed(3)} on screen, ${q?.ratio.toFixed(3)} printed`);
    assert.ok(Math.abs(q.bitmap / q.ratio - 1) < 0.02, `${s.plot}: a ${q.bitmap.toFixed(3)} bitmap in a ${q.ratio.toFixed(3)} box`);
  }
  assert.deepEqual(p.problems, []);
  await p.close();
});
