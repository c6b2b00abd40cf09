#!/usr/bin/env node
// Brings a fresh clone to the point where the app can run, and does nothing
// that is already done. Uses Node built-ins only: node_modules may not exist
// yet when this runs.
//
//   node scripts/setup.mjs            npm packages, Rust target, wasm-bindgen, WASM build
//   node scripts/setup.mjs --browser  the same, plus Debian's Chromium for the e2e tests
//
// Every step checks first and skips when its result is already there, so a
// second run takes a second or two.

import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { homedir } from 'node:os';
import { basename, dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = resolve(dirname(fileURLToPath(import.meta.url)), '..');
/** The solver's Cargo workspace (crates core/ and wasm/). TSURU_SOLVER_DIR points elsewhere, for working on the app against another checkout. */
export const solverDir = resolve(repoRoot, process.env.TSURU_SOLVER_DIR ?? 'solver-rs');
/** The workspace's crates: `tsuru-core` (no wasm-bindgen) and `tsuru-wasm` (the bindings, a cdylib). */
const solverCrates = ['core', 'wasm'];
/** The bindings crate, whose manifest pins wasm-bindgen. */
const bindingsDir = join(solverDir, 'wasm');
/** Generated wasm-bindgen glue (git-ignored), imported by web/solver/solver.worker.ts. */
export const wasmOutDir = join(repoRoot, 'web', 'solver-wasm');
/** The glue's file stem: web/solver-wasm/solver.js, solver_bg.wasm, solver.d.ts. */
const wasmOutName = 'solver';
export const chromiumPath = process.env.TSURU_CHROMIUM ?? '/usr/bin/chromium';

const cargoBin = join(process.env.CARGO_HOME ?? join(homedir(), '.cargo'), 'bin');
// rustup installs into ~/.cargo/bin, which a fresh login shell may not have on PATH yet.
const toolEnv = { ...process.env, PATH: `${cargoBin}:${process.env.PATH ?? ''}` };

function log(message) {
  console.log(`[setup] ${message}`);
}

class SetupError extends Error {}

/** Runs a command with inherited output; throws when it fails. */
function run(command, args, options = {}) {
  log(`$ ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, { stdio: 'inherit', env: toolEnv, ...options });
  if (result.error) throw new SetupError(`${command} could not start: ${result.error.message}`);
  if (result.status !== 0) throw new SetupError(`${command} ${args.join(' ')} exited with ${result.status}`);
}

/** Runs a command quietly and returns its stdout, or null when it is missing or fails. */
function capture(command, args, options = {}) {
  const result = spawnSync(command, args, { encoding: 'utf8', env: toolEnv, ...options });
  if (result.error || result.status !== 0) return null;
  return result.stdout;
}

function sha256(...parts) {
  const hash = createHash('sha256');
  for (const part of parts) hash.update(part);
  return hash.digest('hex');
}

// ---------------------------------------------------------------- npm packages

function ensureNodeModules() {
  const lockFile = join(repoRoot, 'package-lock.json');
  const stampFile = join(repoRoot, 'node_modules', '.tsuru-installed');
  const wanted = sha256(
    readFileSync(join(repoRoot, 'package.json')),
    existsSync(lockFile) ? readFileSync(lockFile) : '',
  );
  if (existsSync(stampFile) && readFileSync(stampFile, 'utf8') === wanted) {
    log('npm packages: up to date');
    return;
  }
  // Playwright drives Debian's Chromium; it must never try to fetch a browser build.
  const env = { ...toolEnv, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' };
  const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
  if (existsSync(lockFile)) run(npm, ['ci', '--no-audit', '--no-fund'], { cwd: repoRoot, env });
  else run(npm, ['install', '--no-audit', '--no-fund'], { cwd: repoRoot, env });
  // Hash again: `npm install` may have just written the lock file.
  writeFileSync(
    stampFile,
    sha256(readFileSync(join(repoRoot, 'package.json')), existsSync(lockFile) ? readFileSync(lockFile) : ''),
  );
}

// ---------------------------------------------------------------- Rust toolchain

function ensureWasmTarget() {
  const installed = capture('rustup', ['target', 'list', '--installed']);
  if (installed === null) {
    throw new SetupError('rustup was not found: install it from your package manager or rustup.rs, then run again');
  }
  if (installed.split('\n').includes('wasm32-unknown-unknown')) {
    log('Rust target wasm32-unknown-unknown: installed');
    return;
  }
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
}

/** The exact wasm-bindgen version the crate pins (`wasm-bindgen = "=0.2.x"`); the CLI must match it. */
function pinnedWasmBindgenVersion() {
  const manifest = readFileSync(join(bindingsDir, 'Cargo.toml'), 'utf8');
  const match =
    manifest.match(/^\s*wasm-bindgen\s*=\s*"=?\s*([0-9][^"]*)"/m) ??
    manifest.match(/^\s*wasm-bindgen\s*=\s*\{[^}]*version\s*=\s*"=?\s*([0-9][^"]*)"/m);
  if (!match) throw new SetupError(`no wasm-bindgen version found in ${relative(repoRoot, bindingsDir)}/Cargo.toml`);
  return match[1].trim();
}

function installedWasmBindgenVersion() {
  const output = capture('wasm-bindgen', ['--version']);
  return output?.match(/wasm-bindgen\s+(\S+)/)?.[1] ?? null;
}

function ensureWasmBindgen() {
  const wanted = pinnedWasmBindgenVersion();
  const installed = installedWasmBindgenVersion();
  if (installed === wanted) {
    log(`wasm-bindgen-cli ${wanted}: installed`);
    return wanted;
  }
  log(`wasm-bindgen-cli ${wanted} needed (found ${installed ?? 'none'}); building it with cargo, a few minutes`);
  // --force: cargo's own record may say the version is installed while the
  // binary is gone or another version; build it anew either way.
  try {
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', wanted, '--locked', '--force']);
  } catch (error) {
    // The CLI's lock file can name a dependency version the registry no longer
    // serves; without --locked cargo resolves a compatible one.
    log(`--locked install failed (${error.message}); retrying without --locked`);
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', wanted, '--force']);
  }
  const now = installedWasmBindgenVersion();
  if (now !== wanted) throw new SetupError(`wasm-bindgen --version reports ${now}, expected ${wanted}`);
  return wanted;
}

// ---------------------------------------------------------------- WASM build

function listFiles(dir) {
  if (!existsSync(dir)) return [];
  const files = [];
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) files.push(...listFiles(path));
    else files.push(path);
  }
  return files.sort();
}

/** Everything that changes the built WASM: the workspace's manifests, lock file and the crates' sources. */
function solverFingerprint(bindgenVersion) {
  const inputs = [
    join(solverDir, 'Cargo.toml'),
    join(solverDir, 'Cargo.lock'),
    ...solverCrates.flatMap((crate) => [
      join(solverDir, crate, 'Cargo.toml'),
      join(solverDir, crate, 'build.rs'),
      ...listFiles(join(solverDir, crate, 'src')),
    ]),
  ].filter((path) => existsSync(path));
  const hash = createHash('sha256');
  hash.update(`wasm-bindgen ${bindgenVersion}\n`);
  for (const path of inputs) {
    hash.update(`${relative(solverDir, path)}\n`);
    hash.update(readFileSync(path));
  }
  return hash.digest('hex');
}

/** The cdylib target's file name and cargo's target directory, from `cargo metadata`. */
function cdylibArtifact() {
  const output = capture('cargo', ['metadata', '--no-deps', '--format-version', '1'], { cwd: solverDir });
  if (output === null) throw new SetupError(`cargo metadata failed in ${solverDir}`);
  const metadata = JSON.parse(output);
  for (const pkg of metadata.packages) {
    for (const target of pkg.targets) {
      if (target.crate_types.includes('cdylib')) {
        return {
          wasmFile: join(
            metadata.target_directory,
            'wasm32-unknown-unknown',
            'release',
            `${target.name.replace(/-/g, '_')}.wasm`,
          ),
          packageName: pkg.name,
        };
      }
    }
  }
  throw new SetupError('the solver workspace has no cdylib target (crate-type = ["cdylib", ...] in [lib] of wasm/Cargo.toml)');
}

function ensureWasmBuilt(bindgenVersion) {
  const stampFile = join(wasmOutDir, '.build-stamp');
  const outputs = [`${wasmOutName}.js`, `${wasmOutName}_bg.wasm`, `${wasmOutName}.d.ts`].map((f) => join(wasmOutDir, f));
  const fingerprint = solverFingerprint(bindgenVersion);
  if (
    outputs.every((path) => existsSync(path)) &&
    existsSync(stampFile) &&
    readFileSync(stampFile, 'utf8') === fingerprint
  ) {
    log('solver WASM: up to date');
    return;
  }
  const { wasmFile, packageName } = cdylibArtifact();
  run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '--lib', '-p', packageName], {
    cwd: solverDir,
  });
  mkdirSync(wasmOutDir, { recursive: true });
  run('wasm-bindgen', ['--target', 'web', '--out-dir', wasmOutDir, '--out-name', wasmOutName, wasmFile]);
  writeFileSync(stampFile, fingerprint);
  const size = statSync(join(wasmOutDir, `${wasmOutName}_bg.wasm`)).size;
  log(`solver WASM built: ${relative(repoRoot, wasmOutDir)}/ (${(size / 1024).toFixed(0)} KiB)`);
}

/**
 * The solver built a second time with WebAssembly's 128-bit SIMD
 * (`-C target-feature=+simd128`), for `npm run bench` to measure beside the
 * shipped build (same sources, same glue: only the code generation
 * differs). Its own cargo target directory and output directory
 * (`web/solver-wasm-simd/`, git-ignored); returns that directory.
 */
export function buildSimdVariant() {
  const { wasmFile, packageName } = cdylibArtifact();
  const targetDir = join(solverDir, 'target-simd');
  run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '--lib', '-p', packageName, '--target-dir', targetDir], {
    cwd: solverDir,
    env: { ...toolEnv, RUSTFLAGS: `${process.env.RUSTFLAGS ?? ''} -C target-feature=+simd128`.trim() },
  });
  const outDir = join(repoRoot, 'web', 'solver-wasm-simd');
  mkdirSync(outDir, { recursive: true });
  const built = join(targetDir, 'wasm32-unknown-unknown', 'release', basename(wasmFile));
  run('wasm-bindgen', ['--target', 'web', '--out-dir', outDir, '--out-name', wasmOutName, built]);
  return outDir;
}

// ---------------------------------------------------------------- Chromium

function ensureChromium() {
  if (existsSync(chromiumPath)) {
    log(`Chromium: ${chromiumPath}`);
    return;
  }
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  log(`Chromium not found at ${chromiumPath}; installing Debian's package`);
  const apt = (args) => (isRoot ? run('apt-get', args) : run('sudo', ['apt-get', ...args]));
  apt(['update']);
  apt(['install', '-y', '--no-install-recommends', 'chromium']);
  if (!existsSync(chromiumPath)) throw new SetupError(`apt-get installed chromium but ${chromiumPath} is still missing`);
}

// ---------------------------------------------------------------- entry point

export function setup({ browser = false } = {}) {
  if (!existsSync(join(solverDir, 'Cargo.toml'))) {
    throw new SetupError(`the solver crate is missing: ${relative(repoRoot, solverDir) || solverDir}/Cargo.toml`);
  }
  ensureNodeModules();
  ensureWasmTarget();
  const bindgenVersion = ensureWasmBindgen();
  ensureWasmBuilt(bindgenVersion);
  if (browser) ensureChromium();
}

const isMain = process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  try {
    setup({ browser: process.argv.includes('--browser') });
  } catch (error) {
    console.error(`[setup] FAILED: ${error instanceof SetupError ? error.message : error?.stack ?? error}`);
    process.exit(1);
  }
}
