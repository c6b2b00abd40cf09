// The layers of web/ (README, "Project layout"): an import may only point
// down, from the composition root towards the engine bindings, and no module
// imports itself back through others, except a tool and the files of its own
// states (tools/fold-tool.ts and tools/fold/*), which name each other.

import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const web = join(__dirname, '../../web');

/** From the bottom up. A module's layer is that of the longest prefix of its path listed here. */
const layers: [layer: string, prefixes: string[]][] = [
  // Leaves that import nothing, used from any layer (the bindings included).
  ['shared leaves', ['main-thread-meter.ts', 'paper-colors.ts', 'csp.ts']],
  ['engine bindings', ['solver/', 'solver-wasm/']],
  ['log', ['sequence/']],
  ['session', ['history/', 'session/', 'paper-session.ts']],
  ['tools and render', ['tools/', 'render/']],
  ['interaction and UI', ['interaction/', 'ui/']],
  ['files and kiosk', ['files/', 'kiosk/', 'fold-export.ts']],
  ['app', ['app.ts', 'automation.ts', 'main.ts', 'page-elements.ts']],
];

function rankOf(path: string): number {
  let rank = -1;
  let longest = 0;
  layers.forEach(([, prefixes], layer) => {
    for (const prefix of prefixes) {
      if (path.startsWith(prefix) && prefix.length > longest) [rank, longest] = [layer, prefix.length];
    }
  });
  if (rank < 0) throw new Error(`web/${path} is in no layer: add it to the list in tests/unit/layers.test.ts`);
  return rank;
}

function sourceFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return entry.name === 'solver-wasm' ? [] : sourceFiles(path);
    return /\.ts$/.test(entry.name) && !entry.name.endsWith('.d.ts') ? [path] : [];
  });
}

/** Every relative import of every module (static, dynamic and type-only), as paths relative to web/. */
function importGraph(): Map<string, string[]> {
  const graph = new Map<string, string[]>();
  for (const file of sourceFiles(web)) {
    const text = readFileSync(file, 'utf8');
    const targets = [...text.matchAll(/(?:from|import)\s*\(?\s*'(\.{1,2}\/[^']+)'/g)].map((match) => {
      const target = normalize(join(dirname(file), match[1]!.replace(/\?.*$/, '')));
      const path = relative(web, target);
      return /\.(ts|js|wasm|css)$/.test(path) ? path.replace(/\.js$/, '.ts') : `${path}.ts`;
    });
    graph.set(relative(web, file), targets.filter((target) => !target.endsWith('.css')));
  }
  return graph;
}

/** A tool and its own state files: tools/x-tool.ts with tools/x/*. */
function sameTool(a: string, b: string): boolean {
  const tool = (path: string) => /^tools\/(\w+)(?:-tool\.ts|\/)/.exec(path)?.[1] ?? null;
  return tool(a) !== null && tool(a) === tool(b) && (a.endsWith('-tool.ts') || b.endsWith('-tool.ts'));
}

describe('the layers of web/', () => {
  const graph = importGraph();

  it('finds the modules and their imports', () => {
    expect(graph.get('app.ts')).toContain('paper-session.ts');
    expect(graph.get('main.ts')).toContain('app.ts'); // a dynamic import
    expect(graph.size).toBeGreaterThan(90);
  });

  it('imports only point down', () => {
    const upward: string[] = [];
    for (const [from, targets] of graph) {
      for (const to of targets) {
        if (to.startsWith('solver-wasm/')) continue;
        const edge = `${from} -> ${to}`;
        if (rankOf(to) > rankOf(from)) upward.push(edge);
      }
    }
    expect(upward).toEqual([]);
  });

  it('has no import cycles, except between a tool and its own state files', () => {
    const cycles: string[] = [];
    const state = new Map<string, 'open' | 'done'>();
    const stack: string[] = [];
    const visit = (module: string) => {
      state.set(module, 'open');
      stack.push(module);
      for (const next of graph.get(module) ?? []) {
        if (sameTool(module, next)) continue;
        if (state.get(next) === 'open') cycles.push([...stack.slice(stack.indexOf(next)), next].join(' -> '));
        else if (!state.has(next)) visit(next);
      }
      stack.pop();
      state.set(module, 'done');
    };
    for (const module of graph.keys()) if (!state.has(module)) visit(module);
    expect(cycles).toEqual([]);
  });
});
