// Recogniser results by image hash: a rerun over unchanged images costs only the
// synthesis. One append-only JSON-lines file per recogniser version.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';

export function sha256(buffer) {
  return crypto.createHash('sha256').update(buffer).digest('hex');
}

export class ResultCache {
  /** `id` names the recogniser and everything that changes its answers. */
  constructor(dir, id) {
    this.file = dir ? path.join(dir, `${id.replace(/[^A-Za-z0-9._-]/g, '_')}.jsonl`) : null;
    this.map = new Map();
    this.hits = 0;
    this.misses = 0;
    if (this.file && fs.existsSync(this.file)) {
      for (const line of fs.readFileSync(this.file, 'utf8').split('\n')) {
        if (!line) continue;
        try {
          const { hash, result } = JSON.parse(line);
          this.map.set(hash, result);
        } catch {
          // A line cut by an interrupted run: that image is simply judged again.
        }
      }
    }
    if (this.file) fs.mkdirSync(dir, { recursive: true });
  }

  get(hash) {
    const r = this.map.get(hash);
    if (r === undefined) this.misses++;
    else this.hits++;
    return r;
  }

  set(hash, result) {
    this.map.set(hash, result);
    if (this.file) fs.appendFileSync(this.file, JSON.stringify({ hash, result }) + '\n');
  }
}
