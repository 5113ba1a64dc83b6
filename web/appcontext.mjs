// The context the drawings and tables were written against (orbitplot.mjs, table.mjs,
// planning.mjs …; web/app.mjs makes it): the calculator, the sites (the catalogue's and the
// reader's), the orbits drawn, the length and time units of a central body, an orbit solved under
// the page's preset, and a problem's orbit sent to the orbit drawing. Tested in Node
// (tests/node/web-appcontext.test.mjs).

/** calc, units: the page's (calc.units()); specs: problem id → spec; page: { preset() (the
 *  page's constants preset), changed() (the state changed), need(key) (a part built first),
 *  parts() (the instances built) }. */
export function createAppContext(calc, units, specs, page) {
  const catalogueSites = calc.sites();
  const bodies = new Map(calc.bodies().map((b) => [b.id, b]));
  const customSites = [];
  const lengths = units.length ?? [{ id: 'km', label: 'km', factor: 1 }];
  const times = units.time ?? [{ id: 's', label: 's', factor: 1 }];
  const pick = (list, re) => list.find((u) => re.test(u.id) || re.test(u.label)) ?? list.find((u) => u.factor === 1) ?? list[0];
  const app = {
    calc, units,
    preset: page.preset,
    sites: () => [...catalogueSites, ...customSites],
    body: (id) => bodies.get(id),
    customSites,
    orbits: [],
    lengthChoices: () => lengths,
    lengthUnit: (body) => pick(lengths, body === 'sun' ? /^au$/i : /^km$/i),
    timeUnit: (body) => pick(times, body === 'sun' ? /^(d|day|days)$/i : /^s$/i),
    outputDigits: (pid, key) => specs.get(pid)?.outputs.find((o) => o.key === key)?.digits,
    catalogueOrbits: (body) => calc.orbits().filter((o) => o.body === body).map((o) => ({ name: o.name, body: o.body, def: { a_km: o.a_km, e: o.e }, nu_deg: 0 })),
    solveOrbit(o, nu = o.nu_deg) {
      const inputs = { ...o.def, body: o.body, constants: page.preset() };
      if (Number.isFinite(nu)) inputs.nu_deg = nu;
      return calc.solve('orbit.shape', inputs);
    },
    changed: () => page.changed(),
    sitesChanged() {
      for (const inst of page.parts()) inst.update?.('sites');
      page.changed();
    },
    /** A panel's orbit (its result's p and e, around its body) drawn as "title" (numbered when
     *  taken), with the points the problem gives by true anomaly (orbit.two_points' ν₁ and ν₂). */
    async addOrbit(spec, result, inputs = {}) {
      await page.need('plot:orbit');
      const o = result.outputs;
      const body = result.constants?.body === 'sun' ? 'sun' : 'earth';
      const n = app.orbits.filter((x) => x.name.startsWith(spec.title)).length;
      const marks = ['nu1_deg', 'nu2_deg'].filter((k) => Number.isFinite(inputs[k])).map((k, i) => ({ name: `point ${i + 1}`, nu_deg: inputs[k] }));
      app.orbits.push({ name: n ? `${spec.title} ${n + 1}` : spec.title, body, def: { p_km: o.p_km, e: o.e }, nu_deg: Number.isFinite(o.nu_deg) ? o.nu_deg : 0, marks });
      app.orbitPlot?.setBody(body);
      app.orbitPlot?.el.scrollIntoView({ behavior: 'smooth', block: 'nearest' });
      page.changed();
    },
  };
  return app;
}
