// "Show the work" in the units the results are shown in; rule lines in labels, not keys; the
// phone's unit menus and Copy buttons; the triangle's hover readout; orbit labels that do not
// overlap.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, chooseUnit, halleyByElements, output, near, sel, frames, PHONE, openAll } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());

test('Question 4 in AU and Julian years: the worked steps give their values in those units', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const P = 'orbit.shape';
  await halleyByElements(page);
  await chooseUnit(page.locator(sel(P, 'table.outputs select[aria-label="Unit of Period T"]')), 'yr');
  await page.locator(sel(P, 'details.work > summary')).click();
  const answer = (title) => page.locator(sel(P, 'li.step')).filter({ has: page.locator('h4', { hasText: title }) }).first().locator('.answer').textContent();
  // T = 2π √(a³/μ_Sun) = 2376788693 s (years.test.mjs): 75.3159 Julian years, the table's figure.
  const T = await answer(/^Period/);
  const m = /= ([\d.]+) Julian years \(([\d.]+) s, the unit of the numbers above\)/.exec(T);
  assert.ok(m, `the period step reads "${T}"`);
  near(Number(m[1]), 2376788693 / (365.25 * 86400), 1e-3, 'period step, Julian years');
  near(Number(m[2]), 2376788693, 5, 'period step, s');
  near(Number(m[1]), await output(page, P, 'period_s'), 1e-3, 'the step and the table agree');
  // Periapsis radius a(1 − e) = 0.5859 AU (8.766e7 km), in the AU the lengths are shown in.
  const rp = await answer(/^Periapsis radius/);
  const q = /= ([\d.]+) AU \(([\d.]+) km/.exec(rp);
  assert.ok(q, `the periapsis step reads "${rp}"`);
  near(Number(q[1]), 17.834144 * (1 - 0.9671429), 1e-5, 'r_p in AU');
  near(Number(q[2]) / 149597870.7, Number(q[1]), 1e-5, 'r_p in km is the same length');
  // A new unit rebuilds the open work.
  await chooseUnit(page.locator(sel(P, 'table.outputs select[aria-label="Unit of Period T"]')), 'd');
  assert.match(await answer(/^Period/), /= 27509\.\d+ days \(/);
  await chooseUnit(page.locator(sel(P, 'table.outputs select[aria-label="Unit of Period T"]')), 's');
  assert.doesNotMatch(await answer(/^Period/), /\(/, 'in the core’s unit the value stands alone');
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('every panel’s rule line names its inputs by their labels, no key as a bare word', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const panels = await page.locator('section.panel[data-problem]').evaluateAll((els) => els.map((el) => ({
    id: el.dataset.problem,
    rule: el.querySelector('p.rule')?.textContent ?? '',
    keys: [...el.querySelectorAll('[data-input]')].map((i) => i.dataset.input),
    labels: [...el.querySelectorAll('label[for], table.outputs th[scope=row]')].map((l) => l.textContent.trim()).filter(Boolean),
  })));
  assert.ok(panels.length >= 20, `${panels.length} panels`);
  let checked = 0;
  for (const { id, rule, keys, labels } of panels) {
    if (!rule) continue;
    checked++;
    // What is left once the labels are taken out ("eccentricity e" names e by its label).
    let rest = rule;
    for (const l of labels.sort((a, b) => b.length - a.length)) rest = rest.split(new RegExp(l.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'), 'gi')).join(' ');
    for (const k of keys) assert.doesNotMatch(rest, new RegExp(`(?<![\\w.])${k}(?![\\w])`), `${id}: key ${k} in "${rule}"`);
    assert.match(rule, /^[A-Z]/, `${id}: "${rule}"`);
  }
  assert.ok(checked >= 20, `${checked} rule lines`);
  // The help under each field too: the schema's help names keys for the CLI (the common μ row's
  // "radius_km", the date's window keys); the page says the labels.
  const helps = await page.locator('section.panel[data-problem]').evaluateAll((els) => els.flatMap((el) => {
    const keys = new Set([...el.querySelectorAll('[data-input], [data-output]')].map((i) => i.dataset.input ?? i.dataset.output));
    return [...el.querySelectorAll('small.help')].map((s) => ({ id: el.dataset.problem, help: s.textContent, keys: [...keys].filter((k) => k.includes('_')) }));
  }));
  assert.ok(helps.length >= 100, `${helps.length} help texts`);
  for (const { id, help, keys } of helps) for (const k of keys) assert.ok(!new RegExp(`(?<![\\w.])${k}(?![\\w])`).test(help), `${id}: key ${k} in the help "${help}"`);
  const mu = await page.locator(sel('orbit.shape', '[data-input="mu_km3s2"]')).evaluate((i) => document.getElementById(i.getAttribute('aria-describedby')).textContent);
  assert.equal(mu, "overrides the central body's μ; its radius stays, unless body radius for altitudes is given too");
  const shape = await page.locator(sel('orbit.shape', 'p.rule')).textContent();
  assert.equal(shape, 'Give exactly two of periapsis radius r_p, apoapsis radius r_a, semi-major axis a, eccentricity e, semi-latus rectum p, period T.');
  assert.match(await page.locator(sel('orbit.two_points', 'p.rule')).textContent(), /^Give radius r₁ or altitude of point 1, and radius r₂ or altitude of point 2/);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('phone: "Julian years" shows whole, and every results table keeps its Copy buttons on screen', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  // The period's menus (an input's and an output's) as wide as "Julian years" plus the arrow.
  for (const s of ['[data-unit="period_s"]', 'table.outputs select[aria-label="Unit of Period T"]']) {
    const menu = page.locator(sel('orbit.shape', s));
    await chooseUnit(menu, 'yr');
    const fit = await menu.evaluate((m) => {
      const c = document.createElement('canvas').getContext('2d');
      const cs = getComputedStyle(m);
      c.font = `${cs.fontSize} ${cs.fontFamily}`;
      return { need: c.measureText(m.selectedOptions[0].textContent).width, have: m.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - 16 };
    });
    assert.ok(fit.have >= fit.need, `${s}: "Julian years" needs ${fit.need} px, the menu has ${fit.have}`);
  }
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= innerWidth), 'the page scrolls sideways');
  // Each results table: its Copy buttons inside the screen and its scroll box, at the start and
  // scrolled to the end; a table wider than its box says it scrolls. At the page's own type size
  // every table fits the phone (phone.test.mjs); at 200% (WCAG 1.4.4, text resized) some do not.
  const check = () => page.locator('.results').evaluateAll(async (boxes) => {
    const out = [];
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    let wide = 0;
    for (const box of boxes) {
      const buttons = [...box.querySelectorAll('table.outputs button.copy')].filter((b) => b.offsetParent);
      if (!buttons.length) continue;
      const over = box.scrollWidth > box.clientWidth + 1;
      if (over) {
        wide++;
        const cue = getComputedStyle(box.querySelector('table.outputs > caption'), '::after').content;
        if (!/scroll sideways/.test(cue)) out.push(`${box.closest('[data-problem]').dataset.problem}: no scroll cue`);
      }
      for (const left of [0, box.scrollWidth]) {
        box.scrollLeft = left;
        await frame();
        const r = box.getBoundingClientRect();
        for (const b of buttons) {
          const q = b.getBoundingClientRect();
          if (q.left < Math.max(0, r.left) - 0.5 || q.right > Math.min(innerWidth, r.right) + 0.5) out.push(`${b.getAttribute('aria-label')} at ${Math.round(q.left)}–${Math.round(q.right)} px, scroll ${left}`);
        }
      }
      box.scrollLeft = 0;
    }
    return { out, wide };
  });
  assert.deepEqual((await check()).out, []);
  await page.evaluate(() => { document.documentElement.style.fontSize = '200%'; });
  await frames(page);
  const large = await check();
  assert.deepEqual(large.out, [], 'at 200% type');
  assert.ok(large.wide > 0, 'no results table is wider than the phone at 200% type: the cue is untested');
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('the velocity triangle reads out the arrow or bar under the pointer, with its unit', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const canvas = page.locator('canvas[data-plot="triangle"]');
  await canvas.scrollIntoViewIfNeeded();
  await frames(page);
  const hits = JSON.parse((await canvas.getAttribute('data-hits')) ?? '[]');
  assert.deepEqual(hits.map((x) => x[0]).slice(0, 3), ['Site velocity', 'Orbital velocity', 'ΔV']);
  assert.equal(hits.length, 6, 'three arrows and three bars');
  const alt = await page.locator('#alt-triangle').textContent();
  const box = await canvas.boundingBox();
  const readout = page.locator('.plot-triangle .readout');
  const read = async ([, x, y]) => {
    await page.mouse.move(box.x + x, box.y + y);
    await readout.waitFor({ state: 'visible' });
    return readout.textContent();
  };
  // The readouts carry the figures the text alternative gives (the core's launch.delta_v outputs).
  const site = await read(hits[0]);
  assert.match(site, /^Site velocity/);
  assert.ok(site.includes(`${/site velocity ([\d.]+) m\/s/.exec(alt)[1]} m/s`), site);
  const orbit = await read(hits[1]);
  assert.ok(orbit.includes(`v_orbit = ${/orbital velocity ([\d.]+) km\/s/.exec(alt)[1]} km/s`), orbit);
  const dv = await read(hits[2]);
  assert.ok(dv.includes(`ΔV = ${/ΔV ([\d.]+) km\/s/.exec(alt)[1]} km/s`), dv);
  const shortcut = await read(hits[5]);
  assert.ok(shortcut.includes(`ΔV_shortcut = ${/shortcut gives ([\d.]+) km\/s/.exec(alt)[1]} km/s`), shortcut);
  // Away from every arrow and bar: no readout.
  await page.mouse.move(box.x + 3, box.y + box.height - 3);
  await readout.waitFor({ state: 'hidden' });
  assert.deepEqual(p.problems, []);
  await p.close();
});

const overlaps = (a, b) => a[1] < b[3] && b[1] < a[3] && a[2] < b[4] && b[2] < a[4];
async function labelBoxes(page) {
  await frames(page);
  const c = page.locator('canvas[data-plot="orbit"]');
  const { w, h } = await c.evaluate((e) => ({ w: e.clientWidth, h: e.clientHeight }));
  const boxes = JSON.parse((await c.getAttribute('data-labels')) ?? '[]');
  // A text's box, a marker's ('•') and a legend row's (unnamed): no text overlaps another box.
  const isText = (b) => b[0] && b[0] !== '•';
  for (let i = 0; i < boxes.length; i++) {
    const b = boxes[i];
    // (A legend row may run past a phone's edge: an orbit's name can be long; a marker may lie
    // outside the frame.)
    if (isText(b)) assert.ok(b[1] >= 0 && b[2] >= 0 && b[3] <= w && b[4] <= h, `label ${b[0]} at ${b.slice(1)} leaves the ${w} × ${h} canvas`);
    for (let j = 0; j < i; j++) {
      if (isText(b) || isText(boxes[j])) assert.ok(!overlaps(b, boxes[j]), `"${b[0]}" ${b.slice(1)} overlaps "${boxes[j][0]}" ${boxes[j].slice(1)}`);
    }
  }
  return boxes.filter(isText).map((b) => b[0]);
}

test('orbit labels: Earth’s and Halley’s, and four Earth orbits together, do not overlap', async () => {
  for (const opts of [{}, PHONE]) {
    const p = await openPage(env, env.url, opts);
    const { page } = p;
    await ready(page);
    await openAll(page);
    await page.getByRole('button', { name: /Earth’s orbit and Halley’s comet/ }).click();
    const sun = await labelBoxes(page);
    // Both perihelia are labelled (they sit 0.41 AU apart, a label's width at this zoom), each with
    // its ν = 0° (the position marker sits on the perihelion), clear of both markers.
    assert.equal(sun.filter((t) => /^perihelion/.test(t)).length, 2, `labels: ${sun}`);
    assert.ok(sun.includes('perihelion, ν = 0°'), `labels: ${sun}`);
    assert.ok(!sun.includes('ν = 0°'), `labels: ${sun}`);
    await page.locator('.plot-orbit input[type=radio][value=earth]').check();
    const form = page.locator('form[aria-label="Add a catalogue orbit"]');
    for (const name of await form.locator('option').allTextContents()) {
      await form.locator('select').selectOption(name);
      await form.getByRole('button', { name: 'Add' }).click();
    }
    const earth = await labelBoxes(page);
    assert.ok(earth.filter((t) => /^perigee/.test(t)).length >= 2, `labels: ${earth}`);
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('a unit menu holds its unit alone until it is first used; a key, a pointer or a permalink fills it', async () => {
  const P = 'orbit.shape', T = sel(P, 'table.outputs select[aria-label="Unit of Period T"]');
  const list = (page, s) => page.locator(s).evaluate((m) => [...m.options].map((o) => o.value));
  // In the HTML, as written ahead (JavaScript off): each menu's one option.
  const off = await openPage(env, env.url, { javaScriptEnabled: false });
  const menus = await off.page.locator(sel(P, 'select.unit')).evaluateAll((ms) => ms.map((m) => m.options.length));
  assert.ok(menus.length >= 8 && menus.every((n) => n === 1), JSON.stringify(menus));
  await off.close();
  // In the page: still one, until the keyboard reaches it; ArrowDown then picks the next unit.
  const p = await openPage(env, env.url);
  await ready(p.page);
  assert.deepEqual(await list(p.page, T), ['s']);
  await p.page.locator(T).focus();
  const all = await list(p.page, T);
  assert.ok(all.length >= 5 && all[0] === 's' && all.includes('yr'), JSON.stringify(all));
  await p.page.keyboard.press('ArrowDown');
  assert.equal(await p.page.locator(T).inputValue(), all[1]);
  // A pointer on another fills it before its list opens.
  const rp = sel(P, '[data-unit="rp_km"]');
  assert.equal((await list(p.page, rp)).length, 1);
  await p.page.locator(rp).dispatchEvent('pointerdown');
  assert.ok((await list(p.page, rp)).includes('AU'));
  assert.deepEqual(p.problems, []);
  await p.close();
  // A permalink's unit is chosen, its list whole; the panel's result is in it.
  const q = await openPage(env, `${env.url}#orbit.shape:o.period_s=h&orbit.shape:rp_km=1~AU`);
  await ready(q.page);
  assert.equal(await q.page.locator(T).inputValue(), 'h');
  assert.equal(await q.page.locator(rp).inputValue(), 'AU');
  assert.equal(await q.page.locator(sel(P, '[data-input="rp_km"]')).inputValue(), '1');
  assert.deepEqual(await list(q.page, T), all);
  assert.deepEqual(q.problems, []);
  await q.close();
});
