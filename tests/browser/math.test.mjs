// Roots and fractions that read right: in every worked solution a square root's bar spans its
// whole radicand and its sign is as tall as the fraction under it, on screen and in print, both
// where a math font is installed (Debian's DejaVu Math TeX Gyre) and where none is: a second
// Chromium whose fontconfig sees only the DejaVu text fonts, none with an OpenType MATH table.
// Before web/style.css named math fonts, T = 2π√(a³/μ) showed a small √ above a³ alone.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startBrowser, openPage, ready, open, sel } from './helpers.mjs';

const DEJAVU = '/usr/share/fonts/truetype/dejavu';
const noMath = mkdtempSync(join(tmpdir(), 'apsis-nomath-'));
for (const f of ['DejaVuSans.ttf', 'DejaVuSans-Bold.ttf', 'DejaVuSans-Oblique.ttf', 'DejaVuSerif.ttf', 'DejaVuSerif-Italic.ttf', 'DejaVuSansMono.ttf'])
  symlinkSync(join(DEJAVU, f), join(noMath, f));
writeFileSync(join(noMath, 'fonts.conf'), `<?xml version="1.0"?>\n<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">\n<fontconfig><dir>${noMath}</dir><cachedir>${noMath}/cache</cachedir></fontconfig>\n`);
process.once('exit', () => rmSync(noMath, { recursive: true, force: true }));

const withFont = await startBrowser();
const without = await startBrowser({ env: { FONTCONFIG_FILE: join(noMath, 'fonts.conf') } });
test.after(async () => { await withFont.close(); await without.close(); });

/** True when the page's Chromium has the named font (a canvas measures it against DejaVu Sans
 *  Mono, there in both set-ups: a generic family may resolve to the font asked about). */
const hasFont = (page, family) => page.evaluate((f) => {
  const c = document.createElement('canvas').getContext('2d'), text = 'mmmmWil√(';
  c.font = '40px "DejaVu Sans Mono"';
  const mono = c.measureText(text).width;
  c.font = `40px "${f}", "DejaVu Sans Mono"`;
  return c.measureText(text).width !== mono;
}, family);

/** Every square root in the formulas of the panel's open work (a substitution has the same shape), measured from a screenshot: the most ink in one
 *  row above the radicand against the radicand's width, and the sign's ink to the left of the
 *  radicand against the radicand's height (image pixels, ink darker than mid-grey). */
async function radicals(page, problem) {
  const roots = page.locator(sel(problem, 'details.work .formula msqrt'));
  const out = [];
  for (let k = 0, n = await roots.count(); k < n; k++) {
    const root = roots.nth(k);
    // A long formula shows in its pieces on a phone and on paper, its whole <math> kept unseen
    // for screen readers (clipped, web/style.css): the pieces are what is measured there.
    if (!(await root.evaluate((e) => e.children.length === 1 && e.getClientRects().length > 0 && getComputedStyle(e.closest('math')).clipPath === 'none'))) continue;
    await root.scrollIntoViewIfNeeded();
    const [r, f] = await root.evaluate((e) => [e, e.firstElementChild].map((x) => { const b = x.getBoundingClientRect(); return [b.x, b.y, b.width, b.height]; }));
    // Above and below a margin for the bar; none at the sides, where the neighbours' ink is.
    const clip = { x: r[0], y: r[1] - 3, width: r[2], height: r[3] + 6 };
    const png = await page.screenshot({ clip, scale: 'device' });
    const rows = await page.evaluate(async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      return Array.from({ length: c.height }, (_, y) => Array.from({ length: c.width }, (_, x) => { const i = 4 * (y * c.width + x); return d[i] + d[i + 1] + d[i + 2] < 384 ? '#' : '.'; }).join(''));
    }, png.toString('base64'));
    const s = rows[0].length / clip.width;
    const fx0 = Math.round((f[0] - clip.x) * s), fx1 = Math.round((f[0] + f[2] - clip.x) * s), fy0 = Math.round((f[1] - clip.y) * s), fy1 = Math.round((f[1] + f[3] - clip.y) * s);
    // The bar: the row above the radicand's top with the most ink across the radicand's columns.
    // Its columns less one CSS pixel at each end, where the edge of a box and of the ink may differ.
    const bx0 = fx0 + Math.ceil(s), bx1 = fx1 - Math.ceil(s);
    let bar = 0;
    for (let y = 0; y < fy0 + 1; y++) bar = Math.max(bar, [...rows[y].slice(bx0, bx1)].filter((c) => c === '#').length / (bx1 - bx0));
    // The sign: the rows with ink left of the radicand.
    const signRows = rows.map((row, y) => (row.slice(0, Math.max(0, fx0 - 1)).includes('#') ? y : -1)).filter((y) => y >= 0);
    const tall = signRows.length ? (signRows.at(-1) - signRows[0] + 1) / (fy1 - fy0) : 0;
    const reach = signRows.length ? (signRows.at(-1) - fy0) / (fy1 - fy0) : 0;
    out.push({ formula: await root.evaluate((e) => e.closest('math').getAttribute('alttext')), fraction: await root.evaluate((e) => !!e.querySelector('mfrac')), bar, tall, reach, picture: rows.join('\n') });
  }
  return out;
}

async function check(env) {
  const p = await openPage(env, env.url, { deviceScaleFactor: 2 });
  const { page } = p;
  await ready(page);
  await page.evaluate(() => document.fonts.ready);
  let n = 0;
  for (const problem of ['orbit.shape', 'maneuver.plane_change']) {
    await open(page, problem);
    await page.locator(sel(problem, 'details.work > summary')).click();
    for (const media of ['screen', 'print']) {
      await page.emulateMedia({ media });
      const found = await radicals(page, problem);
      assert.ok(found.some((r) => r.fraction), `${problem}: a square root over a fraction in the work`);
      for (const r of found) {
        const what = `${problem} ${r.formula} (${media})`;
        assert.ok(r.bar >= 0.98, `${what}: the bar covers ${(r.bar * 100).toFixed(0)}% of the radicand's width\n${r.picture}`);
        assert.ok(r.tall >= 0.95, `${what}: the √ is ${(r.tall * 100).toFixed(0)}% of the radicand's height\n${r.picture}`);
        assert.ok(r.reach >= 0.9, `${what}: the √ reaches ${(r.reach * 100).toFixed(0)}% of the way down the radicand\n${r.picture}`);
        n++;
      }
    }
    await page.emulateMedia({ media: 'screen' });
  }
  assert.deepEqual(p.problems, []);
  await p.close();
  return n;
}

test('with a math font installed, the root spans and is as tall as its fraction, on screen and in print', async () => {
  const p = await openPage(withFont, 'about:blank', { origin: null });
  assert.ok(await hasFont(p.page, 'DejaVu Math TeX Gyre'), 'this machine has DejaVu Math TeX Gyre (fonts-dejavu-extra, scripts/setup.sh)');
  await p.close();
  assert.ok(await check(withFont) >= 6);
});

test('with no math font installed, the root still spans and is as tall as its fraction, on screen and in print', async () => {
  const p = await openPage(without, 'about:blank', { origin: null });
  for (const f of ['DejaVu Math TeX Gyre', 'Latin Modern Math', 'STIX Two Math', 'Cambria Math']) assert.equal(await hasFont(p.page, f), false, `${f} is hidden`);
  assert.equal(await hasFont(p.page, 'DejaVu Sans'), true, 'the text font is there');
  await p.close();
  assert.ok(await check(without) >= 6);
});
