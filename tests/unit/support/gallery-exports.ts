// The gallery's models exported as Tsuru exports them (every step replayed
// in the real WASM, each frame's state): real .fold files for the tests and
// the fuzzer to open and mutate.

import { readFileSync } from 'node:fs';
import { toFold } from '../../../web/fold-export';
import { operationsOf, parseGallerySequence } from '../../../web/sequence/gallery';
import { encodeLog } from '../../../web/sequence/share-link';
import { readModelBuffers } from '../../../web/solver/model-buffers';
import { LogReplay } from '../../../web/solver/paper';
import { loadSolver } from './real-wasm';

/** The gallery model `name`'s operations, as its file lists them. */
export function galleryOperations(name: string) {
  return operationsOf(parseGallerySequence(JSON.parse(readFileSync(`public/gallery/${name}.json`, 'utf8'))));
}

/** The gallery model `name` exported as a .fold file's text. */
export function exportOf(name: string): string {
  const Paper = loadSolver();
  const operations = galleryOperations(name);
  const replay = new LogReplay(encodeLog(operations));
  const modelNow = () => {
    const paper = Paper.fromSnapshot(replay.snapshot());
    const model = readModelBuffers(paper);
    paper.free();
    return model;
  };
  const steps = operations.map((operation) => {
    replay.step();
    return { operation, model: modelNow() };
  });
  const text = JSON.stringify(toFold(modelNow(), steps, name));
  replay.free();
  return text;
}
