// Checks one observer run (its --json and its printed table) and a rerun that must
// have come from the cache with the same answers.
import fs from 'node:fs';
import assert from 'node:assert/strict';

const [firstJson, firstTxt, secondJson, secondTxt] = process.argv.slice(2);
const first = JSON.parse(fs.readFileSync(firstJson, 'utf8'));
const text = fs.readFileSync(firstTxt, 'utf8');
const LABELS = ['neutral', 'happy', 'sad', 'angry', 'fear', 'surprised', 'disgusted'];
const EMOTIONS = LABELS.slice(1);
const expectedCases = ['photo-neutral', 'photo-smile', 'mien-neutral', ...EMOTIONS.map((e) => `${e}=1`)];

assert.deepEqual(first.subjects, ['001', '002']);
assert.deepEqual(first.strengths, [1]);
assert.deepEqual(first.recognisers.map((r) => r.name), ['face-api', 'human']);
for (const rec of first.recognisers) {
  assert.deepEqual(rec.summary.map((r) => r.key), expectedCases, `${rec.name}: the cases, in order`);
  for (const row of rec.summary) {
    const where = `${rec.name} ${row.key}`;
    assert.equal(row.n, 2, `${where}: one answer per subject`);
    assert.equal(row.failed, 0, `${where}: mien synth failed`);
    assert.ok(row.recognised >= 0 && row.recognised <= 1, `${where}: rate in [0, 1]`);
    assert.ok(row.meanP >= 0 && row.meanP <= 1 + 1e-6, `${where}: mean p in [0, 1]`);
    const shares = LABELS.reduce((s, l) => s + row.confusion[l], 0) + row.noface / row.n;
    assert.ok(Math.abs(shares - 1) < 1e-9, `${where}: confusion row sums to 1 (${shares})`);
    // The rate is the confusion matrix's intended columns: one number, two ways.
    assert.ok(Math.abs(row.intended.reduce((s, l) => s + row.confusion[l], 0) - row.recognised) < 1e-9, `${where}: rate = intended columns`);
    for (const [id, a] of Object.entries(rec.answers[row.key])) {
      assert.ok(!a.noface, `${where} ${id}: a face was found`);
      const sum = LABELS.reduce((s, l) => s + a.probs[l], 0);
      assert.ok(Math.abs(sum - 1) < 0.01, `${where} ${id}: probabilities sum to 1 (${sum})`);
    }
  }
  // The fair-observer check: the real neutral photos, and mien's own output at all
  // sliders 0 (the photo warped by an identity mesh), look neutral.
  const row = (k) => rec.summary.find((r) => r.key === k);
  assert.equal(row('photo-neutral').recognised, 1, `${rec.name}: real neutral photos are recognised as neutral`);
  assert.equal(row('mien-neutral').recognised, 1, `${rec.name}: mien at all sliders 0 is recognised as neutral`);
}

// The printed table: a header and one row per case for each recogniser, then the timing line.
for (const name of ['face-api', 'human']) assert.match(text, new RegExp(`^== ${name} \\(.*\\), 2 subjects ==$`, 'm'));
assert.equal((text.match(/^case\s+n\s+as intended\s+mean p\s+neu\s+hap\s+sad\s+ang\s+fea\s+sur\s+dis\s+no face\s+failed\s+folded$/gm) ?? []).length, 2);
for (const label of ['real neutral photo', 'real smile photo', 'mien, all sliders 0', ...EMOTIONS.map((e) => `${e}=1`)])
  assert.equal((text.match(new RegExp(`^${label.replace(/[+()]/g, '\\$&')}\\s+2\\s+\\d+%\\s+\\d\\.\\d\\d(\\s+\\d+%){7}\\s+\\d+\\s+\\d+\\s+\\d+$`, 'gm')) ?? []).length, 2, `row '${label}' twice`);
assert.match(text, /^observe: 2 subjects, 14 syntheses \(0 failed\), \d+ s; face-api 0 cached \/ 18 judged, human 0 cached \/ 18 judged$/m);

// The rerun judged nothing afresh and gave the same answers.
const second = JSON.parse(fs.readFileSync(secondJson, 'utf8'));
assert.match(fs.readFileSync(secondTxt, 'utf8'), /face-api 18 cached \/ 0 judged, human 18 cached \/ 0 judged$/m);
assert.deepEqual(second.recognisers.map((r) => r.answers), first.recognisers.map((r) => r.answers), 'the cache gives the same answers');
console.log('observer: table well formed, real neutral photos and mien at 0 recognised as neutral by both, rerun from the cache');
