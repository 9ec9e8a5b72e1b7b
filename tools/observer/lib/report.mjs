// Recognition rates and confusion matrices from the observers' answers.
import { LABELS } from './cases.mjs';

/** The label with the highest probability. */
export function topLabel(probs) {
  let best = null;
  for (const l of LABELS) if (best === null || probs[l] > probs[best]) best = l;
  return best;
}

/**
 * One row per case: n (faces the case was made for), recognised (top label is an
 * intended one), meanP (mean probability of the intended labels, summed for a
 * mixture; 0 when no face was found), confusion (share of each top label), noface,
 * failed (mien synth failed), folded (mien warned of folded triangles).
 */
export function summarize(cases, answers, extras = {}) {
  return cases.map((c) => {
    const rows = answers[c.key] ?? {};
    const ids = Object.keys(rows);
    const counts = Object.fromEntries(LABELS.map((l) => [l, 0]));
    let recognised = 0;
    let sumP = 0;
    let noface = 0;
    for (const id of ids) {
      const a = rows[id];
      if (a.noface) {
        noface++;
        continue;
      }
      const top = topLabel(a.probs);
      counts[top]++;
      if (c.intended.includes(top)) recognised++;
      sumP += c.intended.reduce((s, l) => s + a.probs[l], 0);
    }
    const n = ids.length;
    const share = (k) => (n ? k / n : 0);
    return {
      key: c.key,
      label: c.label,
      group: c.group,
      intended: c.intended,
      n,
      recognised: share(recognised),
      meanP: share(sumP),
      confusion: Object.fromEntries(LABELS.map((l) => [l, share(counts[l])])),
      noface,
      failed: extras.failed?.[c.key] ?? 0,
      folded: extras.folded?.[c.key] ?? 0,
    };
  });
}

/** Mean of `recognised` over the six emotions at one strength (the goal figure). */
export function meanAtStrength(summary, cases, strength) {
  const rows = summary.filter((r, i) => cases[i].group === 'emotion' && Math.abs(cases[i].strength - strength) < 1e-9);
  if (!rows.length) return null;
  return rows.reduce((s, r) => s + r.recognised, 0) / rows.length;
}

const pct = (v) => `${Math.round(v * 100)}%`;
const abbrev = { neutral: 'neu', happy: 'hap', sad: 'sad', angry: 'ang', fear: 'fea', surprised: 'sur', disgusted: 'dis' };

function pad(rows) {
  const widths = rows[0].map((_, i) => Math.max(...rows.map((r) => String(r[i]).length)));
  return rows.map((r) => r.map((v, i) => (i === 0 ? String(v).padEnd(widths[i]) : String(v).padStart(widths[i]))).join('  ')).join('\n');
}

/** A plain-text table for one recogniser: rates, mean p and the confusion matrix. */
export function textTable(title, summary) {
  const header = ['case', 'n', 'as intended', 'mean p', ...LABELS.map((l) => abbrev[l]), 'no face', 'failed', 'folded'];
  const rows = summary.map((r) => [r.label, r.n, pct(r.recognised), r.meanP.toFixed(2), ...LABELS.map((l) => pct(r.confusion[l])), r.noface, r.failed, r.folded]);
  return `${title}\n${pad([header, ...rows])}`;
}

/** Markdown: the recognisers side by side (as intended, mean p), then each confusion matrix. */
export function markdownTables(named, cases) {
  const [first] = named;
  let out = '| case | n |' + named.map(({ name }) => ` ${name}: as intended | ${name}: mean p |`).join('') + ' folded |\n';
  out += '|---|---|' + named.map(() => '---|---|').join('') + '---|\n';
  first.summary.forEach((r, i) => {
    out += `| ${r.label} | ${r.n} |` + named.map(({ summary }) => ` ${pct(summary[i].recognised)} | ${summary[i].meanP.toFixed(2)} |`).join('') + ` ${r.folded} |\n`;
  });
  for (const { name, summary } of named) {
    out += `\nConfusion, ${name} (share of faces by top label):\n\n`;
    out += '| case |' + LABELS.map((l) => ` ${l} |`).join('') + ' no face |\n';
    out += '|---|' + LABELS.map(() => '---|').join('') + '---|\n';
    for (const r of summary) out += `| ${r.label} |` + LABELS.map((l) => ` ${pct(r.confusion[l])} |`).join('') + ` ${r.noface} |\n`;
  }
  return out;
}

/**
 * The figure at a glance: for each recogniser and strength, the share of faces
 * recognised as intended per emotion and its mean over the six. `markdown` picks the form.
 */
export function goalTable(named, cases, strengths, emotions, { markdown = false } = {}) {
  const header = ['recognised as intended', ...emotions, 'mean'];
  const rows = [];
  for (const s of strengths)
    for (const { name, summary } of named) {
      const byEmotion = emotions.map((e) => {
        const i = cases.findIndex((c) => c.group === 'emotion' && c.emotionName === e && Math.abs(c.strength - s) < 1e-9);
        return i < 0 ? null : summary[i].recognised;
      });
      const known = byEmotion.filter((v) => v !== null);
      const mean = known.length ? known.reduce((a, b) => a + b, 0) / known.length : null;
      rows.push([`${name} at ${s}`, ...byEmotion.map((v) => (v === null ? '-' : pct(v))), mean === null ? '-' : pct(mean)]);
    }
  if (!markdown) return pad([header, ...rows]);
  return [`| ${header.join(' | ')} |`, `|${header.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n') + '\n';
}
