import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { commandForKey, defaultKeys, keyName, kioskCommands, MAX_OPTION_ENTRIES, parseKeys, parseKioskOptions } from '../../../web/kiosk/options';
import { isKioskUrl } from '../../../web/kiosk/kiosk-url';
import { galleryModels } from '../../../web/sequence/gallery';

describe('kiosk URL options', () => {
  it('defaults: 90 s idle, 15 s countdown, every gallery model, the browser language, the default keys', () => {
    const { options, warnings } = parseKioskOptions('?kiosk');
    expect(options).toEqual({
      idleSeconds: 90,
      countdownSeconds: 15,
      models: [...galleryModels],
      language: null,
      keys: defaultKeys,
      shareBase: null,
    });
    expect(warnings).toEqual([]);
  });

  it('reads every option', () => {
    const { options, warnings } = parseKioskOptions(
      '?kiosk&idle=120&countdown=20&models=cup,airplane&lang=ja&keys=undo:z,restart:r,squash:s,tool:t,next:n,qr:space&share=https://tsuru.example/fold/',
    );
    expect(warnings).toEqual([]);
    expect(options).toEqual({
      idleSeconds: 120,
      countdownSeconds: 20,
      models: ['cup', 'airplane'],
      language: 'ja',
      keys: { undo: 'z', restart: 'r', squash: 's', tool: 't', next: 'n', qr: 'space' },
      shareBase: 'https://tsuru.example/fold/',
    });
  });

  it('falls back to the default of each bad option, with one warning each', () => {
    const { options, warnings } = parseKioskOptions('?kiosk&idle=soon&countdown=1&models=dragon&lang=fr&share=javascript:alert(1)');
    expect(options).toMatchObject({ idleSeconds: 90, countdownSeconds: 15, models: [...galleryModels], language: null, shareBase: null });
    expect(warnings).toHaveLength(6); // idle, countdown, "dragon" and "no model left", lang, share
    expect(warnings.join('\n')).toMatch(/no gallery model "dragon"/);
  });

  it('keeps the known models of a list, in its order, once each', () => {
    const { options, warnings } = parseKioskOptions('?models=cup,dragon,cup,AIRPLANE');
    expect(options.models).toEqual(['cup', 'airplane']);
    expect(warnings).toHaveLength(1);
  });

  it('takes the primary language of a tag', () => {
    expect(parseKioskOptions('?lang=ja-JP').options.language).toBe('ja');
    expect(parseKioskOptions('?lang=EN_gb').options.language).toBe('en');
  });

  it('out-of-range seconds are refused', () => {
    expect(parseKioskOptions('?idle=5').options.idleSeconds).toBe(90);
    expect(parseKioskOptions('?idle=').options.idleSeconds).toBe(90);
    expect(parseKioskOptions('?idle=10').options.idleSeconds).toBe(10);
    expect(parseKioskOptions('?idle=Infinity').options.idleSeconds).toBe(90);
  });

  it('?kiosk turns kiosk mode on; ?kiosk=0 and friends do not', () => {
    expect(isKioskUrl('?kiosk')).toBe(true);
    expect(isKioskUrl('?model=cup&kiosk=1')).toBe(true);
    expect(isKioskUrl('?kiosk=0')).toBe(false);
    expect(isKioskUrl('?kiosk=false')).toBe(false);
    expect(isKioskUrl('?model=cup')).toBe(false);
  });
});

describe('the key map', () => {
  it('overrides some keys and keeps the defaults of the rest', () => {
    expect(parseKeys('undo:u,next:arrowright')).toEqual({ ...defaultKeys, undo: 'u', next: 'arrowright' });
  });

  it('a key taken from a default leaves that command without a key', () => {
    const warnings: string[] = [];
    const keys = parseKeys('undo:s', warnings);
    expect(keys.undo).toBe('s');
    expect(keys.squash).toBeNull();
    expect(warnings).toEqual([expect.stringMatching(/squash's default key "s" is taken/)]);
  });

  it('refuses unknown commands, non-keys, a key given twice and a command given twice', () => {
    const warnings: string[] = [];
    const keys = parseKeys('fly:f,undo:ctrl+z,restart:a,tool:a,next:b,next:c,garbage', warnings);
    expect(keys).toEqual({ ...defaultKeys, restart: 'a', next: 'b' });
    expect(warnings).toHaveLength(5);
  });

  it('reads at most MAX_OPTION_ENTRIES entries of a list, with one warning for the rest', () => {
    const { options, warnings } = parseKioskOptions(`?models=${'nope,'.repeat(100_000)}crane`);
    expect(options.models).toEqual([...galleryModels]);
    expect(warnings).toHaveLength(MAX_OPTION_ENTRIES + 2);
    expect(warnings[0]).toMatch(/more than 32 entries/);
  });

  it('any address gives options and a bounded list of warnings, never a throw', () => {
    const option = fc.constantFrom('kiosk', 'idle', 'countdown', 'models', 'lang', 'keys', 'share', 'x');
    const value = fc.string({ unit: fc.constantFrom(...'crane,cup:z:space-1e9 %&=?#é'), maxLength: 400 });
    fc.assert(
      fc.property(fc.array(fc.tuple(option, value), { maxLength: 10 }), fc.string({ maxLength: 100 }), (pairs, noise) => {
        const search = `?${pairs.map(([k, v]) => `${k}=${v}`).join('&')}${noise}`;
        const { options, warnings } = parseKioskOptions(search);
        expect(options.models.length).toBeGreaterThan(0);
        expect(Object.keys(options.keys)).toEqual([...kioskCommands]);
        // Each option warns once per entry read, and lists read at most MAX_OPTION_ENTRIES: bounded work.
        expect(warnings.length).toBeLessThanOrEqual(pairs.length * (MAX_OPTION_ENTRIES + 2) + kioskCommands.length);
        expect(typeof isKioskUrl(search)).toBe('boolean');
      }),
      { seed: 12, numRuns: 300 },
    );
  });

  it('maps key events to commands', () => {
    const keys = parseKeys('qr:space,next:Enter');
    expect(commandForKey(keys, keyName({ key: ' ' }))).toBe('qr');
    expect(commandForKey(keys, keyName({ key: 'Enter' }))).toBe('next');
    expect(commandForKey(keys, keyName({ key: 'Z' }))).toBe('undo');
    expect(commandForKey(keys, keyName({ key: 'x' }))).toBeNull();
  });
});
