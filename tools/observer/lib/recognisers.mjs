// The two independent observers, both run by TensorFlow.js on the wasm backend (or the
// pure-JS cpu backend) with weights shipped inside their npm packages. No network: a
// fetch of anything but a local file throws.
//
//   face-api  @vladmandic/face-api: SSD MobileNet v1 face detector + FaceExpressionNet
//             (face-api.js's expression model, trained by its author on a mix of public
//             data sets and web images).
//   human     @vladmandic/human: BlazeFace + FaceMesh crop + Oarriaga's mini-Xception
//             emotion model (trained on FER-2013, 64x64 grey crops): other data, other
//             detector, other network.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { LABELS } from './cases.mjs';

const toolDir = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const modulesDir = path.join(toolDir, 'node_modules');
const require = createRequire(path.join(toolDir, 'package.json'));

export const RECOGNISERS = ['face-api', 'human'];

/** Each recogniser's labels in terms of mien's (LABELS). */
const FACE_API_LABELS = { neutral: 'neutral', happy: 'happy', sad: 'sad', angry: 'angry', fearful: 'fear', disgusted: 'disgusted', surprised: 'surprised' };
const HUMAN_LABELS = { neutral: 'neutral', happy: 'happy', sad: 'sad', angry: 'angry', fear: 'fear', disgust: 'disgusted', surprise: 'surprised' };

function packageVersion(name) {
  return JSON.parse(fs.readFileSync(path.join(modulesDir, name, 'package.json'), 'utf8')).version;
}

/** True when `npm ci --prefix tools/observer` has been run. */
export function modulesInstalled() {
  return ['@vladmandic/face-api', '@vladmandic/human', '@tensorflow/tfjs', '@tensorflow/tfjs-backend-wasm', 'jpeg-js', 'pngjs']
    .every((m) => fs.existsSync(path.join(modulesDir, m, 'package.json')));
}

/** Local files only: the models and the wasm binary are read from node_modules. */
function forbidNetwork() {
  globalThis.fetch = async (url) => {
    const u = String(url?.url ?? url);
    const file = u.startsWith('file://') ? fileURLToPath(u) : u;
    if (!path.isAbsolute(file) || !fs.existsSync(file)) throw new Error(`observer: no network at run time (asked for ${u})`);
    const headers = file.endsWith('.wasm') ? { 'content-type': 'application/wasm' } : {};
    return new Response(fs.readFileSync(file), { headers });
  };
}

let tf = null;
const wasmDir = () => path.join(modulesDir, '@tensorflow', 'tfjs-backend-wasm', 'dist') + path.sep;

/** TensorFlow.js on `backend` ('wasm' or 'cpu'); returns the backend in use. */
export async function initTf(backend = 'wasm') {
  forbidNetwork();
  tf = require('@tensorflow/tfjs');
  const wasm = require('@tensorflow/tfjs-backend-wasm');
  wasm.setWasmPaths(wasmDir());
  if (!(await tf.setBackend(backend))) throw new Error(`TensorFlow.js backend '${backend}' did not start`);
  await tf.ready();
  return tf.getBackend();
}

/** Probabilities over LABELS from a recogniser's own {label: p}. */
function mapProbabilities(own, table) {
  const probs = Object.fromEntries(LABELS.map((l) => [l, 0]));
  for (const [k, v] of Object.entries(own)) {
    const l = table[k];
    if (l === undefined) throw new Error(`unknown recogniser label '${k}'`);
    probs[l] += v;
  }
  return probs;
}

const round = (v) => Math.round(v * 1e4) / 1e4;
const roundBox = (b) => ({ x: round(b.x), y: round(b.y), width: round(b.width), height: round(b.height) });

class FaceApi {
  constructor() {
    this.name = 'face-api';
    this.faceapi = require('@vladmandic/face-api/dist/face-api.node-wasm.js');
    this.id = `face-api-${packageVersion('@vladmandic/face-api')}-ssd-expression`;
  }

  async load() {
    const dir = path.join(modulesDir, '@vladmandic', 'face-api', 'model');
    await this.faceapi.nets.ssdMobilenetv1.loadFromDisk(dir);
    await this.faceapi.nets.faceExpressionNet.loadFromDisk(dir);
  }

  /** The most confident face's box, or null. */
  async detect(tensor) {
    const d = await this.faceapi.detectSingleFace(tensor, new this.faceapi.SsdMobilenetv1Options({ minConfidence: 0.3 }));
    return d ? { box: roundBox(d.box), score: round(d.score) } : null;
  }

  /** Expression probabilities on the face inside `box`. */
  async expressions(tensor, box) {
    const rect = new this.faceapi.Rect(box.x, box.y, box.width, box.height);
    const [face] = await this.faceapi.extractFaceTensors(tensor, [rect]);
    try {
      const own = await this.faceapi.nets.faceExpressionNet.predictExpressions(face);
      return mapProbabilities(own, FACE_API_LABELS);
    } finally {
      face.dispose();
    }
  }

  /** {probs, box, score} or {noface: true}. With `box` given, no detection runs. */
  async judge(tensor, box = null) {
    let found = box ? { box, score: null } : await this.detect(tensor);
    if (!found) return { noface: true };
    const probs = await this.expressions(tensor, found.box);
    return { probs: Object.fromEntries(Object.entries(probs).map(([k, v]) => [k, round(v)])), box: found.box, score: found.score };
  }
}

class HumanEmotion {
  constructor() {
    this.name = 'human';
    const H = require(path.join(modulesDir, '@vladmandic', 'human', 'dist', 'human.node-wasm.js'));
    this.Human = H.Human ?? H.default;
    this.id = `human-${packageVersion('@vladmandic/human')}-emotion-normalized`;
  }

  async load(backend) {
    this.human = new this.Human({
      backend,
      wasmPath: wasmDir(),
      modelBasePath: path.join(modulesDir, '@vladmandic', 'human', 'models') + path.sep,
      debug: false,
      // Every image is judged afresh: Human's video caches would otherwise hand a
      // synthesized face the answer for the previous, nearly identical one.
      cacheSensitivity: 0,
      face: {
        enabled: true,
        detector: { maxDetected: 1, skipFrames: 0, skipTime: 0, minConfidence: 0.2 },
        mesh: { enabled: true },
        iris: { enabled: false },
        description: { enabled: false },
        emotion: { enabled: true, minConfidence: 0, skipFrames: 0, skipTime: 0 },
        antispoof: { enabled: false },
        liveness: { enabled: false },
        attention: { enabled: false },
      },
      body: { enabled: false },
      hand: { enabled: false },
      object: { enabled: false },
      gesture: { enabled: false },
      segmentation: { enabled: false },
      filter: { enabled: false },
    });
    await this.human.load();
    await this.human.warmup?.({ warmup: 'none' });
  }

  async judge(tensor) {
    const r = await this.human.detect(tensor);
    const face = r.face?.[0];
    if (!face || !face.emotion?.length) return { noface: true };
    // Human hands out its softmax truncated to 0.01 (the seven sum to 0.93..1): scaled
    // back to a sum of 1 so that mean probabilities compare with face-api's.
    const total = face.emotion.reduce((s, e) => s + e.score, 0);
    const own = Object.fromEntries(face.emotion.map((e) => [e.emotion, total > 0 ? e.score / total : 0]));
    const probs = mapProbabilities(own, HUMAN_LABELS);
    const [x, y, width, height] = face.box;
    return { probs: Object.fromEntries(Object.entries(probs).map(([k, v]) => [k, round(v)])), box: roundBox({ x, y, width, height }), score: round(face.score) };
  }
}

/** The recognisers named, loaded and ready. */
export async function loadRecognisers(names, backend) {
  const out = [];
  for (const n of names) {
    if (n === 'face-api') {
      const r = new FaceApi();
      await r.load();
      out.push(r);
    } else if (n === 'human') {
      const r = new HumanEmotion();
      await r.load(backend);
      out.push(r);
    } else throw new Error(`unknown recogniser '${n}' (known: ${RECOGNISERS.join(', ')})`);
  }
  return out;
}

/** An RGB image as an int32 [h, w, 3] tensor (the caller disposes it). */
export function toTensor(img) {
  return tf.tensor3d(img.data, [img.height, img.width, 3], 'int32');
}
