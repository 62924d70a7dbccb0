// The Models section's "Generate expressions" (docs/faces.md, "Expressions for new viewpoints"):
// every missing emotional version of the selected model at every neutral hint's viewpoint, by
// the method chosen (Robust, the default, or Ratio); the report goes to the status line. The
// extremes list marks generated versions (sliders_panel.js reads the same model info).
import { $, Watch } from './dom.js';

export class FacesGeneratePanel {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
    this.watch = new Watch();
  }

  bind() {
    $('faces-generate').addEventListener('click', () => this.generate());
  }

  /// Generates for the selected model (or `modelId`) with `method` ("robust" / "ratio"; default
  /// the method chosen); the core's report ({made, replaced, keptEdited, keptDrawn, problems,
  /// message}) or null when refused (the reason in the status line).
  generate(method, modelId) {
    const model = modelId ?? this.core.selectedModel();
    const how = method ?? $('faces-generate-method').value;
    if (!model) { this.studio.status.info('Select a model with emotion channels first.'); return null; }
    const r = this.core.generateExpressions(model, String(how));
    this.studio.requestFrame();
    if (!this.studio.report(r)) return null;
    this.studio.status.info(r.value.message);
    return r.value;
  }

  /// Enabled for a selected model; a model without emotion channels is refused with the reason.
  refresh(state) {
    const m = state.selectedModel();
    if (!this.watch.changed([m?.id])) return;
    $('faces-generate').disabled = !m;
    $('faces-generate').title = 'Every emotional version at every neutral hint (the neutral at another Y or X rotation) from the versions drawn at one viewpoint; versions you edited are kept';
  }
}
