// The kiosk's URL options: `?kiosk&idle=90&countdown=15&models=crane,cup&lang=ja
// &keys=undo:z,restart:r,squash:s,tool:t,next:n,qr:q&share=https://…/`.
// An operator types these by hand into an autostart file: every option is
// checked, and one that is wrong falls back to its default with a warning
// (the exhibit still starts) instead of stopping the page.

import { galleryModels, type GalleryModel } from '../sequence/gallery';
import type { Language } from './strings';

/** What a visitor can do, each on one key. */
export const kioskCommands = ['undo', 'restart', 'squash', 'tool', 'next', 'qr'] as const;
export type KioskCommand = (typeof kioskCommands)[number];

/** A key as `keyName` reports it: a lower-case character, or a named key ('space', 'enter', 'arrowleft', 'f1', …). */
export type KeyName = string;
export type KeyMap = Record<KioskCommand, KeyName | null>;

export const defaultKeys: Readonly<KeyMap> = {
  undo: 'z',
  restart: 'r',
  squash: 's',
  tool: 't',
  next: 'n',
  qr: 'q',
};

export interface KioskOptions {
  /** Quiet time before the "still folding?" countdown (s). */
  idleSeconds: number;
  /** Length of that countdown (s). */
  countdownSeconds: number;
  /** The gallery models the attract loop plays, in turn. */
  models: GalleryModel[];
  /** Null: from the browser's languages. */
  language: Language | null;
  keys: KeyMap;
  /** Where the "take it home" QR code points: the public address of Tsuru (null: this page, without its options). */
  shareBase: string | null;
}

export const kioskDef = {
  idleSeconds: { default: 90, min: 10, max: 3600 },
  countdownSeconds: { default: 15, min: 3, max: 120 },
} as const;

const namedKeys = new Set([
  'space', 'enter', 'backspace', 'tab', 'escape', 'delete', 'insert', 'home', 'end', 'pageup', 'pagedown',
  'arrowup', 'arrowdown', 'arrowleft', 'arrowright',
  ...Array.from({ length: 12 }, (_, k) => `f${k + 1}`),
]);

/** The name of the key of a key event, as the key map holds it. */
export function keyName(event: { key: string }): KeyName {
  if (event.key === ' ') return 'space';
  return event.key.toLowerCase();
}

function isKeyName(name: string): boolean {
  return /^[\p{L}\p{N}\p{P}\p{S}]$/u.test(name) || namedKeys.has(name);
}

export interface ParsedOptions {
  options: KioskOptions;
  /** One line per option that was wrong and fell back to its default. */
  warnings: string[];
}

export function parseKioskOptions(search: string): ParsedOptions {
  const params = new URLSearchParams(search);
  const warnings: string[] = [];
  const seconds = (name: 'idle' | 'countdown', def: { default: number; min: number; max: number }): number => {
    const raw = params.get(name);
    if (raw === null) return def.default;
    const value = Number(raw);
    if (raw.trim() === '' || !Number.isFinite(value) || value < def.min || value > def.max) {
      warnings.push(`${name}=${raw.slice(0, 20)}: not a number of seconds from ${def.min} to ${def.max}; using ${def.default}.`);
      return def.default;
    }
    return value;
  };
  const options: KioskOptions = {
    idleSeconds: seconds('idle', kioskDef.idleSeconds),
    countdownSeconds: seconds('countdown', kioskDef.countdownSeconds),
    models: parseModels(params.get('models'), warnings),
    language: parseLanguage(params.get('lang'), warnings),
    keys: parseKeys(params.get('keys'), warnings),
    shareBase: parseShareBase(params.get('share'), warnings),
  };
  return { options, warnings };
}

/** Most entries of a comma-separated option read (an address typed by hand has a few; the rest are left out, with one warning). */
export const MAX_OPTION_ENTRIES = 32;

/** The non-empty entries of a comma-separated option, at most MAX_OPTION_ENTRIES of them. */
function entriesOf(name: string, raw: string, warnings: string[]): string[] {
  const pieces = raw.split(',', MAX_OPTION_ENTRIES + 1);
  if (pieces.length > MAX_OPTION_ENTRIES) {
    warnings.push(`${name}: more than ${MAX_OPTION_ENTRIES} entries; only the first ${MAX_OPTION_ENTRIES} are read.`);
    pieces.length = MAX_OPTION_ENTRIES;
  }
  return pieces.map((e) => e.trim()).filter((e) => e !== '');
}

function parseModels(raw: string | null, warnings: string[]): GalleryModel[] {
  const all = [...galleryModels];
  if (raw === null) return all;
  const models: GalleryModel[] = [];
  for (const name of entriesOf('models', raw, warnings).map((n) => n.toLowerCase())) {
    if ((galleryModels as readonly string[]).includes(name)) {
      if (!models.includes(name as GalleryModel)) models.push(name as GalleryModel);
    } else {
      warnings.push(`models: there is no gallery model "${name.slice(0, 32)}" (the gallery has ${galleryModels.join(', ')}); left out.`);
    }
  }
  if (models.length === 0) {
    warnings.push(`models=${raw.slice(0, 40)}: no gallery model left; playing them all.`);
    return all;
  }
  return models;
}

function parseLanguage(raw: string | null, warnings: string[]): Language | null {
  if (raw === null) return null;
  const primary = raw.trim().toLowerCase().split(/[-_]/)[0];
  if (primary === 'en' || primary === 'ja') return primary;
  warnings.push(`lang=${raw.slice(0, 20)}: only en and ja; using the browser's language.`);
  return null;
}

/**
 * `undo:z,restart:r,…`. Keys named here win over the defaults; a default that
 * a named key takes over is left without a key; a key given to two commands
 * stays with the first.
 */
export function parseKeys(raw: string | null, warnings: string[] = []): KeyMap {
  if (raw === null) return { ...defaultKeys };
  const explicit = new Map<KioskCommand, KeyName>();
  const taken = new Set<KeyName>();
  for (const entry of entriesOf('keys', raw, warnings)) {
    const match = /^([a-z]+):(.+)$/i.exec(entry);
    const command = match?.[1]?.toLowerCase();
    const key = match?.[2] === ' ' ? 'space' : match?.[2]?.trim().toLowerCase();
    if (!match || !command || !key) {
      warnings.push(`keys: "${entry.slice(0, 20)}" is not command:key; ignored.`);
    } else if (!(kioskCommands as readonly string[]).includes(command)) {
      warnings.push(`keys: no command "${command.slice(0, 20)}" (there are ${kioskCommands.join(', ')}); ignored.`);
    } else if (!isKeyName(key)) {
      warnings.push(`keys: "${key.slice(0, 20)}" is not a key (one character, or space, enter, arrowleft, f1, …); ${command} keeps its default.`);
    } else if (taken.has(key)) {
      warnings.push(`keys: "${key}" is given twice; ${command} keeps its default.`);
    } else if (explicit.has(command as KioskCommand)) {
      warnings.push(`keys: ${command} is given twice; the first key stays.`);
    } else {
      explicit.set(command as KioskCommand, key);
      taken.add(key);
    }
  }
  const keys = { ...defaultKeys };
  for (const command of kioskCommands) {
    const key = explicit.get(command);
    if (key !== undefined) {
      keys[command] = key;
    } else if (keys[command] !== null && taken.has(keys[command])) {
      warnings.push(`keys: ${command}'s default key "${keys[command]}" is taken; ${command} has no key.`);
      keys[command] = null;
    }
  }
  return keys;
}

/** The command a key runs, or null. */
export function commandForKey(keys: KeyMap, key: KeyName): KioskCommand | null {
  for (const command of kioskCommands) if (keys[command] === key) return command;
  return null;
}

function parseShareBase(raw: string | null, warnings: string[]): string | null {
  if (raw === null) return null;
  try {
    const url = new URL(raw);
    if (url.protocol !== 'https:' && url.protocol !== 'http:') throw new Error('not http(s)');
    url.hash = '';
    return url.href;
  } catch {
    warnings.push(`share=${raw.slice(0, 40)}: not an http(s) address; the QR code points at this page.`);
    return null;
  }
}
