// The gallery's models exported as Tsuru exports them (every step replayed
// in the real WASM, each frame's state): real .fold files for the tests and
// the fuzzer to open and mutate.

import { readFileSync } from 'node:fs';
import { toFold, type FoldStep } from '../../../web/fold-export';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';
import { operationsOf, parseGallerySequence } from '../../../web/sequence/gallery';
import { encodeLog } from '../../../web/sequence/share-link';
import { readFoldModel } from '../../../web/solver/model-buffers';
import { LogReplay } from '../../../web/solver/paper';
import { loadSolver } from './real-wasm';

/** The gallery model `name`'s operations, as its file lists them. */
export function galleryOperations(name: string) {
  return operationsOf(parseGallerySequence(JSON.parse(readFileSync(`public/gallery/${name}.json`, 'utf8'))));
}

/** A log replayed from a fresh sheet as the worker does, exported with the model after every step. */
export function exportedFold(operations: RecordedOperation[], title: string): { file: ReturnType<typeof toFold>; steps: FoldStep[] } {
  const Paper = loadSolver();
  const replay = new LogReplay(encodeLog(operations));
  const modelNow = () => {
    const paper = Paper.fromSnapshot(replay.snapshot());
    const model = readFoldModel(paper);
    paper.free();
    return model;
  };
  const steps = operations.map((operation) => {
    replay.step();
    return { operation, model: modelNow() };
  });
  const file = toFold(modelNow(), steps, title);
  replay.free();
  return { file, steps };
}

/** The gallery model `name` exported as a .fold file's text. */
export function exportOf(name: string): string {
  return JSON.stringify(exportedFold(galleryOperations(name), name).file);
}
