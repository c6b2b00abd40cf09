// How long a share link is for each gallery model: the whole sequence in the
// fragment (web/sequence/share-link.ts). Goal: the crane's link
// under 1,500 characters. Also the log's size before deflate and, as the
// baseline in the same run, the same log as plain JSON in base64url (what a
// link would be without the binary encoding and deflate). Prints one JSON
// object as its last line (the bench contract).

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runnerImport } from 'vite';

const root = join(import.meta.dirname, '..', '..');
const load = async (path) => (await runnerImport(join(root, path), { logLevel: 'silent', configFile: false })).module;
const { encodeLog, encodeShareFragment, decodeShareFragment } = await load('web/sequence/share-link.ts');
const { galleryModels, parseGallerySequence } = await load('web/sequence/gallery.ts');

const origin = 'https://tsuru.example/';
const models = {};
for (const name of galleryModels) {
  const sequence = parseGallerySequence(JSON.parse(readFileSync(join(root, 'public', 'gallery', `${name}.json`), 'utf8')));
  const ops = sequence.steps.map((s) => s.operation);
  const fragment = encodeShareFragment(ops);
  // The link must open as the same log, or its length means nothing.
  if (JSON.stringify(decodeShareFragment(fragment)) !== JSON.stringify(ops)) throw new Error(`${name}: the link does not decode to its log`);
  models[name] = {
    steps: ops.length,
    linkCharacters: origin.length + fragment.length,
    binaryBytes: encodeLog(ops).length,
    plainJsonLinkCharacters: origin.length + 1 + Buffer.from(JSON.stringify(ops)).toString('base64url').length,
  };
}
const goal = { crane: 1500 };
console.log(JSON.stringify({ origin, models, goals: { craneLinkCharacters: goal.crane }, withinGoals: { crane: models.crane ? models.crane.linkCharacters < goal.crane : null } }));
