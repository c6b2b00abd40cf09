// The README documents `window.tsuru`: its tables must name exactly the
// members of the `TsuruApi` interface and of its `debug` hooks, so that the
// documentation cannot drift from the code.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(import.meta.dirname, '..', '..');
const readme = readFileSync(join(root, 'README.md'), 'utf8');
const automation = readFileSync(join(root, 'web', 'automation.ts'), 'utf8');

/** The members declared at one indentation inside `export interface TsuruApi { … }`. */
function members(indent: number): Set<string> {
  const body = automation.slice(automation.indexOf('export interface TsuruApi {'));
  const end = body.search(/\n}\n/);
  const pattern = new RegExp(`^ {${indent}}([a-zA-Z]+)\\??[(:]`, 'gm');
  return new Set([...body.slice(0, end).matchAll(pattern)].map((match) => match[1]!));
}

/** The README section about the automation API, up to the next heading. */
const section = readme.slice(readme.indexOf('## Automation API'), readme.indexOf('## Project layout'));

describe('README: the automation API', () => {
  it('has no unresolved merge conflict', () => {
    expect(readme).not.toMatch(/^(<<<<<<<|=======|>>>>>>>)/m);
  });

  it('lists exactly the members of TsuruApi in its table', () => {
    const documented = new Set<string>();
    for (const row of section.matchAll(/^\| (`.+?)(?<!\\) \| /gm)) {
      for (const name of row[1]!.matchAll(/(?:^|, )`([a-zA-Z]+)/g)) documented.add(name[1]!);
    }
    const declared = members(2);
    declared.delete('debug');
    expect([...documented].sort()).toEqual([...declared].sort());
  });

  it('names every debug hook', () => {
    const paragraph = section.slice(section.indexOf('`tsuru.debug`'), section.indexOf('In kiosk mode'));
    const documented = new Set([...paragraph.matchAll(/`([a-zA-Z]+)\(/g)].map((match) => match[1]!));
    expect([...documented].sort()).toEqual([...members(4)].sort());
  });
});
