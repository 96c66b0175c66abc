// The full app's panel (lil-gui, docs/guide.md "The panel"): the scene's settings with the
// surface editors, the edit history's buttons, then the folders of key poses, tool, view,
// legend, diagnostics (with the comparison) and share & export. A read-only or embedded page
// has none of it.
import type GUI from 'lil-gui';
import type { App } from '../app/app';
import type { MachineSetting } from '../app/machine';
import { AvoidControls, ObstaclesPanel } from '../panels/avoid';
import { CadPanel } from '../panels/cad';
import { ComparePanel } from '../panels/compare';
import { Diagnostics } from '../panels/diagnostics';
import { HistoryButtons } from '../panels/history';
import { KeyDeviations } from '../panels/key-deviations';
import { KeysPanel } from '../panels/keys';
import { Legend } from '../panels/legend';
import type { Notice } from '../panels/notice';
import { Panel } from '../panels/panel';
import { SharePanel } from '../panels/share';
import { SurfaceEditors } from '../panels/surfaces';
import { TimingPanel } from '../panels/timing';
import { ToolPanel } from '../panels/tool';
import { ViewPanel } from '../panels/view';
import { KEY_WORDS } from '../scene/words';
import type { ExportWorker } from '../worker/exports';
import { keyRegion } from './avoid';
import { avoidPanel, isNarrow } from './layout';

/** The folders that other parts of the page add to, and the diagnostics (the timeline moves its marker). */
export interface PanelFolders {
  diagnostics: Diagnostics;
  diagnosticsFolder: GUI;
  shareFolder: GUI;
}

/** `base`: the app's address for links; `linkedExample`: the example the page's link opened, if any (the menu names it). */
export function buildPanel(
  container: HTMLElement,
  app: App,
  exports: ExportWorker,
  machine: MachineSetting,
  notice: Notice,
  { base, linkedExample }: { base: string; linkedExample: string | null },
): PanelFolders {
  const { store, presenter, surfaces, keys, edits, service, view } = app;
  const panel = new Panel(
    container,
    {
      mode: (m) => void edits.setMode(m),
      fixed: (p) => void edits.chooseSurface('fixed', p),
      moving: (p) => void edits.chooseSurface('moving', p),
      steps: (s) => edits.setSteps(s),
      closed: (c) => edits.setClosed(c),
      maxIterations: (m) => edits.setMaxIterations(m),
      tolerance: (t) => edits.setTolerance(t),
      example: (name) => edits.loadExample(name).catch((e: Error) => notice.show('error', 'The example did not open.', e.message)),
    },
    store.state,
    { example: linkedExample },
  );
  store.on('change', () => panel.sync(store.state));
  store.on('solved', (r) => panel.showResult(r, store.state.mode));
  new SurfaceEditors(panel, { scene: store, edits, gestures: keys });
  new CadPanel(panel, { scene: store, cad: app.cad });
  const historyRow = document.createElement('div');
  historyRow.className = 'panel-history';
  historyRow.append(new HistoryButtons(store).el);
  panel.gui.$children.prepend(historyRow);
  const narrow = isNarrow();
  new KeysPanel(panel.gui.addFolder(KEY_WORDS[store.state.mode].many), store, keys, surfaces);
  new TimingPanel(panel.gui.addFolder('key times').close(), store, presenter, store);
  const toolFolder = panel.gui.addFolder('tool').close();
  new ToolPanel(toolFolder, store, edits, service, surfaces);
  new AvoidControls(toolFolder, store, app.avoid);
  new ObstaclesPanel(panel.gui.addFolder('obstacles').close(), store, app.avoid, () => keyRegion(view));
  new ViewPanel(panel.gui.addFolder('view'), store, presenter, view, { inset: !narrow });
  new Legend(panel.gui.addFolder('legend'), store);
  const diagnosticsFolder = panel.gui.addFolder('diagnostics');
  const diagnostics = new Diagnostics(diagnosticsFolder, presenter, store);
  new KeyDeviations(diagnosticsFolder, presenter);
  new ComparePanel(diagnosticsFolder, store, edits);
  const shareFolder = panel.gui.addFolder('share & export').close();
  new SharePanel(shareFolder, { scene: store, results: presenter, opening: edits, service, exports, machine }, base);
  if (narrow) panel.gui.close();
  // The open panel covers the view's right side: the scene is centred in the rest.
  avoidPanel(view, panel.gui.domElement);
  return { diagnostics, diagnosticsFolder, shareFolder };
}
