// Entry point. It starts the solver worker before anything else, so the WASM
// downloads and compiles while the main thread is still loading three.js and
// setting up WebGL (app.ts, a separate chunk); together they reach the first
// frame sooner than one after the other. `?kiosk` adds the exhibit on top.

import './style.css';
import { isKioskUrl } from './kiosk/kiosk-url';
import { PaperSession } from './paper-session';
import { SolverClient } from './solver/client';

const session = new PaperSession((callbacks) => SolverClient.spawn(callbacks));
const kiosk = isKioskUrl(window.location.search);
if (kiosk) document.documentElement.dataset['kiosk'] = 'on';
const { startApp } = await import('./app');
const app = startApp(session, { kiosk });
if (kiosk) {
  const { startKiosk, registerOfflineCache } = await import('./kiosk/kiosk');
  window.tsuru.kiosk = startKiosk(app, window.location.search).api;
  registerOfflineCache();
}
