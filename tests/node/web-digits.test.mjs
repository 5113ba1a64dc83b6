// web/digits.mjs: the digit groups of the page's long numbers (ISO 80000-1, 7.3.1: groups of
// three from the decimal sign, a number of four digits left whole).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { digitGroups } from '../../web/digits.mjs';

test('five digits and more in groups of three, counted from the decimal sign', () => {
  assert.deepEqual(digitGroups('11163473'), ['11', '163', '473']);
  assert.deepEqual(digitGroups('-103917683'), ['-103', '917', '683']);
  assert.deepEqual(digitGroups('149597870.7'), ['149', '597', '870.7']);
  assert.deepEqual(digitGroups('12345'), ['12', '345']);
  assert.deepEqual(digitGroups('123456.000001'), ['123', '456.000001']);
});

test('four digits, decimals below 1, exponents and words stay as they are', () => {
  for (const t of ['6678.137', '9999', '0.0746232', '-7875', '1.2e15', '—', '', '12,345', '1234567e3'])
    assert.equal(digitGroups(t), null, t);
});

test('the groups put back together are the text', () => {
  for (let k = 0; k < 200; k++) {
    const t = (k % 2 ? '-' : '') + String(Math.floor(10 ** (4 + (k % 12)) * (1 + k / 7))) + (k % 3 ? `.${k}` : '');
    const g = digitGroups(t);
    assert.equal(g.join(''), t);
    assert.ok(g.slice(1).every((x, i) => /^\d{3}/.test(x) && (i < g.length - 2 ? x.length === 3 : true)), t);
  }
});
