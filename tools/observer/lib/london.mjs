// A London-layout set: fcp30.csv (subject,expression,source,x0,y0,...,x29,y29) and
// images/NNN_neutral.jpg, images/NNN_smile.jpg. The observer uses the dlib rows of the
// neutral photos (what `mien detect` gives a user), never the human ones.
import fs from 'node:fs';
import path from 'node:path';

export const FCP_COUNT = 30;

/** The subjects of `dir` that have a neutral dlib row and both photos, in csv order. */
export function readLondonSet(dir) {
  const csvPath = path.join(dir, 'fcp30.csv');
  if (!fs.existsSync(csvPath)) throw new Error(`${csvPath}: no such file (expected a London-layout set)`);
  const lines = fs.readFileSync(csvPath, 'utf8').split(/\r?\n/).filter((l) => l.trim() !== '');
  const header = lines[0].split(',');
  const col = (name) => {
    const i = header.indexOf(name);
    if (i < 0) throw new Error(`${csvPath}: header has no column '${name}'`);
    return i;
  };
  const [cSubject, cExpression, cSource, cX0] = [col('subject'), col('expression'), col('source'), col('x0')];
  const subjects = [];
  for (let n = 1; n < lines.length; ++n) {
    const f = lines[n].split(',');
    if (f[cExpression] !== 'neutral' || f[cSource] !== 'dlib') continue;
    const id = f[cSubject];
    const points = [];
    for (let i = 0; i < FCP_COUNT; ++i) {
      const x = Number(f[cX0 + 2 * i]);
      const y = Number(f[cX0 + 2 * i + 1]);
      if (!Number.isFinite(x) || !Number.isFinite(y))
        throw new Error(`${csvPath}:${n + 1}: subject ${id}: point ${i} is not a number`);
      points.push([x, y]);
    }
    const neutral = path.join(dir, 'images', `${id}_neutral.jpg`);
    const smile = path.join(dir, 'images', `${id}_smile.jpg`);
    if (!fs.existsSync(neutral)) throw new Error(`${neutral}: missing (subject ${id} has a neutral dlib row)`);
    subjects.push({ id, points, neutral, smile: fs.existsSync(smile) ? smile : null });
  }
  if (subjects.length === 0) throw new Error(`${csvPath}: no neutral dlib rows`);
  return subjects;
}

/** Writes the points as mien's own annotation (.json, pixel corners at integers like the csv). */
export function writeAnnotation(file, points, image) {
  const doc = { format: 'mien-annotation', version: 1, schema: 'fcp30', image, points };
  fs.writeFileSync(file, JSON.stringify(doc) + '\n');
}
