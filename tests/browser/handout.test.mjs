// The printed page fits the paper, and "Print handout" prints what the reader picks. Chromium
// prints to PDF (page.pdf, as its print preview does) and poppler reads it back: pdftotext -bbox
// for where each word lies on the page, pdfinfo for the page count, pdftotext per page for how
// full each page is. Under print media at the paper's width, no text box is cut: nothing that
// clips its content is wider than its box, no text lies beyond the page, no menu's choice is
// wider than the menu.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { startBrowser, openPage, ready, sel } from './helpers.mjs';

// The paper, and its content box at the print stylesheet's 12 mm margins, in CSS px and pt.
const PAPER = { Letter: { w: 816, h: 1056 }, A4: { w: 793.7, h: 1122.5 } };
const MARGIN_PX = 12 / 25.4 * 96, MARGIN_PT = 12 / 25.4 * 72;
// The homework's six questions fit in this many Letter pages (11 when this test was written;
// every panel, the handout before, was 59).
const HANDOUT_PAGES = 12;
const QUESTION_KEYS = ['orbit.shape', 'orbit.two_points', 'orbit.kepler', 'earth.site_speed', 'launch.delta_v', 'launch.azimuth'];

const env = await startBrowser();
const dir = mkdtempSync(join(tmpdir(), 'apsis-handout-'));
const p = await openPage(env, env.url);
const { page } = p;
await ready(page);
// The print dialog is stubbed: page.pdf lays the page out for print (with beforeprint and
// afterprint around it) while the print view's marks are set.
await page.evaluate(() => { window.print = () => { window.__printCalls = (window.__printCalls ?? 0) + 1; }; });
test.after(async () => { await p.close(); await env.close(); rmSync(dir, { recursive: true, force: true }); });

const run = (cmd, args) => {
  const r = spawnSync(cmd, args, { encoding: 'utf8', maxBuffer: 64 << 20 });
  assert.equal(r.status, 0, `${cmd}: ${r.stderr}`);
  return r.stdout;
};

/** Prints to PDF on `format` paper: { pages: [text of each page], words: [{ page, x0, x1, text }], width }. */
async function printPdf(name, format) {
  const file = join(dir, `${name}-${format}.pdf`);
  await page.pdf({ path: file, format });
  const n = Number(run('pdfinfo', [file]).match(/^Pages:\s+(\d+)/m)[1]);
  const pages = [];
  for (let k = 1; k <= n; k++) pages.push(run('pdftotext', ['-enc', 'UTF-8', '-f', String(k), '-l', String(k), file, '-']));
  const html = run('pdftotext', ['-enc', 'UTF-8', '-bbox', file, '-']);
  const width = Number(html.match(/<page width="([\d.]+)"/)[1]);
  const words = [];
  html.split('<page ').slice(1).forEach((pg, k) => {
    for (const m of pg.matchAll(/<word xMin="([\d.-]+)" yMin="[\d.-]+" xMax="([\d.-]+)" yMax="[\d.-]+">([^<]*)<\/word>/g)) words.push({ page: k + 1, x0: Number(m[1]), x1: Number(m[2]), text: m[3] });
  });
  return { pages, words, width };
}

/** Every word of the PDF inside the page's content box (a point of slack). */
function assertOnPaper({ words, width }, what) {
  const off = words.filter((w) => w.x0 < MARGIN_PT - 1 || w.x1 > width - MARGIN_PT + 1).map((w) => `p${w.page} "${w.text}" ${w.x0.toFixed(0)}–${w.x1.toFixed(0)} pt`);
  assert.deepEqual(off.slice(0, 10), [], `${what}: words beyond the content box of a ${width.toFixed(0)} pt page`);
}

/** Under print media at the content width of `format` paper: the text boxes cut or off the page.
 *  It leaves the page in print media at that width (page.pdf lays out its own pages). */
async function clippedInPrint(format) {
  await page.emulateMedia({ media: 'print' });
  await page.setViewportSize({ width: Math.floor(PAPER[format].w - 2 * MARGIN_PX), height: Math.floor(PAPER[format].h - 2 * MARGIN_PX) });
  const bad = await page.evaluate(() => {
    const W = document.documentElement.clientWidth;
    const unseen = (e) => { for (let x = e; x; x = x.parentElement) if (getComputedStyle(x).clipPath !== 'none' || x.classList.contains('offscreen')) return true; return false; };
    const ctx = document.createElement('canvas').getContext('2d');
    const out = [];
    for (const e of document.body.querySelectorAll('*')) {
      if (!e.getClientRects().length) continue;
      const cs = getComputedStyle(e);
      const text = [...e.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
      const clips = cs.overflowX !== 'visible';
      if ((!text && !clips && e.tagName !== 'SELECT') || cs.visibility === 'hidden' || unseen(e)) continue;
      const r = e.getBoundingClientRect();
      const name = `${e.closest('[data-problem]')?.dataset.problem ?? ''} ${e.tagName.toLowerCase()}.${e.className} "${e.textContent.trim().slice(0, 40)}"`;
      if (clips && e.scrollWidth > e.clientWidth + 1) out.push(`${name}: ${e.scrollWidth} px of content in ${e.clientWidth}`);
      if (text && (r.left < -0.5 || r.right > W + 0.5)) out.push(`${name}: ${r.left.toFixed(0)}–${r.right.toFixed(0)} px on a ${W} px page`);
      if (e.tagName === 'SELECT') {
        ctx.font = `${cs.fontSize} ${cs.fontFamily}`;
        const need = ctx.measureText(e.selectedOptions[0]?.text ?? '').width + parseFloat(cs.paddingLeft) + parseFloat(cs.paddingRight);
        if (need > e.clientWidth + 1) out.push(`${name} menu: its choice is ${need.toFixed(0)} px in ${e.clientWidth}`);
      }
    }
    return out;
  });
  return bad;
}

const screenAgain = async () => { await page.emulateMedia({ media: null }); await page.setViewportSize({ width: 1280, height: 900 }); };

test('"Print this question" for Question 6 keeps every character on Letter and A4 paper', async () => {
  await page.locator('#toc-list a[data-go="launch.azimuth"]').click();
  await page.locator(sel('launch.azimuth', 'button.print-one')).click();
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  // A4 is the narrower paper (703 px inside its margins, Letter 725 px); the PDF is on Letter.
  assert.deepEqual((await clippedInPrint('A4')).slice(0, 12), [], 'A4: text cut on paper');
  const pdf = await printPdf('question6', 'Letter');
  await screenAgain();
  assertOnPaper(pdf, 'Question 6');
  const text = pdf.pages.join('\f').replace(/\s+/g, ' ');
  // The last step's answer with its unit, whole (it printed "… over the ground = 137.28").
  assert.match(text, /Southbound azimuth flown over the ground = 137\.285 °/);
  assert.match(text, /Ground azimuth, southbound 137\.285 deg/);
  assert.ok(pdf.pages.length <= 2, `${pdf.pages.length} pages for one question`);
  assert.ok(!/Question 5/.test(text), 'the other questions are not printed');
});

test('"Print handout" prints the questions picked, Questions 1–6 by default, in a few full pages', async () => {
  await page.getByRole('button', { name: 'Print handout' }).click();
  const dialog = page.getByRole('dialog', { name: 'Print a handout' });
  assert.ok(await dialog.isVisible());
  // The homework's questions are picked, no chapter; each box has its label.
  const picked = await dialog.locator('input[type=checkbox]:checked').evaluateAll((bs) => bs.map((b) => b.value));
  assert.deepEqual(picked, QUESTION_KEYS);
  assert.equal(await dialog.getByRole('checkbox', { name: 'Question 6 · Launch azimuths for an inclination' }).count(), 1);
  assert.ok(await dialog.getByRole('group', { name: 'Chapters' }).getByRole('checkbox').count() >= 5);
  // axe-core (WCAG 2.0–2.2 A/AA) on the dialog: no serious or critical violation. Its source is
  // evaluated through CDP, which the page's CSP does not govern (tests/browser/a11y.test.mjs).
  await page.evaluate(await readFile(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8'));
  const axe = await page.evaluate(async () => (await window.axe.run(document.querySelector('dialog.print-pick'), { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21aa', 'wcag22aa'] }, resultTypes: ['violations'] }))
    .violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`));
  assert.deepEqual(axe, []);
  // The focus starts in it, on the first question.
  assert.equal(await page.evaluate(() => document.activeElement?.value), 'orbit.shape');
  // Escape closes it without printing; nothing picked asks for a pick.
  await page.keyboard.press('Escape');
  assert.ok(!(await dialog.isVisible()));
  await page.getByRole('button', { name: 'Print handout' }).click();
  for (const k of QUESTION_KEYS) await dialog.locator(`input[value="${k}"]`).uncheck();
  const calls = await page.evaluate(() => window.__printCalls ?? 0);
  await dialog.getByRole('button', { name: 'Print', exact: true }).click();
  assert.match(await dialog.getByRole('alert').textContent(), /at least one/);
  assert.equal(await page.evaluate(() => window.__printCalls ?? 0), calls);
  for (const k of QUESTION_KEYS) await dialog.locator(`input[value="${k}"]`).check();
  // From the keyboard: the Print button.
  await dialog.getByRole('button', { name: 'Print', exact: true }).focus();
  await page.keyboard.press('Enter');
  await page.waitForFunction((n) => window.__printCalls > n, calls);
  assert.ok(!(await dialog.isVisible()));

  // On paper: those six panels alone, the header with the first of them on page 1.
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await page.emulateMedia({ media: 'print' });
  const shown = await page.evaluate(() => [...document.querySelectorAll('[data-problem], .block')].filter((e) => e.getClientRects().length).map((e) => e.dataset.problem ?? e.dataset.part));
  assert.deepEqual([...shown].sort(), [...QUESTION_KEYS].sort());
  assert.deepEqual((await clippedInPrint('A4')).slice(0, 12), [], 'A4: text cut on paper');
  const pdf = await printPdf('handout', 'Letter');
  await screenAgain();
  assertOnPaper(pdf, 'the handout');
  const lines = pdf.pages.map((t) => t.split('\n').filter((l) => l.trim()).length);
  assert.ok(pdf.pages.length <= HANDOUT_PAGES, `${pdf.pages.length} Letter pages (lines a page: ${lines})`);
  assert.match(pdf.pages[0].replace(/\s+/g, ' '), /Apsis.*Questions 1–2 · Conic from two shape values/);
  // No near-empty page: each but the last holds at least a quarter of the median page's lines.
  const median = [...lines].sort((a, b) => a - b)[Math.floor(lines.length / 2)];
  const thin = lines.slice(0, -1).map((n, k) => [k + 1, n]).filter(([, n]) => n < median / 4);
  assert.deepEqual(thin, [], `near-empty pages [page, lines] of a median ${median}: ${lines}`);
  // Each question once, with its last step's answer.
  const all = pdf.pages.join('\f').replace(/\s+/g, ' ');
  for (const q of ['Questions 1–2 ·', 'Question 3 ·', 'Question 4 ·', 'Question 5a/b ·', 'Question 5c ·', 'Question 6 ·']) {
    assert.ok(all.includes(q) && all.indexOf(q) === all.lastIndexOf(q), `${q} printed once`);
  }
  assert.match(all, /Southbound azimuth flown over the ground = 137\.285 °/);
  // After printing the page is whole again.
  assert.ok(await page.evaluate(() => document.body.dataset.printPick === undefined && !document.querySelector('[data-print-pick]')));
  assert.deepEqual(p.problems, []);
});
