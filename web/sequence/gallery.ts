// Gallery sequences: models folded in Tsuru, shipped in public/gallery/
// (made by `npm run gallery`: scripts/gallery/make.spec.ts folds them by
// mouse in the page, as a person does). A file is a titled operation log
// with a caption per step, checked like any other untrusted input.

import * as v from 'valibot';
import type { RecordedOperation } from './recorded-operation';
import { listOf, MAX_OPERATIONS, validateLog } from './share-link';

/** The models of the gallery, in menu order (`?model=NAME`). */
export const galleryModels = ['airplane', 'cup', 'waterbomb', 'crane'] as const;
export type GalleryModel = (typeof galleryModels)[number];

export interface GallerySequence {
  name: string;
  title: string;
  steps: { caption: string; operation: RecordedOperation }[];
}

const fileSchema = v.object({
  format: v.literal(1),
  name: v.pipe(v.string(), v.regex(/^[a-z][a-z0-9-]{0,31}$/)),
  title: v.pipe(v.string(), v.maxLength(80)),
  steps: v.pipe(
    listOf(v.object({ caption: v.pipe(v.string(), v.maxLength(200)), operation: v.unknown() }), MAX_OPERATIONS, 'too many steps'),
    v.minLength(1),
  ),
});

export function parseGallerySequence(json: unknown): GallerySequence {
  const file = v.parse(fileSchema, json, { abortEarly: true });
  const operations = validateLog(file.steps.map((s) => s.operation));
  return {
    name: file.name,
    title: file.title,
    steps: file.steps.map((s, k) => ({ caption: s.caption, operation: operations[k]! })),
  };
}

/** The model's operation log, step by step. */
export function operationsOf(sequence: GallerySequence): RecordedOperation[] {
  return sequence.steps.map((step) => step.operation);
}

/** The caption of every step, in step order (English; the kiosk translates them). */
export function captionsOf(sequence: GallerySequence): string[] {
  return sequence.steps.map((step) => step.caption);
}

/** Fetches a JSON file of the site (a gallery model), rejecting on an HTTP error. */
export async function fetchJson(path: string): Promise<unknown> {
  const response = await fetch(path);
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  return (await response.json()) as unknown;
}
