#!/usr/bin/env node
// The automated observer: synthesizes every emotion with `mien synth` on the neutral
// photos of a London-layout set and lets independent facial-expression recognisers
// say what they see. Prints per-emotion recognition rates and confusion matrices, with
// the real neutral and smile photos as reference rows. See README.md beside this file.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

import { ResultCache, sha256 } from './lib/cache.mjs';
import { EMOTIONS, REFERENCE_CASES, findTop, parseEmotions, parseStrengths, synthCases } from './lib/cases.mjs';
import { decodeImage } from './lib/images.mjs';
import { readLondonSet, writeAnnotation } from './lib/london.mjs';
import { RECOGNISERS, initTf, loadRecognisers, modulesInstalled, toTensor } from './lib/recognisers.mjs';
import { goalTable, markdownTables, meanAtStrength, summarize, textTable, topLabel } from './lib/report.mjs';
import { MAX_JOBS, pool, runSynth } from './lib/synth.mjs';

const toolDir = path.dirname(fileURLToPath(import.meta.url));
const repoDir = path.resolve(toolDir, '..', '..');

const USAGE = `usage: node tools/observer/observe.mjs [options]

  --mien PATH          the mien executable (default: build/mien of this checkout)
  --data DIR           a London-layout set (default: data/london of this checkout)
  --strengths LIST     slider values per emotion, numbers or 'top' (default: 0.5,1,top)
  --top N              the top of the slider range (default: kEmotionRange.max of emotion.h)
  --subjects LIST|N    subject ids (001,002) or the first N subjects (default: all)
  --model FILE         passed to mien synth --model
  --warp MODE          passed to mien synth --warp (triangles|smooth, once mien has it)
  --no-mixtures        skip the paper's five mixtures at (1, 1)
  --emotions LIST      only these emotions (e.g. happy,fear; default: all six), for
                       quick loops while tuning one of them
  --recognisers LIST   face-api,human (default: both)
  --detect each|neutral  face-api: detect the face on every image (default), or reuse
                       the box found on the subject's real neutral photo (faster)
  --backend wasm|cpu   TensorFlow.js backend (default: wasm)
  --jobs N             mien synth processes at once, 1 or 2 (default: 2)
  --cache DIR          recogniser results by image hash (default: tools/observer/.cache)
  --no-cache           judge every image afresh and store nothing
  --keep DIR           keep the synthesized PNGs (and points) in DIR
  --json FILE          write every answer and the summary as JSON
  --markdown           also print the tables as Markdown (for docs/evaluation.md)
  --quiet              no progress on stderr
  -h, --help           this text

Exit codes: 0 done, 1 bad input (missing files, mien failed on every case),
2 bad usage, 3 the observer's node_modules are not installed (npm ci --prefix tools/observer).`;

class UsageError extends Error {}

function parseOptions(argv) {
  let parsed;
  try {
    parsed = parseArgs({
      args: argv,
      options: {
        mien: { type: 'string', default: path.join(repoDir, 'build', 'mien') },
        data: { type: 'string', default: path.join(repoDir, 'data', 'london') },
        strengths: { type: 'string', default: '0.5,1,top' },
        top: { type: 'string' },
        subjects: { type: 'string' },
        model: { type: 'string' },
        warp: { type: 'string' },
        'no-mixtures': { type: 'boolean', default: false },
        emotions: { type: 'string' },
        recognisers: { type: 'string', default: RECOGNISERS.join(',') },
        detect: { type: 'string', default: 'each' },
        backend: { type: 'string', default: 'wasm' },
        jobs: { type: 'string', default: String(MAX_JOBS) },
        cache: { type: 'string', default: path.join(toolDir, '.cache') },
        'no-cache': { type: 'boolean', default: false },
        keep: { type: 'string' },
        json: { type: 'string' },
        markdown: { type: 'boolean', default: false },
        quiet: { type: 'boolean', default: false },
        help: { type: 'boolean', short: 'h', default: false },
      },
      allowPositionals: false,
    }).values;
  } catch (e) {
    throw new UsageError(e.message);
  }
  const o = parsed;
  const jobs = Number(o.jobs);
  if (!Number.isInteger(jobs) || jobs < 1 || jobs > MAX_JOBS) throw new UsageError(`--jobs: expected 1..${MAX_JOBS}, got '${o.jobs}'`);
  o.jobs = jobs;
  if (!['each', 'neutral'].includes(o.detect)) throw new UsageError(`--detect: expected 'each' or 'neutral', got '${o.detect}'`);
  if (!['wasm', 'cpu'].includes(o.backend)) throw new UsageError(`--backend: expected 'wasm' or 'cpu', got '${o.backend}'`);
  o.recognisers = o.recognisers.split(',').map((s) => s.trim());
  for (const r of o.recognisers) if (!RECOGNISERS.includes(r)) throw new UsageError(`--recognisers: unknown '${r}' (known: ${RECOGNISERS.join(', ')})`);
  if (o.top !== undefined && !Number.isFinite(Number(o.top))) throw new UsageError(`--top: '${o.top}' is not a number`);
  return o;
}

function pickSubjects(all, spec) {
  if (spec === undefined) return all;
  if (/^\d+$/.test(spec) && !all.some((s) => s.id === spec)) return all.slice(0, Number(spec));
  const ids = spec.split(',').map((s) => s.trim());
  return ids.map((id) => {
    const s = all.find((x) => x.id === id);
    if (!s) throw new UsageError(`--subjects: no subject '${id}' in the set`);
    return s;
  });
}

/** Serializes recognition: one image through the networks at a time. */
function serial() {
  let tail = Promise.resolve();
  return (fn) => {
    const run = tail.then(fn);
    tail = run.catch(() => {});
    return run;
  };
}

async function main(argv) {
  const o = parseOptions(argv);
  if (o.help) {
    console.log(USAGE);
    return 0;
  }
  if (!modulesInstalled()) {
    console.error(`observe: the recognisers are not installed: run  npm ci --prefix ${path.relative(process.cwd(), toolDir) || '.'}`);
    return 3;
  }
  if (!fs.existsSync(o.mien)) throw new Error(`${o.mien}: no such file (build the mien target, or give --mien)`);
  if (o.model && !fs.existsSync(o.model)) throw new Error(`${o.model}: no such file (--model)`);
  const { top, from } = o.top !== undefined ? { top: Number(o.top), from: '--top' } : findTop(o.mien, repoDir);
  let strengths;
  let emotions = EMOTIONS;
  try {
    strengths = parseStrengths(o.strengths, top);
    if (o.emotions !== undefined) emotions = parseEmotions(o.emotions);
  } catch (e) {
    throw new UsageError(e.message);
  }
  const subjects = pickSubjects(readLondonSet(o.data), o.subjects);
  const cases = synthCases(strengths, { mixtures: !o['no-mixtures'], emotions });
  const allCases = [...REFERENCE_CASES, ...cases];
  const log = o.quiet ? () => {} : (...a) => console.error(...a);
  const t0 = Date.now();

  const backend = await initTf(o.backend);
  const recognisers = await loadRecognisers(o.recognisers, backend);
  const caches = Object.fromEntries(
    recognisers.map((r) => [r.name, new ResultCache(o['no-cache'] ? null : o.cache, `${r.id}-${backend}${r.name === 'face-api' ? `-detect-${o.detect}` : ''}`)]),
  );
  log(`observe: ${subjects.length} subjects x ${cases.length} synthesized cases + ${REFERENCE_CASES.length} photos; strengths ${strengths.join(', ')} (top ${top} from ${from}); recognisers ${recognisers.map((r) => r.id).join(', ')} on ${backend}`);

  const answers = Object.fromEntries(recognisers.map((r) => [r.name, {}]));
  const failed = {};
  const folded = {};
  const largestMove = {};
  const neutralBox = {}; // face-api's box on each real neutral photo (for --detect neutral)
  const recognise = serial();
  let judged = 0;

  const record = (recName, caseKey, id, answer) => {
    (answers[recName][caseKey] ??= {})[id] = answer.noface ? { noface: true } : { ...answer, top: topLabel(answer.probs) };
  };

  /** Every recogniser's answer on one image (from the cache when its bytes were seen). */
  const judgeImage = (buffer, name, caseKey, id, { isNeutralPhoto = false } = {}) =>
    recognise(async () => {
      const hash = sha256(buffer);
      let tensor = null;
      try {
        for (const r of recognisers) {
          const useBox = r.name === 'face-api' && o.detect === 'neutral' && !isNeutralPhoto && caseKey !== 'photo-smile' ? neutralBox[id] : null;
          const key = useBox ? sha256(hash + JSON.stringify(useBox)) : hash;
          let answer = caches[r.name].get(key);
          if (answer === undefined) {
            tensor ??= toTensor(decodeImage(buffer, name));
            answer = await r.judge(tensor, useBox);
            caches[r.name].set(key, answer);
          }
          if (r.name === 'face-api' && isNeutralPhoto && !answer.noface) neutralBox[id] = answer.box;
          record(r.name, caseKey, id, answer);
        }
      } finally {
        tensor?.dispose();
      }
      if (++judged % 50 === 0) log(`observe: ${judged} images judged, ${((Date.now() - t0) / 1000).toFixed(0)} s`);
    });

  // The reference rows first: the real photos, as they are (and face-api's box on each
  // neutral photo, which --detect neutral reuses).
  for (const s of subjects) {
    await judgeImage(fs.readFileSync(s.neutral), s.neutral, 'photo-neutral', s.id, { isNeutralPhoto: true });
    if (s.smile) await judgeImage(fs.readFileSync(s.smile), s.smile, 'photo-smile', s.id);
  }

  const work = o.keep ? path.resolve(o.keep) : fs.mkdtempSync(path.join(os.tmpdir(), 'mien-observer-'));
  fs.mkdirSync(work, { recursive: true });
  const jobs = [];
  for (const s of subjects) {
    const fcp = path.join(work, `${s.id}_neutral.json`);
    writeAnnotation(fcp, s.points, path.resolve(s.neutral));
    cases.forEach((c, i) => jobs.push({ s, c, fcp, output: path.join(work, `${s.id}_${String(i).padStart(2, '0')}_${c.key.replace(/[^A-Za-z0-9.=+-]/g, '_')}.png`) }));
  }
  // Ctrl-C (or SIGTERM) once: no new synthesis starts, and the report covers the
  // subjects whose every case was judged. Twice: stop at once.
  let stopping = false;
  const stop = (signal) => {
    if (stopping) process.exit(130);
    stopping = true;
    console.error(`observe: ${signal}: finishing the syntheses in flight, then reporting on the complete subjects (again to quit)`);
  };
  process.on('SIGINT', () => stop('SIGINT'));
  process.on('SIGTERM', () => stop('SIGTERM'));
  let failures = 0;
  let ran = 0;
  const firstErrors = [];
  await pool(
    jobs,
    o.jobs,
    (j) => runSynth(o.mien, { face: j.s.neutral, fcp: j.fcp, emotion: j.c.emotion, output: j.output, model: o.model, warp: o.warp }),
    async (j, result) => {
      ran++;
      if (!result.ok) {
        failures++;
        failed[j.c.key] = (failed[j.c.key] ?? 0) + 1;
        if (firstErrors.length < 3) firstErrors.push(`mien ${result.args.join(' ')}: exit ${result.code}: ${result.stderr.trim().split('\n').pop()}`);
        return;
      }
      const folds = result.stderr.match(/(\d+) triangle\(s\) fold over/);
      if (folds) folded[j.c.key] = (folded[j.c.key] ?? 0) + 1;
      const move = result.stdout?.match(/largest FCP move ([0-9.]+) px/);
      if (move) (largestMove[j.c.key] ??= {})[j.s.id] = Number(move[1]);
      const buffer = fs.readFileSync(j.output);
      await judgeImage(buffer, j.output, j.c.key, j.s.id);
      if (!o.keep) fs.rmSync(j.output);
    },
    () => stopping,
  );
  if (!o.keep) fs.rmSync(work, { recursive: true, force: true });
  for (const e of firstErrors) console.error(`observe: ${e}`);
  if (failures === ran && ran > 0) throw new Error(`mien synth failed on every case (${failures})`);

  let reported = subjects;
  if (stopping) {
    const done = (id) => cases.every((c) => (failed[c.key] ?? 0) > 0 || recognisers.every((r) => answers[r.name][c.key]?.[id]));
    reported = subjects.filter((s) => done(s.id));
    const keep = new Set(reported.map((s) => s.id));
    for (const r of recognisers) for (const rows of Object.values(answers[r.name])) for (const id of Object.keys(rows)) if (!keep.has(id)) delete rows[id];
    console.log(`observe: stopped early: the tables cover the ${reported.length} of ${subjects.length} subjects whose every case was judged\n`);
  }
  const seconds = (Date.now() - t0) / 1000;
  const named = recognisers.map((r) => ({ name: r.name, id: r.id, summary: summarize(allCases, answers[r.name], { failed, folded }) }));
  const strengthLine = (summary) =>
    strengths.map((s) => `${s}: ${Math.round((meanAtStrength(summary.slice(REFERENCE_CASES.length), cases, s) ?? 0) * 100)}%`).join(', ');
  for (const { name, id, summary } of named) {
    console.log(textTable(`== ${name} (${id}), ${reported.length} subjects ==`, summary));
    console.log(`mean over the emotions, as intended, by strength: ${strengthLine(summary)}\n`);
  }
  console.log(goalTable(named, allCases, strengths, emotions) + '\n');
  if (o.markdown) console.log(goalTable(named, allCases, strengths, emotions, { markdown: true }) + '\n' + markdownTables(named, allCases));
  const cacheNote = recognisers.map((r) => `${r.name} ${caches[r.name].hits} cached / ${caches[r.name].misses} judged`).join(', ');
  console.log(`observe: ${reported.length} subjects, ${ran} syntheses (${failures} failed), ${seconds.toFixed(0)} s; ${cacheNote}`);

  if (o.json) {
    const doc = {
      tool: 'mien observer',
      mien: path.resolve(o.mien),
      model: o.model ?? null,
      warp: o.warp ?? null,
      data: path.resolve(o.data),
      strengths,
      top,
      backend,
      detect: o.detect,
      subjects: reported.map((s) => s.id),
      stoppedEarly: stopping,
      seconds,
      recognisers: named.map(({ name, id, summary }) => ({ name, id, summary, answers: answers[name] })),
      largestMovePx: largestMove,
    };
    fs.writeFileSync(o.json, JSON.stringify(doc, null, 1) + '\n');
  }
  return failures ? 1 : 0;
}

main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (e) => {
    console.error(`observe: ${e.message}`);
    if (e instanceof UsageError) console.error(USAGE);
    process.exit(e instanceof UsageError ? 2 : 1);
  },
);
