// The labs: opened and closed through the JS API and the URL fragment, a screenshot of each.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open, closeAll, settle, screenshot, distinctColours } from './harness.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeAll);
after(async () => { await browser?.close(); });

test('rotlab.set("lab=…") opens a lab, lab=none closes it, an unknown lab is an error', async () => {
  const { page, errors } = await open(browser);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, null);
  assert.equal(await page.evaluate(() => window.rotlab.set('lab=interp')), null);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, 'interp');
  assert.equal(await page.evaluate(() => window.rotlab.set('lab=none')), null);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, null);
  const err = await page.evaluate(() => window.rotlab.set('lab=nope'));
  assert.equal(typeof err, 'string');
  assert.match(err, /unknown lab/);
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, null);
  assert.deepEqual(errors, []);
});

test('#lab=compose in the URL opens the lab on load', async () => {
  const { page, errors } = await open(browser, { fragment: 'lab=compose' });
  assert.equal((await page.evaluate(() => window.rotlab.state())).lab, 'compose');
  assert.deepEqual(errors, []);
});

for (const lab of ['interp', 'compose', 'apply', 'infer', 'euler', '2d', 'spline', 'tour']) {
  test(`screenshot of lab=${lab}`, async () => {
    const { page, errors } = await open(browser, { fragment: `axis=1,-2,0.5&angle=60&lab=${lab}` });
    assert.equal((await page.evaluate(() => window.rotlab.state())).lab, lab);
    await settle(page);
    const png = await screenshot(page, `labs-${lab}`);
    // The central area (between the two panels) is drawn, not blank.
    assert.ok(distinctColours(png, [400, 40, 900, 680]) > 20, `lab ${lab} looks blank`);
    assert.deepEqual(errors, []);
  });
}
