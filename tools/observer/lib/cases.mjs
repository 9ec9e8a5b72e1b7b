// What the observer synthesizes: every emotion at each strength, and the paper's five
// mixtures at (1, 1); plus a control (mien at all sliders 0, which must still look
// neutral) and the real photos as reference rows.
import fs from 'node:fs';
import path from 'node:path';

/** mien's six emotions in the paper's order (core/include/mien/types.h). */
export const EMOTIONS = ['happy', 'sad', 'angry', 'fear', 'surprised', 'disgusted'];
/** The labels every recogniser is mapped to. */
export const LABELS = ['neutral', ...EMOTIONS];
/** The paper's five mixtures (Figure 2), each at (1, 1). */
export const MIXTURES = [
  ['happy', 'sad'],
  ['sad', 'angry'],
  ['angry', 'fear'],
  ['fear', 'surprised'],
  ['happy', 'surprised'],
];

/**
 * The top of the slider range: kEmotionRange.max from emotion.h of the source tree
 * that built `mienBinary` (its build folder's CMakeCache.txt names it), else of the
 * tree this tool lives in.
 */
export function findTop(mienBinary, toolRepo) {
  const trees = [];
  const cache = path.join(path.dirname(path.resolve(mienBinary)), 'CMakeCache.txt');
  if (fs.existsSync(cache)) {
    const m = fs.readFileSync(cache, 'utf8').match(/^CMAKE_HOME_DIRECTORY:INTERNAL=(.*)$/m);
    if (m) trees.push(m[1].trim());
  }
  trees.push(toolRepo);
  for (const tree of trees) {
    const header = path.join(tree, 'core', 'include', 'mien', 'emotion.h');
    if (!fs.existsSync(header)) continue;
    const m = fs.readFileSync(header, 'utf8').match(/kEmotionRange\s*\{\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*\}/);
    if (!m) throw new Error(`${header}: cannot find kEmotionRange{min, max}; give the top as a number`);
    return { top: Number(m[2]), from: header };
  }
  throw new Error('cannot find core/include/mien/emotion.h; give the top of the range as a number');
}

/** "0.5,1,top" -> [0.5, 1, 2]. */
export function parseStrengths(text, top) {
  const values = text.split(',').map((s) => {
    const t = s.trim();
    if (t === 'top') return top;
    const v = Number(t);
    if (t === '' || !Number.isFinite(v)) throw new Error(`--strengths: '${t}' is not a number or 'top'`);
    return v;
  });
  return [...new Set(values)];
}

const fmt = (v) => String(+v.toFixed(4));

/**
 * The synthesized cases, each {key, label, emotion (mien's --emotion text), intended
 * (labels that count as recognised), group}.
 */
export function synthCases(strengths, { mixtures = true, control = true, emotions = EMOTIONS } = {}) {
  const cases = [];
  if (control) cases.push({ key: 'mien-neutral', label: 'mien, all sliders 0', emotion: '', intended: ['neutral'], group: 'control' });
  for (const e of emotions)
    for (const s of strengths)
      cases.push({ key: `${e}=${fmt(s)}`, label: `${e}=${fmt(s)}`, emotion: `${e}=${fmt(s)}`, intended: [e], group: 'emotion', emotionName: e, strength: s });
  if (mixtures)
    for (const [a, b] of MIXTURES)
      cases.push({ key: `${a}+${b}`, label: `${a}+${b} (1,1)`, emotion: `${a}=1,${b}=1`, intended: [a, b], group: 'mixture' });
  return cases;
}

/** "happy,fear" -> ['happy', 'fear'] (in mien's order); an unknown name throws. */
export function parseEmotions(text) {
  const names = text.split(',').map((s) => s.trim()).filter((s) => s !== '');
  for (const n of names) if (!EMOTIONS.includes(n)) throw new Error(`--emotions: unknown '${n}' (known: ${EMOTIONS.join(', ')})`);
  if (names.length === 0) throw new Error('--emotions: expected one or more emotion names');
  return EMOTIONS.filter((e) => names.includes(e));
}

/** The real photos, judged as they are. */
export const REFERENCE_CASES = [
  { key: 'photo-neutral', label: 'real neutral photo', intended: ['neutral'], group: 'reference', photo: 'neutral' },
  { key: 'photo-smile', label: 'real smile photo', intended: ['happy'], group: 'reference', photo: 'smile' },
];
