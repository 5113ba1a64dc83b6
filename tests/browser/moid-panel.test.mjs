// One answer, one number (issue 25, point 5), in the MOID panel and every panel's boxes:
// - a quantity given in two units (a1_au, a1_km) is one field with a unit menu, not two rows of
//   one label (before: "Semi-major axis a_1" twice), and the old key still restores (web/pairs.mjs);
// - long numbers read in digit groups (11 163 473 km) while the cell's text and its copy stay
//   the plain number (web/digits.mjs); a Julian date stays one run of digits;
// - no box's placeholder is cut (before: "default 2451" in the epoch box), on a desktop and a phone.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, open, openAll, fill, output, sel, chooseUnit, PHONE } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());
const P = 'orbit.moid';

test('the MOID panel: a_1 once with a unit menu; the au key restores into it; long numbers in groups', async () => {
  const { page, problems } = await openPage(env, `${env.url}#c=precise&${P}:orbit1=&${P}:a1_au=1.5&${P}:e1=0.1`);
  await ready(page);
  await open(page, P);
  const panel = page.locator(sel(P));
  for (const label of ['Semi-major axis a_1', 'Semi-major axis a_2'])
    assert.equal(await panel.locator('label', { hasText: label }).count(), 1, label);
  assert.equal(await panel.locator('[data-input="a1_au"]').count(), 0, 'no second box for a_1 in au');
  const a1 = panel.locator('[data-input="a1_km"]'), unit = panel.locator('[data-unit="a1_km"]');
  assert.equal(await a1.inputValue(), '1.5');
  assert.equal(await unit.inputValue(), 'AU');
  const byAu = await output(page, P, 'moid_au');
  assert.ok(byAu > 0 && byAu < 1, `MOID ${byAu} au`);
  // The same orbit typed in km gives the same MOID.
  await chooseUnit(unit, 'km');
  assert.equal(await a1.inputValue(), '224396806.05');   // 1.5 × 149597870.7 to the box's 12 digits
  assert.equal(await output(page, P, 'moid_au'), byAu);
  await page.waitForFunction(() => location.hash.includes('orbit.moid:a1_km=224396806.05'));

  assert.deepEqual(problems, []);
});

test('long numbers in digit groups: Earth–Halley 11163473 km shows as 11 163 473 and copies as typed', async () => {
  const { page, problems } = await openPage(env, env.url);
  await ready(page);
  await open(page, P);
  const panel = page.locator(sel(P));
  const cell = panel.locator('[data-output="moid_km"]');
  assert.equal(await cell.textContent(), '11163473');
  const gaps = await cell.evaluate((td) => {
    const r = document.createRange();
    r.selectNodeContents(td.firstChild);
    let right = r.getBoundingClientRect().right;
    return [...td.querySelectorAll('.g')].map((g) => { const b = g.getBoundingClientRect(); const gap = b.left - right; right = b.right; return [g.textContent, gap]; });
  });
  assert.deepEqual(gaps.map(([t]) => t), ['163', '473']);
  for (const [t, gap] of gaps) assert.ok(gap >= 2, `the gap before ${t} is ${gap} px`);
  await panel.locator('tr:has([data-output="moid_km"]) button.copy').click();
  assert.equal(await page.evaluate(() => window.__clip.at(-1)), '11163473');
  const jd = panel.locator('[data-output="epoch_jd"]');
  assert.equal(await jd.textContent(), '2439875.5');
  assert.equal(await jd.locator('.g').count(), 0);
  assert.deepEqual(problems, []);
});

/** Every text box whose placeholder is wider than the box (in the box's own font). */
const cutPlaceholders = (page) => page.evaluate(() => {
  const ctx = document.createElement('canvas').getContext('2d');
  const cut = [];
  for (const i of document.querySelectorAll('input[placeholder]')) {
    if (!i.getClientRects().length) continue;
    const s = getComputedStyle(i);
    ctx.font = `${s.fontStyle} ${s.fontWeight} ${s.fontSize} ${s.fontFamily}`;
    const room = i.clientWidth - parseFloat(s.paddingLeft) - parseFloat(s.paddingRight);
    const need = ctx.measureText(i.placeholder).width;
    if (need > room + 0.5) cut.push(`${i.closest('[data-problem]')?.dataset.problem ?? i.id} ${i.dataset.input ?? ''} "${i.placeholder}" ${need.toFixed(0)} > ${room.toFixed(0)} px`);
  }
  return cut;
});

test('no box\'s placeholder is cut, on a desktop (1280 px) and a phone (390 px)', async () => {
  const { page } = await openPage(env, env.url);
  await ready(page);
  await openAll(page);
  for (const d of await page.locator('details.advanced').all()) await d.evaluate((e) => { e.open = true; });
  const boxes = await page.locator('input[placeholder]').count();
  assert.ok(boxes > 150, `${boxes} boxes with a placeholder`);
  assert.deepEqual(await cutPlaceholders(page), [], '1280 px');
  await page.setViewportSize(PHONE.viewport);
  assert.deepEqual(await cutPlaceholders(page), [], '390 px');
});
