// Runs `mien synth` for many cases, at most `jobs` processes at once (the machine is
// shared: two at most, by the brief).
import { spawn } from 'node:child_process';

export const MAX_JOBS = 2;

/** One `mien synth`; resolves {ok, code, stdout, stderr, args}. Never rejects. */
export function runSynth(mien, { face, fcp, emotion, output, model, warp }) {
  const args = ['synth', '--face', face, '--fcp', fcp, '-o', output];
  if (emotion) args.push('--emotion', emotion);
  if (model) args.push('--model', model);
  if (warp) args.push('--warp', warp);
  return new Promise((resolve) => {
    const child = spawn(mien, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('error', (e) => resolve({ ok: false, code: -1, stdout, stderr: String(e.message), args }));
    child.on('close', (code) => resolve({ ok: code === 0, code, stdout, stderr, args }));
  });
}

/**
 * Runs `task(item)` for every item with at most `jobs` in flight, calling
 * `onDone(item, result)` as each finishes (in completion order). Once `shouldStop()`
 * is true no new item starts; those in flight finish.
 */
export async function pool(items, jobs, task, onDone, shouldStop = () => false) {
  let next = 0;
  const worker = async () => {
    while (next < items.length && !shouldStop()) {
      const item = items[next++];
      await onDone(item, await task(item));
    }
  };
  await Promise.all(Array.from({ length: Math.max(1, Math.min(jobs, items.length)) }, worker));
}
