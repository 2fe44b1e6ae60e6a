//! What the layout test needs to know about a frame that its shapes do not say: where the
//! scrolled viewports are (a text crossing a viewport's edge is scrolled, not cut). Off unless a
//! test turns it on; then each scroll area notes its viewport, a few rects a frame.

/// A scrolled viewport of the last frame: its rectangle and whether it also scrolls sideways.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub rect: egui::Rect,
    pub sideways: bool,
}

#[derive(Clone, Default)]
struct Probe {
    pass: u64,
    viewports: Vec<Viewport>,
}

fn id() -> egui::Id {
    egui::Id::unique("rotlab layout probe")
}

/// Starts noting viewports in `ctx` (tests).
pub fn enable(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(id(), Some(Probe::default())));
}

/// Notes a scroll area's viewport, when the probe is on.
pub fn scrolled(ctx: &egui::Context, rect: egui::Rect, sideways: bool) {
    let pass = ctx.cumulative_pass_nr();
    ctx.data_mut(|d| {
        if let Some(probe) = d.get_temp_mut_or_default::<Option<Probe>>(id()).as_mut() {
            if probe.pass != pass {
                *probe = Probe {
                    pass,
                    viewports: Vec::new(),
                };
            }
            probe.viewports.push(Viewport { rect, sideways });
        }
    });
}

/// The viewports noted in the last pass that noted any.
#[must_use]
pub fn viewports(ctx: &egui::Context) -> Vec<Viewport> {
    ctx.data(|d| d.get_temp::<Option<Probe>>(id()))
        .flatten()
        .map(|p| p.viewports)
        .unwrap_or_default()
}
