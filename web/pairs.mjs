// Two catalogue keys for one quantity in two units (orbit.moid's a1_au and a1_km, orbit.ephemeris's
// a_au and a_km: a group of two with the same label) read as one field on the page: the key whose
// dimension has a unit menu (length) is shown, and its menu holds the other key's unit (AU). The
// other key stays in the contract (the CLI, permalinks and assignments written with it): the page
// routes its values into the shown field, in that unit (web/form.mjs aliasField).

/** The schema's groups of exactly two inputs (not 'common'), as [input, input]: two ways of
 *  giving one value (r1_km|alt1_km, a1_au|a1_km). web/panelinputs.mjs pairs them too. */
export function inputPairsOf(spec) {
  const groups = new Map();
  for (const i of spec.inputs ?? []) if (i.group && i.group !== 'common') groups.set(i.group, [...(groups.get(i.group) ?? []), i]);
  return [...groups.values()].filter((g) => g.length === 2);
}

/** Map hiddenKey → { into: shownKey, unit: the menu's unit id for the hidden key's unit }. */
export function mergedPairs(spec, units) {
  const out = new Map();
  for (const pair of inputPairsOf(spec)) {
    if (pair[0].label !== pair[1].label || pair.some((i) => i.kind !== 'number')) continue;
    for (const [shown, hidden] of [pair, [...pair].reverse()]) {
      const menu = units?.[shown.dimension];
      const unit = Array.isArray(menu) && menu.length > 1 && !(units[hidden.dimension]?.length > 1)
        ? menu.find((c) => c.id.toLowerCase() === String(hidden.unit).toLowerCase()) : null;
      if (unit) { out.set(hidden.key, { into: shown.key, unit: unit.id }); break; }
    }
  }
  return out;
}
