// The page on a phone (390 × 844 CSS px, touch, as an iPhone 12–14): one finger scrolls the page
// over every drawing, two fingers pinch-zoom the orbit drawing, the triangle fits the screen,
// every target is at least 24 × 24 CSS px (WCAG 2.2 2.5.8), text inputs use 16 px type (iOS
// Safari zooms into smaller ones on focus) and a table wider than the screen says it scrolls.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, frames, ink, PHONE, openAll, open } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());

/** A one-finger (or, with `spread`, two-finger) touch drag through CDP, as a phone sends it. */
async function touchDrag(cdp, from, to, { spread = 0, steps = 12 } = {}) {
  const points = (x, y, s) => (s ? [{ x: x - s, y, id: 1 }, { x: x + s, y, id: 2 }] : [{ x, y, id: 1 }]);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(from.x, from.y, spread) });
  for (let k = 1; k <= steps; k++) {
    const t = k / steps;
    const s = spread && (to.spread ?? spread);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t, spread + (s - spread) * t) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

test('one finger scrolls the page over every drawing; two fingers zoom the orbit drawing', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const cdp = await p.context.newCDPSession(page);
  for (const plot of ['orbit', 'triangle', 'inclination']) {
    const canvas = page.locator(`canvas[data-plot="${plot}"]`);
    // The canvas' top 150 px below the screen's top; a downward drag over it scrolls the page up.
    await canvas.evaluate((c) => window.scrollTo(0, c.getBoundingClientRect().top + scrollY - 150));
    const box = await canvas.boundingBox();
    const y0 = await page.evaluate(() => scrollY);
    const x = box.x + box.width / 2, top = box.y + 10, bottom = Math.min(box.y + box.height - 10, 830);
    assert.ok(y0 > 150 && bottom - top > 150, `${plot}: ${bottom - top} px of canvas on screen to drag over, page at ${y0}`);
    await touchDrag(cdp, { x, y: top }, { x, y: bottom });
    await page.waitForTimeout(300);
    const moved = y0 - (await page.evaluate(() => scrollY));
    assert.ok(moved > 100, `a drag over the ${plot} drawing scrolled the page ${moved} px`);
  }
  // The triangle fits on the screen with room to spare (it was 600 of 844 px).
  const tri = await page.locator('canvas[data-plot="triangle"]').boundingBox();
  assert.ok(tri.height <= 0.7 * 844 + 1, `triangle ${tri.height} px tall`);
  assert.ok(tri.height >= 400, `triangle ${tri.height} px tall, too small for its two parts`);
  // The caption tells a touch user how to pan and zoom.
  assert.match(await page.locator('figure.plot-orbit figcaption').textContent(), /two fingers pan and pinch-zoom/);
  // Two fingers spreading apart zoom the orbit drawing in (its image changes) and the page stays.
  const orbit = page.locator('canvas[data-plot="orbit"]');
  await orbit.scrollIntoViewIfNeeded();
  await frames(page);
  const before = await ink(page, 'orbit');
  const b = await orbit.boundingBox();
  const c = { x: b.x + b.width / 2, y: b.y + b.height / 2 };
  const yBefore = await page.evaluate(() => scrollY);
  await touchDrag(cdp, c, { ...c, spread: 120 }, { spread: 30 });
  await frames(page);
  const after = await ink(page, 'orbit');
  assert.notEqual(after.h, before.h, 'a pinch left the orbit drawing as it was');
  assert.ok(Math.abs((await page.evaluate(() => scrollY)) - yBefore) < 40, 'a pinch on the drawing scrolled the page');
  assert.deepEqual(p.problems, []);
  await p.close();
});

/** Every visible control smaller than 24 × 24 CSS px, as "tag text: w×h". */
const smallTargets = (page) => page.evaluate(() => {
  const out = [];
  const controls = document.querySelectorAll('a[href], button, input, select, summary, textarea, [tabindex]:not([tabindex="-1"])');
  for (const el of controls) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0 || el.closest('[hidden], .offscreen') || el.matches('.skip:not(:focus)')) continue;
    if (el.matches('.formula, .substituted, .results, .scroll')) continue;   // scroll boxes, not targets
    if (r.width < 24 || r.height < 24) out.push(`${el.tagName.toLowerCase()}${el.type ? `[${el.type}]` : ''} ${(el.textContent || el.getAttribute('aria-label') || '').trim().slice(0, 24)}: ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
  }
  return out;
});

test('every target is at least 24 × 24 px, inputs use 16 px type, wide tables say they scroll', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  // Every disclosure open, so the worked solutions' and overrides' controls count too.
  await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  await frames(page);
  const small = await smallTargets(page);
  assert.deepEqual(small, [], `${small.length} targets under 24 × 24 px`);
  const fonts = await page.locator('input[type=text], input[type=search], select').evaluateAll((els) => [...new Set(els.filter((e) => e.offsetParent).map((e) => getComputedStyle(e).fontSize))]);
  assert.deepEqual(fonts, ['16px'], 'input font sizes');
  // The sites table is wider than the phone: it says so, and its scroll box takes focus.
  const wrap = page.locator('[data-table="launch-sites"]').locator('xpath=ancestor::div[contains(@class,"table-wrap")]');
  const info = await wrap.evaluate((w) => {
    const s = w.querySelector('.scroll');
    // Keyboard users scroll it through its sort buttons, or through the box itself.
    const keys = s.tabIndex === 0 || !!s.querySelector('button');
    return { over: s.scrollWidth > s.clientWidth, cls: s.className, keys, cue: getComputedStyle(w, '::before').content };
  });
  assert.ok(info.over, 'the sites table fits the phone: the test needs a wide one');
  assert.match(info.cls, /overflows/);
  assert.ok(info.keys, 'the scroll box cannot be reached by keyboard');
  assert.match(info.cue, /Scroll sideways/);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('on a desktop the sites table fits and shows no scroll cue', async () => {
  const p = await openPage(env, env.url, { viewport: { width: 1280, height: 900 } });
  const { page } = p;
  await ready(page);
  await openAll(page);
  const cls = await page.locator('[data-table="launch-sites"]').evaluate((t) => t.closest('.scroll').className);
  assert.doesNotMatch(cls, /overflows/);
  const small = await smallTargets(page);
  assert.deepEqual(small, [], `${small.length} targets under 24 × 24 px`);
  await p.close();
});

test('on a phone every results table fits: each quantity above its value, unit and Copy button, the values lined up', async () => {
  // web/style.css lays a result out in two lines on a phone. In one row, as on a desktop,
  // orbit.propagate's table was 39 px wider than the phone (Lagrange ḟ's 15 digits), seven more
  // scrolled sideways by 4-19 px, and the sticky Copy column covered their unit menus.
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const measure = () => page.locator('[data-problem]').evaluateAll((panels) => panels.map((panel) => {
    const box = panel.querySelector('.results');
    const rows = [...box.querySelectorAll('table.outputs tbody tr')].filter((tr) => !tr.hidden);
    const r = (e) => e.getBoundingClientRect();
    const bad = [];
    const rights = new Set();
    for (const tr of rows) {
      const [q, value, unit, copy, answer] = tr.cells;
      const shown = document.body.classList.contains('exercise') ? answer : value;
      if (!(r(q).bottom <= r(shown).top + 0.5)) bad.push(`${q.textContent}: the quantity is beside its value`);
      if (!(r(unit).right <= r(copy).left + 0.5 && r(shown).right <= r(unit).left + 0.5)) bad.push(`${q.textContent}: value, unit and Copy overlap`);
      const menu = unit.querySelector('select');
      if (menu && r(menu).right > r(unit).right + 0.5) bad.push(`${q.textContent}: the unit menu is cut`);
      rights.add(Math.round(r(value).right));
    }
    return { id: panel.dataset.problem, over: box.scrollWidth - box.clientWidth, rows: rows.length, bad, rights: rights.size };
  }));
  const got = await measure();
  assert.ok(got.length >= 20, `${got.length} panels`);
  for (const t of got) {
    assert.equal(t.over, 0, `${t.id}: the results table is ${t.over} px wider than the phone`);
    assert.ok(t.rows >= 1, `${t.id}: no results`);
    assert.deepEqual(t.bad, [], t.id);
    assert.equal(t.rights, 1, `${t.id}: the values end at ${t.rights} different places`);
  }
  // The tables stay tables for a screen reader (explicit roles in web/form.mjs).
  const table = page.locator('[data-problem="orbit.propagate"]').getByRole('table', { name: 'Results' });
  assert.equal(await table.getByRole('rowheader', { name: 'Lagrange g', exact: true }).count(), 1);
  assert.equal(await table.getByRole('columnheader', { name: 'Value' }).count(), 1);
  assert.ok((await table.getByRole('row').count()) >= 17);
  assert.ok((await table.getByRole('cell').count()) >= 3 * 16);
  // Exercise mode: the answer box takes the value's place.
  await page.getByRole('button', { name: 'Settings', exact: true }).click();
  await page.locator('#exercise').check();
  await frames(page);
  for (const t of await measure()) assert.deepEqual(t.bad, [], `exercise mode: ${t.id}`);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('on a phone every example value shows whole in its box', async () => {
  // A field without a unit spans the unit's column (web/style.css): the launch date's box
  // showed "2024-0" of 2024-03-20.
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const cut = await page.locator('section.panel[data-problem] input[type=text]').evaluateAll((els) => els
    .filter((e) => e.offsetParent && e.value)
    .filter((e) => e.scrollWidth > e.clientWidth)
    .map((e) => `${e.closest('[data-problem]').dataset.problem}:${e.dataset.input} "${e.value}" ${e.scrollWidth}/${e.clientWidth} px`));
  assert.deepEqual(cut, []);
  const date = page.locator('[data-problem="launch.window"] [data-input="date"]');
  assert.equal(await date.inputValue(), '2024-03-20');
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('on a phone every worked solution’s formula wraps to the screen; a screen reader and a desktop get the whole formula', async () => {
  // MathML sets a formula on one line: the GMST substitution was 1,352 px wide, orbit.moid's
  // 994. wasm/tex.mjs cuts a long one into pieces that wrap (mathChunks).
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  await page.evaluate(() => { for (const d of document.querySelectorAll('details.work')) d.open = true; });
  await frames(page);
  const got = await page.evaluate(() => {
    const boxes = [...document.querySelectorAll('li.step .formula, li.step .substituted')];
    const wide = boxes.filter((b) => b.scrollWidth > b.clientWidth).map((b) => `${b.closest('[data-problem]').dataset.problem}: ${b.scrollWidth - b.clientWidth} px, ${b.querySelector('math')?.getAttribute('alttext')}`);
    const chunked = boxes.filter((b) => b.classList.contains('chunked'));
    // The pieces are hidden from screen readers; the whole formula is there, one <math>, unseen.
    const bad = chunked.filter((b) => b.querySelector('.chunks').getAttribute('aria-hidden') !== 'true' || b.querySelectorAll(':scope > math').length !== 1);
    const gmst = document.querySelector('[data-problem="time.gmst"] li.step:nth-child(3) .substituted');
    const lines = new Set([...gmst.querySelectorAll('.chunks > math')].map((m) => Math.round(m.getBoundingClientRect().top)));
    return { boxes: boxes.length, wide, chunked: chunked.length, bad: bad.length, gmstLines: lines.size, gmstWhole: gmst.querySelector(':scope > math').getAttribute('alttext') };
  });
  assert.ok(got.boxes >= 150, `${got.boxes} formulas`);
  assert.deepEqual(got.wide, []);
  assert.ok(got.chunked >= 20, `${got.chunked} formulas in pieces`);
  assert.equal(got.bad, 0);
  assert.ok(got.gmstLines >= 5, `the GMST substitution on ${got.gmstLines} lines`);
  assert.match(got.gmstWhole, /^= \\left\(67310\.54841/);
  const snapshot = await page.locator('[data-problem="time.gmst"] li.step:nth-child(3) .substituted').ariaSnapshot();
  assert.equal((snapshot.match(/- math/g) ?? []).length, 1, snapshot);
  assert.deepEqual(p.problems, []);
  await p.close();
  // A desktop shows the whole formula and no pieces.
  const d = await openPage(env, env.url);
  await ready(d.page);
  await openAll(d.page);
  const box = d.page.locator('[data-problem="time.gmst"] li.step:nth-child(3) .substituted');
  await d.page.locator('[data-problem="time.gmst"] details.work > summary').click();
  assert.equal(await box.locator('.chunks').isVisible(), false);
  assert.equal(await box.locator(':scope > math').evaluate((m) => m.getBoundingClientRect().width > 600), true);
  await d.close();
});

test('on a phone a wide data table keeps its row names and caption in view as it scrolls sideways', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const got = await page.locator('table.data').evaluateAll(async (tables) => {
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const out = [];
    for (const t of tables) {
      const box = t.closest('.scroll');
      if (!box || box.scrollWidth <= box.clientWidth + 1 || !t.tBodies[0].rows.length) continue;
      box.scrollLeft = box.scrollWidth;
      await frame();
      const left = box.getBoundingClientRect().left;
      const name = t.tBodies[0].rows[0].cells[0], head = t.tHead.rows[0].cells[0];
      out.push({ table: t.dataset.table, scrolled: box.scrollLeft, name: name.getBoundingClientRect().left - left, head: head.getBoundingClientRect().left - left,
        caption: t.caption.getBoundingClientRect().left - left, opaque: getComputedStyle(name).backgroundColor !== 'rgba(0, 0, 0, 0)' });
      box.scrollLeft = 0;
    }
    return out;
  });
  assert.ok(got.some((t) => t.table === 'launch-sites'), JSON.stringify(got));
  for (const t of got) {
    assert.ok(t.scrolled > 50, `${t.table} did not scroll`);
    for (const k of ['name', 'head', 'caption']) assert.ok(Math.abs(t[k]) <= 2, `${t.table}: its ${k} is ${t[k]} px from the box's left edge`);
    assert.ok(t.opaque, `${t.table}: the numbers show through its row names`);
  }
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('on a phone the sticky contents bar is opaque, light and dark: no text shows through it', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  for (const theme of ['light', 'dark']) {
    const bg = await page.evaluate((t) => { document.documentElement.dataset.theme = t; return getComputedStyle(document.querySelector('nav.toc')).backgroundColor; }, theme);
    assert.match(bg, /^rgb\(\d+, \d+, \d+\)$/, `${theme}: the bar's background is ${bg}`);
  }
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('on a phone the header\'s controls sit behind a Settings button, and the first screen shows the calculator; a desktop shows them', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  const toggle = page.getByRole('button', { name: 'Settings', exact: true });
  assert.equal(await page.locator('#preset').isVisible(), false);
  const top = await page.locator('[data-problem="orbit.shape"] h3').evaluate((e) => e.getBoundingClientRect().top);
  assert.ok(top < 844 / 2, `the first panel's title is ${top} px down the 844 px screen`);
  await toggle.click();
  assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
  for (const id of ['preset', 'theme', 'exercise']) assert.equal(await page.locator(`#${id}`).isVisible(), true, id);
  await page.locator('#preset').selectOption('precise');
  await page.waitForFunction(() => location.hash.includes('c=precise'));
  await toggle.click();
  assert.equal(await page.locator('#preset').isVisible(), false);
  await p.close();
  const d = await openPage(env, env.url);
  await ready(d.page);
  assert.equal(await d.page.locator('#preset').isVisible(), true);
  assert.equal(await d.page.getByRole('button', { name: 'Settings', exact: true }).isVisible(), false);
  assert.deepEqual([...p.problems, ...d.problems], []);
  await d.close();
});

test('on a phone the launch scenarios are cards: the ΔV answers in view without scrolling sideways', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await open(page, 'table:scenarios');
  const table = page.locator('table[data-table="launch-scenarios"]');
  await table.scrollIntoViewIfNeeded();
  // As a table it showed 4 of its 10 columns on the 390 px screen; the ΔV columns lay at its
  // right, off the screen.
  const first = table.locator('tbody tr').first();
  // The first row's cells under the headings "ΔV triangle" and "ΔV shortcut".
  const cells = await table.evaluate((t) => ['ΔV triangle', 'ΔV shortcut'].map((name) => {
    const col = [...t.tHead.rows[0].cells].findIndex((th) => th.textContent.startsWith(name));
    const td = t.tBodies[0].rows[0].cells[col];
    const r = td.getBoundingClientRect();
    return { name, label: td.dataset.label, text: td.textContent.trim(), left: r.left, right: r.right, shown: getComputedStyle(td, '::before').content };
  }));
  for (const c of cells) assert.ok(c.left >= 0 && c.right <= 390, `${c.name} ${c.text} at ${c.left.toFixed(0)}–${c.right.toFixed(0)} px on a 390 px screen`);
  // Each named beside its value.
  assert.deepEqual(cells.map((c) => c.label), ['ΔV triangle (km/s)', 'ΔV shortcut (km/s)']);
  assert.match(cells[0].shown, /ΔV triangle/);
  // Nothing scrolls sideways: the page, and the table's own box.
  const over = await table.evaluate((t) => [document.scrollingElement.scrollWidth - innerWidth, t.closest('.scroll').scrollWidth - t.closest('.scroll').clientWidth]);
  assert.deepEqual(over, [0, 0]);
  // The values are the scenario's: the drawing's description of scenario 1 (drawn by default)
  // gives the same ΔV and shortcut, and the other columns are there too, each with its name.
  const said = await page.locator('figure.plot-triangle figcaption').textContent();
  assert.ok(said.includes(`ΔV ${cells[0].text} km/s`) && said.includes(`shortcut gives ${cells[1].text} km/s`), `${cells.map((c) => c.text)} vs “${said}”`);
  const labels = await first.locator('[data-label]').evaluateAll((els) => els.filter((e) => e.getClientRects().length).map((e) => e.dataset.label));
  assert.equal(labels.length, 9, labels.join(', '));
  // Still a table for a screen reader, its rows and cells named.
  assert.equal(await page.getByRole('table', { name: /Launch scenarios/ }).getByRole('columnheader', { name: /ΔV triangle/ }).count(), 1);
  assert.ok(await page.getByRole('table', { name: /Launch scenarios/ }).getByRole('row').count() >= 4);
  assert.deepEqual(p.problems, []);
  await p.close();
});
